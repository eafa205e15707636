# what verification/yade's scripts share: talus' law as yade's materials, talus' bodies as yade
# bodies, and the engines (see contact_cases.py for how the law maps).
import math

from yade import O, utils
from yade.wrapper import (Bo1_Box_Aabb, Bo1_Sphere_Aabb, ForceResetter, Ig2_Box_Sphere_ScGeom,
                          Ig2_Sphere_Sphere_ScGeom, InsertionSortCollider, InteractionLoop,
                          Ip2_ViscElMat_ViscElMat_ViscElPhys, Law2_ScGeom_ViscElPhys_Basic,
                          NewtonIntegrator, PyRunner, ViscElMat)
from yade.minieigenHP import Vector3


def material(young, kt_over_kn, density, friction_deg, en):
    """a ViscElMat: k_i = E d_i from young, poisson as k_s / k_n, en alone (c_s = 0)."""
    return O.materials.append(ViscElMat(young=young, poisson=kt_over_kn, density=density,
                                        frictionAngle=math.radians(friction_deg), en=en))


def fixed_box(lower, upper, wall_material):
    """a wall: a fixed box of huge mass, so that m_eff = m against it (massless: m / 2)."""
    b = O.bodies.append(utils.box(center=0.5 * (lower + upper), extents=0.5 * (upper - lower),
                                  fixed=True, material=wall_material))
    O.bodies[b].state.mass = 1e30
    return b


def add_body(spheres, mass, inertia, velocity, angular_velocity):
    """one talus body from its member spheres as talus placed them; a clump gets talus' mass and
    inertia (flume frame, a Matrix3) in yade's principal frame of the clump, so that yade's own
    sum, which counts the lens twice, does not change them. returns its id."""
    if len(spheres) == 1:
        b = O.bodies.append(spheres[0])
    else:
        b, _ = O.bodies.appendClumped(spheres)
    state = O.bodies[b].state
    if len(spheres) > 1:
        rot = state.ori.toRotationMatrix()
        local = rot.transpose() * inertia * rot
        state.mass = mass
        state.inertia = Vector3(local[0, 0], local[1, 1], local[2, 2])
    state.vel = velocity
    state.angVel = angular_velocity
    state.angMom = inertia * angular_velocity
    return b


def engines(gravity, verlet_distance, every_step):
    """the step: talus' contact pairs (sphere-sphere, box-sphere), no numerical damping, and a
    python call after every step (initRun: the first step too)."""
    return [
        ForceResetter(),
        InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Box_Aabb()], verletDist=verlet_distance),
        InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Box_Sphere_ScGeom()],
                        [Ip2_ViscElMat_ViscElMat_ViscElPhys()], [Law2_ScGeom_ViscElPhys_Basic()]),
        NewtonIntegrator(damping=0, gravity=gravity),
        PyRunner(command=every_step, iterPeriod=1, initRun=True),
    ]
