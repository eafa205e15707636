# yade's run of the box workload (bench/workloads.py): the state settled by talus
# (build/bench/box_workload settle), timed for a fixed number of steps from rest with talus' dt.
#   yade -j THREADS -n -x bench/box.yade.py SETTLED_FILE STEPS
#
# how talus' law (bench/box_workload.cpp) maps onto ViscElMat + Law2_ScGeom_ViscElPhys_Basic:
#   ViscElMat with young and en, no kn/tc: yade takes k_i = 2 E R_i = E d_i and
#     k_n = k_a k_b / (k_a + k_b) per pair, as talus.
#   poisson is yade's k_s / k_n here: 2/7, as talus' k_t = 2/7 k_n.
#   en = 0.3: yade solves c_n per pair on m_eff for the no-attraction (clamped) law, as talus
#     does, but by newton to 1 % in epsilon; with en alone c_s = 0 (talus: no tangential
#     dashpot either).
#   coulomb limit tan(30 deg): yade takes the smaller angle of the two materials, both 30.
#   walls: ViscElMat with E = 1e9 Pa, k = series(E_wall d, E d) as talus. a wall body has no
#     mass, and yade would then use m_eff = m / 2; a huge mass gives m_eff = m, as talus.
#     walls are infinite planes here, rectangles in talus: the same for spheres inside the box.
#   skin: verletDist 0.5 mm enlarges each bound, so pairs within 1 mm are kept, as talus' 1 mm.
# no time stepper: O.dt is the file's dt.
import math
import sys
import time

from yade import utils

if len(sys.argv) < 3:
    sys.exit("usage: yade -j THREADS -n -x bench/box.yade.py SETTLED_FILE STEPS")
path, steps = sys.argv[1], int(sys.argv[2])

header = {}
props = {}
spheres = []
with open(path) as f:
    for line in f:
        words = line.split()
        if not words:
            continue
        if words[0] == "#":
            if len(words) > 2:
                header[words[1]] = words[2:]
            if words[1:2] == ["density"]:  # the law's line: key value key value ...
                props = dict(zip(words[1::2], words[2::2]))
            continue
        spheres.append(tuple(float(w) for w in words[:4]))
dt = float(header["dt"][0])
box = [float(w) for w in header["box"][:3]]
# the law's constants are the header's, so that the file and talus agree.
density = float(props["density"])
young = float(props["young_modulus"])
wall_young = float(props["wall_young_modulus"])
en = float(props["restitution"])
friction = math.radians(float(props["friction_deg"]))
kt_over_kn = float(props["kt_over_kn"])

grain = O.materials.append(ViscElMat(young=young, poisson=kt_over_kn, frictionAngle=friction,
                                     density=density, en=en))
wall_material = O.materials.append(ViscElMat(young=wall_young, poisson=kt_over_kn,
                                             frictionAngle=friction, density=density, en=en))
O.bodies.append([utils.sphere((x, y, z), r, material=grain) for x, y, z, r in spheres])
# six walls, each facing into the box (sense +1: the positive side of the plane).
for axis in range(3):
    for position, sense in ((0.0, 1), (box[axis], -1)):
        b = O.bodies.append(utils.wall(position, axis=axis, sense=sense, material=wall_material))
        O.bodies[b].state.mass = 1e30

O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()], verletDist=0.0005),
    InteractionLoop(
        [Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
        [Ip2_ViscElMat_ViscElMat_ViscElPhys()],
        [Law2_ScGeom_ViscElPhys_Basic()],
    ),
    NewtonIntegrator(damping=0, gravity=(0, 0, -9.81)),
]
O.dt = dt

# one untimed step: the first collider pass and the creation of every contact (yade's c_n
# solve), as talus' untimed first step and lammps' setup.
O.run(1, True)
began = time.perf_counter()
O.run(steps, True)
wall_s = time.perf_counter() - began

touching = sum(1 for i in O.interactions if i.isReal)
# translational only, as lammps' thermo ke: a check that the codes did the same thing.
ke = sum(0.5 * b.state.mass * b.state.vel.squaredNorm() for b in O.bodies
         if isinstance(b.shape, Sphere))
print("yade box: %d spheres, %d steps of %.6e s, %d threads; real interactions %d"
      % (len(spheres), steps, dt, O.numThreads, touching))
print("  wall %.4f s, %.2f ns per sphere-step" % (wall_s, wall_s * 1e9 / (len(spheres) * steps)))
# the line bench/workloads.py reads.
print("BENCH code=yade threads=%d spheres=%d steps=%d dt_s=%.9e wall_s=%.6f ke_j=%.4e"
      % (O.numThreads, len(spheres), steps, dt, wall_s, ke))
