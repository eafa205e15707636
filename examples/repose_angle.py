"""the angle of repose of a small heap of dyads on a fixed base: a square column of grains
settled inside four walls on a square plate a little wider, the walls lifted slowly, the
grains spread from under them, those that roll over the plate's edge lost (as in a fixed-base heap test: the engine
has no rolling resistance, so a dyad on its side rolls away on a bare plate), and the heap
comes to rest. the angle is that of a line fitted to the heap's surface (the highest grain in
each ring about the heap's axis) against the distance from the axis.

    PYTHONPATH=build/python /usr/bin/python3 examples/repose_angle.py
"""
import math

import numpy as np

import talus

DIAMETER = 0.01  # m


def silo_walls(world, half, height, lift, friction_deg):
    """the four walls about the column, their lower edges `lift` m above the plate."""
    for name, origin, u in [("x-", (-half, -half), (0, 2 * half, 0)),
                            ("x+", (half, -half), (0, 2 * half, 0)),
                            ("y-", (-half, -half), (2 * half, 0, 0)),
                            ("y+", (-half, half), (2 * half, 0, 0))]:
        if name in world.wall_names:
            world.remove_wall(name)
        world.add_rectangle_wall((*origin, lift), u, (0, 0, height), friction_deg=friction_deg,
                                 name=name)


def build_column(n=6, layers=8, friction_deg=30, plate=0.12, seed=1):
    """n x n x layers dyads, randomly turned, on a lattice of 1.3 diameters inside four walls,
    on a plate `plate` m wide. contacts are sought down to 5 cm below the plate: a grain that
    fell off flies on without them. returns the world and the column's half width and height."""
    world = talus.World(friction_deg=friction_deg, threads=1,
                        domain=((-1, -1, -0.05), (1, 1, 1)))
    world.add_box_wall(centre=(0, 0, -0.01), size=(plate, plate, 0.02),
                       friction_deg=friction_deg, name="plate")  # top face z = 0
    pitch = 1.3 * DIAMETER  # over a dyad's widest reach, 1.26 d, at any orientation
    half = 0.5 * n * pitch
    height = (layers + 1) * pitch
    silo_walls(world, half, height, 0.0, friction_deg)
    rng = np.random.default_rng(seed)
    for k in range(layers):
        for i in range(n):
            for j in range(n):
                q = rng.normal(size=4)
                world.add_dyad(DIAMETER, position=(-half + (i + 0.5) * pitch,
                                                   -half + (j + 0.5) * pitch, (k + 0.7) * pitch),
                               orientation=q / np.linalg.norm(q))
    return world, half, height


def surface_angle(positions):
    """degrees: the slope of the heap's surface, the highest centre in each ring one diameter
    wide about the heap's axis, fitted from the highest ring outwards to the last ring where the
    heap is more than a grain high (the single layer at the foot left out)."""
    axis = positions[:, :2].mean(axis=0)
    r = np.linalg.norm(positions[:, :2] - axis, axis=1)
    rings = (r / DIAMETER).astype(int)
    top = np.array([positions[rings == k, 2].max() if (rings == k).any() else 0.0
                    for k in range(rings.max() + 1)])
    centre = (np.arange(len(top)) + 0.5) * DIAMETER
    first = int(top.argmax())
    last = first + int(np.argmin(top[first:] > 1.2 * DIAMETER)) - 1
    if last - first < 2:
        raise ValueError("no slope to fit: the heap is under three rings wide")
    slope = np.polyfit(centre[first:last + 1], top[first:last + 1], 1)[0]
    return math.degrees(math.atan(-slope))


def repose(friction_deg=30, plate=0.1, settle=0.3, lift_speed=0.05, rest=1.0, n=6, layers=8):
    """the heap's angle (degrees), its fastest grain's speed (m/s) at the end and the grains
    left on the plate, with the world. the walls rise at lift_speed (m/s), a step each 2 ms,
    until the column's height, and then go."""
    world, half, height = build_column(n, layers, friction_deg, plate)
    world.run(settle)
    lift = 0.0
    while lift < height:
        lift += lift_speed * 0.002
        silo_walls(world, half, height, lift, friction_deg)
        world.run(0.002)
    for name in ("x-", "x+", "y-", "y+"):
        world.remove_wall(name)
    world.run(rest)
    on_plate = world.body_positions[:, 2] > 0
    heap = world.body_positions[on_plate]
    speed = np.linalg.norm(world.velocities[on_plate], axis=1).max()
    return surface_angle(heap), speed, int(on_plate.sum()), world


if __name__ == "__main__":
    angle, speed, grains, world = repose()
    print(world)
    print(f"{grains} of {world.body_count} dyads on the plate; angle of repose {angle:.1f} "
          f"degrees (grain and plate friction 30 degrees); fastest grain {speed:.1e} m/s")
