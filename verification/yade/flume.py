# yade's run of a talus flume test from talus' settled sample, so that the two codes start from
# the same grains and differ only in the model and the integrator:
#   yade -n -x verification/yade/flume.py TALUS_RUN_DIR OUT_DIR [FLOW_TIME_S]
# reads TALUS_RUN_DIR/run.json (the resolved scenario, dt), settled_grains.csv and
# settled_spheres.csv (written by talus at the end of settling); writes OUT_DIR/run.json (talus'
# with "code": "yade"), wall_forces.csv and energy.csv in talus' formats, so that
# `talus report OUT_DIR` analyses yade's records exactly as it does talus'.
#
# the mapping of the law is contact_cases.py's (ViscElMat, en, poisson = k_s / k_n, walls as
# fixed boxes of huge mass, each with its own material; yade takes the smaller friction angle of
# a pair, the wall's here). the walls are the flow's: base, two sides, back and end wall, no
# gate; each box's inner face lies where talus' rectangle does.
# what stays different by construction: yade starts the flow with no tangential springs (talus
# carries its settled springs on), and yade's velocities are the leapfrog's half-step ones.
# the end wall's load is read every step from its contacts: each contact's force along x,
# credited to the 5 cm segment holding its contact point, as talus' sensor does.
import csv
import json
import math
import os
import sys
import time

from yade import utils

sys.path.insert(0, os.path.dirname(os.path.abspath(sys.argv[0])))
import talus_bodies  # noqa: E402  (beside this script)

if len(sys.argv) < 3:
    sys.exit("usage: yade -n -x verification/yade/flume.py TALUS_RUN_DIR OUT_DIR [FLOW_TIME_S]")
source, out = sys.argv[1], sys.argv[2]
run = json.load(open(os.path.join(source, "run.json")))
s = run["scenario"]
flow_time = float(sys.argv[3]) if len(sys.argv) > 3 else s["run"]["flow_time"]
L, W, H = s["flume"]["length"], s["flume"]["width"], s["flume"]["height"]
alpha = math.radians(s["flume"]["slope_deg"])
g = 9.81
young = s["grain"]["young_modulus"]
density = s["grain"]["unit_weight"] / g
en = s["contact"]["restitution"]
ratio = s["contact"]["kt_over_kn"]
segments, segment_height = s["flume"]["segment_count"], s["flume"]["segment_height"]
if s["flume"]["barriers"]["x"]:
    sys.exit("flume.py: barriers are not built here yet")
if s["contact"]["damping_mass"] != "member":
    print("flume.py: note: the talus run used contact.damping_mass = %r; yade damps on the "
          "member spheres (talus' \"member\")" % s["contact"]["damping_mass"])


def wall_young(surface):
    own = s["walls"][surface].get("young_modulus")
    common = s["walls"].get("young_modulus")
    return own if own is not None else common if common is not None else 10 * young


def material(young_pa, friction_deg):
    return talus_bodies.material(young_pa, ratio, density, friction_deg, en)


grain_material = material(young, s["grain"]["friction_deg"])
t = 0.05  # m, the boxes' thickness outside the flume
boxes = {  # name: (surface key, lower corner, upper corner)
    "base": ("base", (0, 0, -t), (L, W, 0)),
    "side y=0": ("sides", (0, -t, 0), (L, 0, H)),
    "side y=W": ("sides", (0, W, 0), (L, W + t, H)),
    "back": ("back", (-t, 0, 0), (0, W, H)),
    "end": ("end", (L, 0, 0), (L + t, W, H)),
}
wall_ids = {}
for name, (surface, lower, upper) in boxes.items():
    wall_ids[name] = talus_bodies.fixed_box(
        Vector3(*lower), Vector3(*upper),
        material(wall_young(surface), s["walls"][surface]["friction_deg"]))
end_id = wall_ids["end"]

members = {}
with open(os.path.join(source, "settled_spheres.csv")) as f:
    for row in csv.DictReader(f):
        members.setdefault(int(row["grain"]), []).append(
            (Vector3(float(row["x_m"]), float(row["y_m"]), float(row["z_m"])),
             float(row["radius_m"])))
grains = []
with open(os.path.join(source, "settled_grains.csv")) as f:
    for row in csv.DictReader(f):
        grains.append({k: (int(v) if k == "id" else float(v)) for k, v in row.items()})
