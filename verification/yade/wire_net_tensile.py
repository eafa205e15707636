# yade's tensile test of a double-twist hexagonal wire net, as a reference record for talus' net:
#   yade -n -x verification/yade/wire_net_tensile.py OUT_DIR [MAX_DISPLACEMENT_M]
# the test is yade's own WirePM check (scripts/checks-and-tests/checks/checkWirePM.py, Klaus
# Thoeni 2011, and examples/WireMatPM/wiretensiltest.py in yade 2023.02a): the parameters below
# are that check's, the code is this project's. writes into OUT_DIR:
#   nodes.csv        every node sphere: id, position, radius, mass, role (fixed, pulled, free),
#                    material (mesh, border), the y velocity yade starts it with
#   links.csv        every wire link as yade made it: node ids, rest length (centre distance
#                    at creation), material, double twist or not, yade's elastic stiffness
#   link_curves.csv  each link's force-elongation points as yade computed them (tension > 0)
#   force_displacement.csv  the pulled edge's displacement and the force on each edge in time
#   breaks.csv       each broken link with the first record that misses it
#   materials.json   the materials, the factors, the loading, dt and what the run gave
#
# the net: pack.hexaNet, 1.0 x 0.55 m asked (0.96 x 0.52 m made), 8 cm mesh opening, 4 cm
# double twists and 4 cm single-wire rises, in the x-y plane at z = 0; the nodes of the two
# edges at x = 0 and x = 0.96 m take the border wire's material, chained along y by four extra
# links each (the check's createInteraction calls); the four corners keep their border links only.
# the loading (yade's UniaxialStrainer, axis y, asymmetry 1): the nodes of the edge y = 0 are
# held (no translation), those of the edge y = 0.52 m move at +strain_rate * 0.52 m/s along y and
# are held in x and z; every other node starts with the linear y velocity field between the two
# edges (setSpeeds). no gravity; Cundall's non-viscous damping 0.5 (NewtonIntegrator) in the
# loading phase, 0 while the links are made.
# how yade's WirePM law works, for a reader rebuilding it (pkg/dem/WirePM.cpp, type 0):
#   a link's elongation u = |x_b - x_a| - l0, l0 the centre distance when the link was made; the
#   force acts along the line of the centres (no torque), tension only (u <= 0 gives 0);
#   the curve is the material's stress-strain points turned into force-elongation points,
#   F_i = sigma_i * A, u_i = eps_i * l0, A = pi d^2 / 4 of the link's material (a link between a
#   mesh node and a border node takes the thinner wire and is a single wire);
#   a double twist (both nodes mesh material, ids differing by one) changes the curve: with
#   k = F_1 / u_1, alpha = atan(l0 / (3 pi d)),
#   k_h = k (l0 d / A) / (48 cos(alpha) (41/9 (1 + nu) + 17/4 tan^2 alpha)),
#   k_dt = 2 (lambda_k k_h + (1 - lambda_k) k); the first point becomes (u_1, k_dt u_1) and
#   every later one (lambda_eps u_i, F_i * k_dt u_1 / F_1);
#   loading follows the piecewise-linear curve; unloading goes back with the first stiffness from
#   the largest elongation reached (plastic offset kept); the link breaks, for good, when u
#   exceeds the last point's elongation (that step it gives no force already).
import csv
import json
import math
import os
import sys
import time

from yade import pack, utils

if len(sys.argv) < 2:
    sys.exit("usage: yade -n -x verification/yade/wire_net_tensile.py OUT_DIR [MAX_DISPLACEMENT_M]")
out = sys.argv[1]
max_displacement = float(sys.argv[2]) if len(sys.argv) > 2 else 0.10  # m, the example's stop
os.makedirs(out, exist_ok=True)

# the check's wire: 2.7 mm mesh wire, 3.4 mm border wire, one stress-strain curve for both
# (strain, stress pa), the first point setting young's modulus
mesh_diameter = 2.7e-3  # m
border_diameter = 3.4e-3  # m
radius = 4.0 * mesh_diameter  # m, node sphere radius (only the link search sees it)
strain_stress = [(0.0019230769, 2.5e8), (0.0192, 3.2195e8), (0.05, 3.8292e8), (0.15, 5.1219e8),
                 (0.25, 5.5854e8), (0.3, 5.6585e8), (0.35, 5.6585e8)]
