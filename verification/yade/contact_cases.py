# yade's run of talus' contact-level cases (verification/contact_cases.cpp writes them):
#   yade -n -x verification/yade/contact_cases.py CASES_JSON OUT_JSON
# every body, wall, material and dt comes from the file; the result has talus' form (states at
# the sample times, mean wall forces over the window) for verification/tables.py.
#
# how talus' law maps onto yade's ViscElMat + Law2_ScGeom_ViscElPhys_Basic (yade 2023.02a):
#   young with no kn: yade's k_i = 2 E R_i = E d_i, k_n in series, as talus.
#   poisson is yade's k_s / k_n here (2/7), as talus' k_t = 2/7 k_n; et left unset: c_s = 0.
#   en: yade solves c_n for the clamped law on the member spheres' masses (talus' "member").
#   friction: yade takes the smaller angle of the two materials (the walls' here, as talus).
#   walls are fixed boxes given a huge mass, so that m_eff = m against them (a massless wall
#     would give m / 2).
#   a clump is built from talus' member spheres as placed, then given talus' mass and inertia
#     (yade's own sum would count the lens twice).
import json
import math
import os
import sys

from yade import utils

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
import talus_bodies  # noqa: E402  (beside this script)


if len(sys.argv) < 3:
    sys.exit("usage: yade -n -x verification/yade/contact_cases.py CASES_JSON OUT_JSON")
cases_path, out_path = sys.argv[1], sys.argv[2]


def vector(v):
    return Vector3(v[0], v[1], v[2])


def matrix(rows):
    return Matrix3(*[x for row in rows for x in row])


def build(case):
    """the case's walls and bodies in a fresh scene; returns (wall ids, body ids)."""
    O.reset()
    grain = case["grain"]
    en, ratio, density = case["restitution"], case["kt_over_kn"], grain["density_kg_m3"]
    grain_material = talus_bodies.material(grain["young_modulus_pa"], ratio, density,
                                           grain["friction_deg"], en)
    walls = [talus_bodies.fixed_box(vector(w["lower"]), vector(w["upper"]),
                                    talus_bodies.material(w["young_modulus_pa"], ratio, density,
                                                          w["friction_deg"], en))
             for w in case["walls"]]
    bodies = []
    for body in case["bodies"]:
        spheres = [utils.sphere(vector(m["x"]), m["radius"], material=grain_material)
                   for m in body["members"]]
        bodies.append(talus_bodies.add_body(spheres, body["mass_kg"],
                                            matrix(body["inertia_flume_kg_m2"]),
                                            vector(body["v"]), vector(body["w"])))
    O.engines = talus_bodies.engines(vector(case["gravity_mps2"]), 0.0005, "sum_wall_forces()")
    O.dt = case["dt_s"]
    return walls, bodies


window = {"open": False, "steps": 0, "sums": []}


def sum_wall_forces():
    if not window["open"]:
        return
    window["steps"] += 1
    for k, b in enumerate(window["walls"]):
        window["sums"][k] += O.forces.f(b)


def advance(steps):
    if steps > 0:  # O.run(0) would run for ever
        O.run(steps, True)


def state_of(b):
    s = O.bodies[b].state
    return {"x": list(s.pos), "v": list(s.vel), "w": list(s.angVel)}


def run(case):
    walls, bodies = build(case)
    window.update(open=False, steps=0, walls=walls, sums=[Vector3.Zero for _ in walls])
    dt = case["dt_s"]
    total = int(round(case["duration_s"] / dt))
    # the step at which each event falls, as talus counts them (time after the step n: n dt).
    events = [(max(1, int(math.ceil(case["window_begin_s"] / dt - 1e-9))), "window")]
    events += [(max(1, int(math.ceil(t / dt - 0.5))), "sample") for t in case["sample_times_s"]]
    samples = []
    done = 0
    for at, what in sorted(events):
        if what == "window":
            # talus resets its sums after step `at`: yade sums from step at + 1.
            advance(at - done)
            done = at
            window["open"] = True
            continue
        advance(at - done)
        done = at
        samples.append({"t": O.time, "bodies": [state_of(b) for b in bodies]})
    advance(total - done)
    steps = max(1, window["steps"])
    return {"samples": samples, "wall_force_n": [list(f / steps) for f in window["sums"]],
            "steps": total}


with open(cases_path) as f:
    cases = json.load(f)["cases"]
results = {}
for case in cases:
    results[case["name"]] = run(case)
    print("yade contact case: %s" % case["name"])
with open(out_path, "w") as f:
    json.dump({"code": "yade", "version": str(yade.config.revision)
               if hasattr(yade, "config") else "", "cases": results}, f, indent=1)
print("yade contact cases: %d written to %s" % (len(results), out_path))