bodies = []
for grain in grains:
    spheres = [utils.sphere(x, r, material=grain_material) for x, r in members[grain["id"]]]
    q = Quaternion(grain["q_w"], grain["q_x"], grain["q_y"], grain["q_z"])
    rot = q.toRotationMatrix()
    principal = Matrix3(grain["inertia_1_kg_m2"], 0, 0, 0, grain["inertia_2_kg_m2"], 0, 0, 0,
                        grain["inertia_3_kg_m2"])
    inertia = rot * principal * rot.transpose()  # flume frame
    w = Vector3(grain["omega_x_rad_s"], grain["omega_y_rad_s"], grain["omega_z_rad_s"])
    v = Vector3(grain["v_x_mps"], grain["v_y_mps"], grain["v_z_mps"])
    b = talus_bodies.add_body(spheres, grain["mass_kg"], inertia, v, w)
    bodies.append(b)

dt = run["dt_s"]
interval = s["run"]["sampling_interval"]
steps_per_interval = int(round(interval / dt))
records = {"load": [0.0] * segments, "steps": 0, "rows": [], "energy": []}


def sample():
    # each contact of the end wall: its force on the wall along x (+x: the grains' push) to the
    # segment holding its contact point; yade's law adds -f to id1 and +f to id2.
    load = records["load"]
    for i in O.interactions.withBody(end_id):
        if not i.isReal:
            continue
        f = i.phys.normalForce + i.phys.shearForce
        on_wall = -f[0] if i.id1 == end_id else f[0]
        k = int(math.floor(i.geom.contactPoint[2] / segment_height))
        if 0 <= k < segments:
            load[k] += on_wall
    records["steps"] += 1
    if records["steps"] == steps_per_interval:
        row = [x / (steps_per_interval * W) for x in load]
        moment = sum(v * (k + 0.5) * segment_height for k, v in enumerate(row))
        # the row's time: the end of its interval (yade's clock moves on after the engines).
        t_row = (len(records["rows"]) + 1) * interval
        records["rows"].append([t_row] + row + [sum(row), moment])
        translational = rotational = 0.0
        for b in bodies:
            st = O.bodies[b].state
            translational += 0.5 * st.mass * st.vel.squaredNorm()
            if O.bodies[b].isClump:
                rotational += 0.5 * st.angVel.dot(st.angMom)
            else:
                rotational += 0.5 * st.inertia[0] * st.angVel.squaredNorm()
        records["energy"].append([t_row, translational, rotational])
        records["load"] = [0.0] * segments
        records["steps"] = 0


O.engines = talus_bodies.engines(Vector3(g * math.sin(alpha), 0, -g * math.cos(alpha)),
                                 0.5 * s["run"]["skin"], "sample()")
O.dt = dt
steps = int(round(flow_time / interval)) * steps_per_interval
print("yade flume: %d grains, %d spheres, dt %.6e s, %d steps (%g s of flow), %d threads"
      % (len(bodies), sum(len(m) for m in members.values()), dt, steps, flow_time,
         O.numThreads))
began = time.perf_counter()
chunk = 50 * steps_per_interval
done = 0
while done < steps:
    n = min(chunk, steps - done)
    O.run(n, True)
    done += n
    elapsed = time.perf_counter() - began
    print("  flow t = %.3f s  %.0f steps/s" % (O.time, done / elapsed), flush=True)
wall_s = time.perf_counter() - began

os.makedirs(out, exist_ok=True)


def write_csv(name, header, rows):
    path = os.path.join(out, name)
    with open(path + ".part", "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join("%.9g" % v for v in r) + "\n")
    os.replace(path + ".part", path)


names = ["F%d" % (k + 1) for k in range(segments)]
write_csv("wall_forces.csv", ["t"] + names + ["F_total", "M"], records["rows"])
write_csv("energy.csv", ["t", "E_translational", "E_rotational"], records["energy"])
run["code"] = "yade " + (yade.config.version if hasattr(yade, "config") else "")
run["started_from"] = os.path.abspath(source)
run["scenario"]["run"]["flow_time"] = flow_time
run["yade"] = {"wall_s": wall_s, "steps": steps, "threads": O.numThreads,
               "ns_per_sphere_step": wall_s * 1e9 / (steps * sum(len(m) for m in members.values()))}
with open(os.path.join(out, "run.json.part"), "w") as f:
    json.dump(run, f, indent=1)
os.replace(os.path.join(out, "run.json.part"), os.path.join(out, "run.json"))
print("yade flume: %s written (%.0f s wall, %.0f ns per sphere-step)"
      % (out, wall_s, run["yade"]["ns_per_sphere_step"]))