node_mass = 3.9e-3  # kg, every node
density = node_mass / (4.0 / 3.0 * math.pi * radius**3)  # kg/m3, so that a node weighs node_mass
young = strain_stress[0][1] / strain_stress[0][0]  # pa
poisson = 0.3
lambda_eps, lambda_k = 0.4, 0.66  # double twist factors (Bertrand et al. 2008; the check's)
friction_deg = 30.0  # unused by WirePM, stored for completeness
strain_rate = 0.1  # 1/s, of the original length between the held and the pulled edge
damping = 0.5  # cundall's non-viscous damping while pulling
search_factor = 2.8  # links made between nodes closer than 2.8 (r_a + r_b) at the first step
record_every = 500  # steps between records
# dt: the check's, 0.2 sqrt(m / (2 k)) with k the stiffness it quotes (16115042 n/m); the
# stiffest link here (border wire across a twist pair, 4 cm) has 29.5e6 n/m, so dt is 0.27
# sqrt(m / (2 k_max)), still well inside the leapfrog's limit
check_k = 16115042.0  # n/m
dt = 0.2 * math.sqrt(node_mass / (2.0 * check_k))  # s

mesh = WireMat(young=young, poisson=poisson, frictionAngle=math.radians(friction_deg),
               density=density, isDoubleTwist=True, diameter=mesh_diameter,
               strainStressValues=strain_stress, lambdaEps=lambda_eps, lambdak=lambda_k,
               label="mesh")
border = WireMat(young=young, poisson=poisson, frictionAngle=math.radians(friction_deg),
                 density=density, isDoubleTwist=False, diameter=border_diameter,
                 strainStressValues=strain_stress, label="border")
O.materials.append(mesh)
O.materials.append(border)

net, lx, ly = pack.hexaNet(radius=radius, cornerCoord=[0, 0, 0], xLength=1.0, yLength=0.55,
                           mos=0.08, a=0.04, b=0.04, startAtCorner=False, isSymmetric=True,
                           wire=True, fixed=False, material=mesh)
O.bodies.append(net)

# border wire: the nodes at the x extremes, chained in y where no link would be found
edges_x = utils.uniaxialTestFeatures(axis=0)
border_ids = set(edges_x["negIds"]) | set(edges_x["posIds"])
for i in border_ids:
    O.bodies[i].material = border
corners = {i for i in border_ids
           if min(abs(O.bodies[i].state.pos[1]), abs(O.bodies[i].state.pos[1] - ly)) < 1e-9}

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(aabbEnlargeFactor=search_factor, label="aabb")]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(interactionDetectionFactor=search_factor,
                                              label="ig2")],
                    [Ip2_WireMat_WireMat_WirePhys(linkThresholdIteration=1)],
                    [Law2_ScGeom_WirePhys_WirePM(linkThresholdIteration=1)]),
    NewtonIntegrator(damping=0.0),
]
added = []
for side in ("negIds", "posIds"):
    ids = sorted(edges_x[side], key=lambda i: O.bodies[i].state.pos[1])
    # along the edge: corner, twist pair, twist pair, twist pair, corner; join each gap
    for a, b in zip(ids[0::2], ids[1::2]):
        createInteraction(a, b)
        added.append((a, b))
O.step()  # links made at iteration 0 only (linkThresholdIteration)
# the corners hang on the border wire alone: drop their links to mesh nodes
dropped = sorted((min(i.id1, i.id2), max(i.id1, i.id2)) for c in sorted(corners)
                 for i in O.interactions.withBody(c) if not {i.id1, i.id2} <= border_ids)
for a, b in dropped:
    O.interactions.erase(a, b)
O.step()
aabb.aabbEnlargeFactor = -1.0
ig2.interactionDetectionFactor = -1.0

edges_y = utils.uniaxialTestFeatures(axis=1)
fixed_ids, pulled_ids = list(edges_y["negIds"]), list(edges_y["posIds"])
links = sorted(((min(i.id1, i.id2), max(i.id1, i.id2), i) for i in O.interactions if i.isReal),
               key=lambda t: (t[0], t[1]))


def material_name(body_id):
    return "border" if body_id in border_ids else "mesh"


def link_material(a, b):
    return "border" if (a in border_ids and b in border_ids) else "mesh"


def rest_length(inter):
    return inter.geom.refR1 + inter.geom.refR2 - inter.phys.initD


# the links before any load (displForceValues' first point is overwritten by the history later,
# a broken link's interaction is gone): yade's signs turned, tension and elongation positive
curves = [[(-u, -f) for u, f in inter.phys.displForceValues] for _, _, inter in links]
stiffness = [inter.phys.kn for _, _, inter in links]
rest = [rest_length(inter) for _, _, inter in links]
twisted = [bool(inter.phys.isDoubleTwist) for _, _, inter in links]
links = [(a, b) for a, b, _ in links]

