"""a dyad dropped axis-first onto a floor plate: its rebound coefficient, the rebound speed over
the impact speed. with the dashpot damped for the body's mass and solved for the stepped
collision (the defaults), it rebounds at the restitution asked for, on average over where the
touch falls in a step (docs/design.md: within 1 % of epsilon; each touch within 1.5 %).

    PYTHONPATH=build/python /usr/bin/python3 examples/dyad_rebound.py
"""
import math

import talus

DIAMETER = 0.015  # m, the paper's d50: a dyad of this sphere's volume
DROP = 0.05       # m, of free fall before the touch


def rebound(restitution=0.3, phase=0.0, dt_factor=0.3, damping_mass="body"):
    """-v_z after / v_z before the impact of one drop. `phase` (0 to 1) moves the start up by
    that fraction of a step's fall at impact, so that the touch falls elsewhere in a step."""
    world = talus.World(restitution=restitution, dt_factor=dt_factor, damping_mass=damping_mass,
                        threads=1)
    world.add_box_wall(centre=(0, 0, -0.025), size=(0.5, 0.5, 0.05), friction_deg=25,
                       name="floor")  # top face z = 0
    member = DIAMETER * (2 / 27) ** (1 / 3)  # the dyad's member radius
    reach = 1.5 * member  # axis upright: half the centres' distance and a radius below the centre
    world.add_dyad(DIAMETER, position=(0, 0, reach + DROP))
    world.set_time_step(dt_factor * world.critical_time_step())
    impact_speed = math.sqrt(2 * 9.81 * DROP)
    world.body_positions = [(0, 0, reach + DROP + phase * world.time_step * impact_speed)]

    def touching():
        return (world.sphere_positions[:, 2] - world.radii).min() < 0

    before = after = None
    while after is None:
        v = world.velocities[0, 2]
        world.step()
        if touching() and before is None:
            before = v  # the last step in flight
        elif before is not None and not touching() and world.velocities[0, 2] > 0:
            after = world.velocities[0, 2]
    return -after / before


if __name__ == "__main__":
    phases = [0.0, 0.25, 0.5, 0.75]
    values = [rebound(0.3, p) for p in phases]
    for p, e in zip(phases, values):
        print(f"touch phase {p:.2f}: rebound {e:.4f}")
    print(f"mean over the phases: {sum(values) / len(values):.4f} (restitution asked: 0.3)")
