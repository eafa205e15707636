"""talus.World: a world built by hand, its arrays, save and load, and the examples in examples/
against their answers."""
import importlib.util

import numpy as np
import pytest

import talus
from conftest import SOURCE


def example(name):
    """a script of examples/ as a module (its main part not run)."""
    spec = importlib.util.spec_from_file_location(name, SOURCE / "examples" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_sphere_without_walls_falls_as_g_t_squared_over_2():
    world = talus.World(threads=1)
    world.add_sphere(0.01, position=(0, 0, 1.0))
    world.set_time_step(1e-4)
    world.step(5000)
    t = world.time
    assert t == pytest.approx(0.5, rel=1e-12)
    expected = 1.0 - 0.5 * 9.81 * t * t
    assert world.body_positions[0, 2] == pytest.approx(expected, rel=1e-9)
    assert world.velocities[0, 2] == pytest.approx(-9.81 * t, rel=1e-9)
    assert world.kinetic_energy == pytest.approx((0.5 * world.masses[0] * (9.81 * t) ** 2, 0))
    assert world.sphere_positions.shape == (1, 3) and world.radii[0] == pytest.approx(0.005)


def test_the_arrays_are_copies_and_a_velocity_set_between_steps_moves_the_body():
    world = talus.World(gravity=(0, 0, 0), threads=1)
    world.add_dyad(0.01, position=(0, 0, 0))
    world.add_sphere(0.01, position=(1, 0, 0))
    assert world.sphere_positions.shape == (3, 3) and list(world.sphere_body) == [0, 0, 1]
    assert not world.velocities.flags.writeable
    world.set_time_step(1e-4)
    world.step(10)
    v = world.velocities.copy()
    v[1] = (0.5, -0.25, 2.0)
    world.velocities = v
    world.step(1000)  # 0.1 s
    assert world.body_positions[1] == pytest.approx([1.05, -0.025, 0.2], rel=1e-12)
    assert world.body_positions[0] == pytest.approx([0, 0, 0], abs=1e-15)
    # the members follow a position set by hand.
    world.body_positions = [(0, 0, 0.3), (2, 0, 0)]
    assert world.sphere_positions[2] == pytest.approx([2, 0, 0])
    assert world.sphere_positions[:2, 2].mean() == pytest.approx(0.3)


def test_walls_by_name_and_their_forces():
    world = talus.World(threads=1)
    assert world.add_box_wall((0, 0, -0.01), (0.2, 0.2, 0.02), name="plate") == "plate"
    world.add_rectangle_wall((0.05, -0.1, 0), (0, 0.2, 0), (0, 0, 0.1), bins=4, bin_size=0.05)
    assert world.wall_names == ["plate", "rectangle 1"]
    with pytest.raises(ValueError):
        world.add_box_wall((0, 0, 0), (0.1, 0.1, 0.1), name="plate")
    world.add_sphere(0.01, position=(0, 0, 0.005))
    world.run(0.05)
    weight = world.masses[0] * 9.81
    world.reset_sensors()
    world.run(0.01)
    forces = world.wall_forces
    assert forces.shape == (2, 3)
    assert forces[0, 2] == pytest.approx(-weight, rel=1e-3)  # the grain pushes the plate down
    assert np.abs(forces[1]).max() == 0
    assert world.sensor_readings["rectangle 1"]["bin_loads"].shape == (4,)
    world.remove_wall("plate")
    world.run(0.01)
    assert world.velocities[0, 2] < -0.05  # no plate: falling


def test_a_dyad_rebounds_at_the_restitution_asked_for():
    # the claim of docs/design.md (tests/verification/contact_cases_test.cpp): body-mass damping
    # and the stepped dashpot, a dyad axis-first at the default C_dt 0.3: the mean over four
    # touch phases within 1 % of epsilon, each within 1.5 %.
    rebound = example("dyad_rebound").rebound
    values = [rebound(0.3, phase) for phase in (0.0, 0.25, 0.5, 0.75)]
    for e in values:
        assert e == pytest.approx(0.3, rel=0.015)
    assert np.mean(values) == pytest.approx(0.3, rel=0.01)
    # the member convention damps for a member ball, 16/27 of the dyad: it rebounds higher.
    assert rebound(0.3, 0.0, damping_mass="member") > 0.35


def test_a_saved_world_steps_on_to_the_same_bytes(tmp_path):
    repose = example("repose_angle")
    world, _, _ = repose.build_column(n=3, layers=3)
    world.run(0.02)
    world.save(tmp_path / "world.bin")
    loaded = talus.World.load(tmp_path / "world.bin")
    assert loaded.wall_names == world.wall_names and loaded.time == world.time
    world.run(0.02)
    loaded.run(0.02)
    assert loaded.step_count == world.step_count
    assert np.array_equal(loaded.body_positions, world.body_positions)
    assert np.array_equal(loaded.angular_velocities, world.angular_velocities)
    assert np.array_equal(loaded.wall_forces, world.wall_forces)
    (tmp_path / "junk.bin").write_bytes(b"not a checkpoint")
    with pytest.raises(talus.InputError):
        talus.World.load(tmp_path / "junk.bin")


def test_a_heap_of_dyads_comes_to_rest_at_a_physical_angle_of_repose():
    # a heap, not a spread layer, and below the friction angle: the engine has no rolling
    # resistance, and grains that roll heap lower than they slide (measured: 17.3 degrees; 13
    # to 19 on other plates, lifting speeds and grain counts).
    angle, speed, grains, world = example("repose_angle").repose(friction_deg=30)
    assert 10 < angle < 30
    assert speed < 0.01  # m/s, the fastest grain on the plate: at rest
    assert 0.3 * world.body_count < grains < world.body_count  # some rolled off the plate


def test_a_wall_taken_out_leaves_the_others_springs_in_place():
    # a dyad lying downslope on a 20 degree plate of friction 25 degrees is held by its springs;
    # taking out a wall listed before the plate renumbers the plate, and the dyad goes on as in
    # a world that never had that wall (a spring lost would let it slip, and differ).
    def lying_dyad(extra_wall):
        g = 9.81
        world = talus.World(gravity=(g * np.sin(np.radians(20)), 0, -g * np.cos(np.radians(20))),
                            threads=1)
        if extra_wall:
            world.add_box_wall((1, 1, 1), (0.1, 0.1, 0.1), name="far")
        world.add_box_wall((0, 0, -0.01), (0.2, 0.2, 0.02), friction_deg=25, name="plate")
        member = 0.015 * (2 / 27) ** (1 / 3)
        s = np.sqrt(2.0)
        world.add_dyad(0.015, position=(0, 0, member), orientation=(s / 2, 0, 1 / s, 0))
        world.run(0.05)
        if extra_wall:
            world.remove_wall("far")
        else:
            world.set_body_state()  # the same rebuild and force pass as a change of walls
        world.run(0.05)
        return world

    a, b = lying_dyad(True), lying_dyad(False)
    assert a.wall_names == b.wall_names == ["plate"]
    assert np.array_equal(a.body_positions, b.body_positions)
    assert np.abs(b.velocities).max() < 1e-3  # at rest: held by friction


def test_an_stl_floor_carries_a_sphere_as_one_wall(tmp_path):
    # a square of two facets in mm, z = 0, scaled to metres and moved 1 cm down.
    (tmp_path / "floor.stl").write_text(
        "solid floor\n"
        + "".join(f"facet normal 0 0 1\n outer loop\n" + "".join(
            f"  vertex {x} {y} 0\n" for x, y in corners) + " endloop\nendfacet\n"
            for corners in (((-100, -100), (100, -100), (100, 100)),
                            ((-100, -100), (100, 100), (-100, 100))))
        + "endsolid floor\n")
    world = talus.World(threads=1)
    assert world.add_stl_walls(tmp_path / "floor.stl", scale=1e-3, offset=(0, 0, -0.01),
                               name="mesh") == "mesh"
    world.add_sphere(0.01, position=(0.02, 0.02, -0.005))  # on the seam: loaded once
    world.run(0.05)
    world.reset_sensors()
    world.run(0.01)
    assert world.wall_forces.shape == (1, 3)
    assert world.wall_forces[0, 2] == pytest.approx(-world.masses[0] * 9.81, rel=1e-3)
    world.save(tmp_path / "world.bin")
    loaded = talus.World.load(tmp_path / "world.bin")
    world.run(0.01)
    loaded.run(0.01)
    assert np.array_equal(loaded.body_positions, world.body_positions)
    with pytest.raises(ValueError):
        world.add_stl_walls(tmp_path / "missing.stl")