strainer = UniaxialStrainer(strainRate=strain_rate, axis=1, asymmetry=1, posIds=pulled_ids,
                            negIds=fixed_ids, crossSectionArea=edges_y["area"],
                            blockDisplacements=True, blockRotations=False, setSpeeds=True,
                            label="strainer")
pos0 = {b.id: b.state.pos for b in O.bodies}  # as made: no link has any force yet
records = []
t0 = [None]
y0 = {i: O.bodies[i].state.pos[1] for i in pulled_ids}
v0 = {}
broken_at = {}  # link: (time, step, displacement) of the first record that misses it


def record():
    """the state the forces were computed in: after the law and the strainer, before the move."""
    if t0[0] is None:  # the strainer's first action has just set the start velocities
        t0[0] = O.time
        v0.update({b.id: b.state.vel[1] for b in O.bodies})
    disp = sum(O.bodies[i].state.pos[1] - y0[i] for i in pulled_ids) / len(pulled_ids)
    pulled = -sum(O.forces.f(i)[1] for i in pulled_ids) + 0.0  # n, the net's pull, moving edge
    held = sum(O.forces.f(i)[1] for i in fixed_ids) + 0.0  # n, the net's pull, held edge
    alive = {(min(i.id1, i.id2), max(i.id1, i.id2)) for i in O.interactions if i.isReal}
    for k, pair in enumerate(links):
        if k not in broken_at and pair not in alive:
            broken_at[k] = (O.time - t0[0], O.iter, disp)
    records.append((O.time - t0[0], O.iter, disp, pulled, held, len(links) - len(alive)))


O.engines = O.engines[:3] + [strainer, PyRunner(iterPeriod=record_every, initRun=True,
                                                command="record()"),
                             NewtonIntegrator(damping=damping)]
O.dt = dt
steps = int(math.ceil(max_displacement / (strain_rate * ly * dt)))
steps += -steps % record_every  # end on a record
wall_start = time.time()
O.run(steps + 1, True)
wall_s = time.time() - wall_start

with open(os.path.join(out, "nodes.csv"), "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["id", "x_m", "y_m", "z_m", "radius_m", "mass_kg", "role", "material", "vy0_mps"])
    for b in O.bodies:
        role = "fixed" if b.id in fixed_ids else "pulled" if b.id in pulled_ids else "free"
        p = pos0[b.id]
        w.writerow([b.id, repr(p[0]), repr(p[1]), repr(p[2]), repr(b.shape.radius),
                    repr(b.state.mass), role, material_name(b.id), repr(v0[b.id])])
with open(os.path.join(out, "links.csv"), "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["link", "a", "b", "rest_length_m", "material", "double_twist", "kn_n_per_m"])
    for k, (a, b) in enumerate(links):
        w.writerow([k, a, b, repr(rest[k]), link_material(a, b), int(twisted[k]),
                    "%.9g" % stiffness[k]])
with open(os.path.join(out, "link_curves.csv"), "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["link", "point", "elongation_m", "force_n"])
    for k, curve in enumerate(curves):
        for j, (u, force) in enumerate(curve):
            w.writerow([k, j, "%.9g" % (u + 0.0), "%.9g" % (force + 0.0)])
with open(os.path.join(out, "breaks.csv"), "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["link", "a", "b", "time_s", "step", "displacement_m"])
    for k in sorted(broken_at, key=lambda k: (broken_at[k][1], k)):
        t, it, disp = broken_at[k]
        w.writerow([k, links[k][0], links[k][1], "%.9g" % t, it, "%.9g" % disp])
with open(os.path.join(out, "force_displacement.csv"), "w", newline="") as f:
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["time_s", "step", "displacement_m", "force_pulled_n", "force_fixed_n",
                "broken_links"])
    for t, it, disp, pulled, held, broken in records:
        w.writerow(["%.9g" % t, it, "%.9g" % disp, "%.9g" % pulled, "%.9g" % held, broken])

peak = max(records, key=lambda r: r[3])
first = next((k for k, r in enumerate(records) if r[5] > 0), None)
first_break = records[first] if first is not None else None
before_break = records[first - 1] if first is not None else None
# the check reads its net after 30000 steps of pulling, the record of step 30002 here
at_check = next(r for r in records if r[1] >= 30002)
kinds = {}
for k, (a, b) in enumerate(links):
    kind = ("double_twist" if twisted[k] else
            "border" if link_material(a, b) == "border" else "single")
    kinds[kind] = kinds.get(kind, 0) + 1


def wire(m, name):
    return {"name": name, "yade_class": "WireMat", "type": m.type, "young_modulus_pa": m.young,
            "poisson": m.poisson, "diameter_m": m.diameter, "area_m2": getattr(m, "as"),
            "density_kg_m3": m.density,
            "strain_stress_pa": [list(p) for p in m.strainStressValues],
            "is_double_twist": m.isDoubleTwist, "lambda_eps": m.lambdaEps,
            "lambda_k": m.lambdak, "seed": m.seed, "lambda_u": m.lambdau, "lambda_f": m.lambdaF,
            "friction_deg": math.degrees(m.frictionAngle)}


meta = {
    "source": "yade 2023.02a, scripts/checks-and-tests/checks/checkWirePM.py (Thoeni 2011) and "
              "examples/WireMatPM/wiretensiltest.py: the parameters; this project's script",
    "yade_version": version,
    "materials": [wire(mesh, "mesh"), wire(border, "border")],
    "material_notes": "mesh: every node; border: the nodes at x = 0 and x = lx. a link between "
                      "two mesh nodes whose ids differ by one is a double twist (mesh curve "
                      "changed by lambda_eps, lambda_k); between two border nodes a single "
                      "3.4 mm wire; between a mesh and a border node the thinner (2.7 mm) single "
                      "wire. type 0: seed, lambda_u, lambda_f unused (no random shift).",
    "net": {"generator": "yade.pack.hexaNet", "asked_m": [1.0, 0.55], "made_m": [lx, ly],
            "mesh_opening_m": 0.08, "twist_length_m": 0.04, "rise_m": 0.04,
            "start_at_corner": False, "symmetric": True, "node_radius_m": radius,
            "node_mass_kg": node_mass, "nodes": len(O.bodies), "links": len(links),
            "links_by_kind": kinds, "search_factor": search_factor,
            "corner_links_dropped": dropped,
            "border_links_added": added},
    "loading": {"engine": "UniaxialStrainer", "axis": "y", "fixed_edge": "y = 0, all translation "
                "held", "pulled_edge": "y = ly, moves at +strain_rate * original_length, x and z "
                "held", "free_nodes_start": "vy linear in y between the edges (setSpeeds)",
                "strain_rate_per_s": strain_rate, "original_length_m": strainer.originalLength,
                "speed_mps": strain_rate * strainer.originalLength, "gravity": 0,
                "cundall_damping": damping, "dt_s": dt,
                "dt_rule": "0.2 sqrt(m / (2 k)), k = 16115042 n/m as the check quotes",
                "stiffest_link_n_per_m": max(stiffness), "record_every_steps": record_every,
                "max_displacement_m": max_displacement,
                "step_order": "reset forces, links (law), strainer sets the pulled edge's "
                              "velocity, record, integrate (a *= 1 - c sign(a (v + a dt/2)); "
                              "v += a dt; x += v dt)"},
    "law": "WirePM type 0 (pkg/dem/WirePM.cpp): u = |x_b - x_a| - l0 (l0 the centre distance "
           "when made), force along the centre line, tension only; points u_i = eps_i l0, "
           "F_i = sigma_i A; double twist: k = F_1 / u_1, alpha = atan(l0 / (3 pi d)), "
           "k_h = k (l0 d / A) / (48 cos(alpha) (41/9 (1 + nu) + 17/4 tan(alpha)^2)), "
           "k_dt = 2 (lambda_k k_h + (1 - lambda_k) k), first point (u_1, k_dt u_1), later "
           "points (lambda_eps u_i, F_i k_dt u_1 / F_1); unloading with the first stiffness "
           "from the largest elongation reached; broken for good once u > the last point's u "
           "(no force that step). link_curves.csv holds every link's points as yade made them.",
    "result": {"peak_force_n": peak[3], "displacement_at_peak_m": peak[2],
               "time_at_peak_s": peak[0],
               "first_break_displacement_m": first_break[2] if first_break else None,
               "last_intact_displacement_m": before_break[2] if first_break else None,
               "first_break_force_n": first_break[3] if first_break else None,
               "at_check_step": {"step": at_check[1], "displacement_m": at_check[2],
                                 "force_pulled_n": at_check[3]},
               "broken_links_at_end": records[-1][5], "final_displacement_m": records[-1][2],
               "steps": O.iter, "wall_s": round(wall_s, 1),
               "check_reference": {"steps": 30000, "displacement_m": 0.0034, "force_n": 6458.9}},
}
with open(os.path.join(out, "materials.json"), "w") as f:
    json.dump(meta, f, indent=1)
    f.write("\n")
print("wire_net_tensile: nodes %d links %d peak %.1f n at %.4f m, first break at %s m, %.1f s"
      % (len(O.bodies), len(links), peak[3], peak[2],
         "%.4f" % first_break[2] if first_break else "none", wall_s))
