"""a world built by hand: spheres and dyads, rectangle, box and stl walls, stepped from python.

    import talus
    w = talus.World(restitution=0.3)
    w.add_box_wall(centre=(0, 0, -0.005), size=(0.2, 0.2, 0.01))   # a floor plate, top z = 0
    i = w.add_dyad(0.01, position=(0, 0, 0.05))
    w.run(0.2)
    w.body_positions[i], w.wall_forces

the engine's own World (src/engine/world.h) under it: the same contact law, integrator and
neighbour lists as a run. the arrays are copies of the state (read-only: assign the whole array,
`w.velocities = v`, or call set_body_state, to change it between steps).
"""
import json
import os

import numpy as np

from talus import _core

_SETTINGS = ("gravity", "restitution", "kt_over_kn", "friction_deg", "young_modulus", "density",
             "damping_mass", "dashpot", "domain", "threads", "dt_factor", "numerical_damping")


def _rotation_axes(wxyz):
    """the three columns of the rotation matrix of a quaternion (w, x, y, z): a box's axes."""
    w, x, y, z = np.asarray(wxyz, dtype=float) / np.linalg.norm(wxyz)
    m = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    return [tuple(m[:, k]) for k in range(3)]


class World:
    """a world of spheres and dyads (diameter in m: a dyad's is that of the sphere of its
    volume) and walls, with the engine's contact law (the scenario keys' defaults: restitution
    0.3, k_t/k_n 2/7, friction 30 degrees, E 1e8 Pa, density 2701.33 kg/m^3, damping for the
    body's mass, the stepped dashpot). walls are 1e9 Pa and 21 degrees unless told.

    the time step is dt_factor times the smallest contact time (critical_time_step) of the
    bodies and walls there at the first step, unless set_time_step sets one. domain=(lower,
    upper): where contacts are sought (a grain outside flies on without). threads=0: openmp's
    default."""

    def __init__(self, gravity=(0, 0, -9.81), restitution=0.3, kt_over_kn=2 / 7, friction_deg=30,
                 young_modulus=1e8, density=2701.33, damping_mass="body", dashpot="stepped",
                 domain=None, threads=0, dt_factor=0.3, numerical_damping=0.0):
        self._settings = {
            "gravity": [float(g) for g in gravity], "restitution": float(restitution),
            "kt_over_kn": float(kt_over_kn), "friction_deg": float(friction_deg),
            "young_modulus": float(young_modulus), "density": float(density),
            "damping_mass": damping_mass, "dashpot": dashpot,
            "domain": None if domain is None else [[float(c) for c in corner] for corner in domain],
            "threads": int(threads), "dt_factor": float(dt_factor),
            "numerical_damping": float(numerical_damping)}
        s = self._settings
        self._core = _core.World(s["gravity"], s["restitution"], s["kt_over_kn"], s["friction_deg"],
                                 s["young_modulus"], s["density"], s["damping_mass"], s["dashpot"],
                                 None if domain is None else tuple(map(tuple, s["domain"])),
                                 s["threads"])
        if numerical_damping:
            self._core.set_numerical_damping(s["numerical_damping"])
        self._walls = []     # per wall: its spec (what save writes), its engine walls, sensor
        self._meshes = 0     # stl meshes so far: each its own mesh id
        self._dt = None      # set by set_time_step or at the first step

    # ---- bodies ----

    def add_sphere(self, diameter, position, velocity=(0, 0, 0), angular_velocity=(0, 0, 0)):
        """a sphere; returns its body id (its index in the body arrays)."""
        return self._core.add_body("sphere", float(diameter), tuple(position), (1, 0, 0, 0),
                                   tuple(velocity), tuple(angular_velocity))

    def add_dyad(self, diameter, position, orientation=(1, 0, 0, 0), velocity=(0, 0, 0),
                 angular_velocity=(0, 0, 0)):
        """the paper's dyad (two equal spheres, centres a radius apart, axis along body z) of the
        volume of a sphere of `diameter`; orientation (w, x, y, z), body -> world. returns its
        body id."""
        return self._core.add_body("dyad", float(diameter), tuple(position), tuple(orientation),
                                   tuple(velocity), tuple(angular_velocity))

    # ---- walls ----

    def _add_wall(self, spec, engine_walls, name):
        if name in self.wall_names:
            raise ValueError(f"a wall named {name!r} exists")
        spec["name"] = name
        self._walls.append({"spec": spec, "walls": engine_walls})
        self._apply_walls(kept=None)
        return name

    def _name(self, name, kind):
        return name if name is not None else f"{kind} {len(self._walls)}"

    def add_rectangle_wall(self, origin, u, v, young_modulus=1e9, friction_deg=21, name=None,
                           bins=0, bin_size=0.0):
        """a rectangle from a corner and two orthogonal edges (normal u x v; grains touch either
        face), as tests/engine/scene.h's rectangle_wall. bins > 0: a sensor of `bins` bins of
        bin_size m along v (sensor_readings). returns its name."""
        name = self._name(name, "rectangle")
        spec = {"type": "rectangle", "origin": list(map(float, origin)), "u": list(map(float, u)),
                "v": list(map(float, v)), "young_modulus": float(young_modulus),
                "friction_deg": float(friction_deg), "bins": int(bins),
                "bin_size": float(bin_size)}
        wall = _core.rectangle_wall(name, tuple(origin), tuple(u), tuple(v), float(young_modulus),
                                    float(friction_deg))
        return self._add_wall(spec, [wall], name)

    def add_box_wall(self, centre, size, rotation=(1, 0, 0, 0), young_modulus=1e9,
                     friction_deg=21, name=None):
        """a solid box of edge lengths `size` (m) about `centre`, turned by the quaternion
        `rotation` (w, x, y, z) from the world's axes. returns its name."""
        name = self._name(name, "box")
        spec = {"type": "box", "centre": list(map(float, centre)),
                "size": list(map(float, size)), "rotation": list(map(float, rotation)),
                "young_modulus": float(young_modulus), "friction_deg": float(friction_deg)}
        wall = _core.box_wall(name, tuple(centre), _rotation_axes(rotation),
                              tuple(0.5 * float(s) for s in size), float(young_modulus),
                              float(friction_deg))
        return self._add_wall(spec, [wall], name)

    def add_stl_walls(self, path, scale=1.0, offset=(0, 0, 0), young_modulus=1e9,
                      friction_deg=21, name=None):
        """a mesh from an stl file (ascii or binary): vertex in m = scale * vertex in the file +
        offset. one wall of its own (its facets' forces summed). returns its name."""
        name = self._name(name, "mesh")
        self._meshes += 1
        spec = {"type": "stl", "path": os.path.abspath(os.fspath(path)), "scale": float(scale),
                "offset": list(map(float, offset)), "young_modulus": float(young_modulus),
                "friction_deg": float(friction_deg), "mesh": self._meshes}
        walls = _core.stl_walls(spec["path"], spec["scale"], tuple(offset), spec["young_modulus"],
                                spec["friction_deg"], spec["mesh"], name)
        return self._add_wall(spec, walls, name)

    def remove_wall(self, name):
        """takes a wall out (a gate lifted); the others keep their springs."""
        index = self.wall_names.index(name)
        before = [len(w["walls"]) for w in self._walls]
        starts = np.concatenate([[0], np.cumsum(before)]).astype(int)
        kept = [k for i, w in enumerate(self._walls) if i != index
                for k in range(starts[i], starts[i + 1])]
        del self._walls[index]
        self._apply_walls(kept)

    def _apply_walls(self, kept):
        engine_walls, sensors = [], []
        for w in self._walls:
            spec = w["spec"]
            if spec["type"] == "rectangle" and spec["bins"] > 0:
                sensors.append(_core.rectangle_sensor(spec["name"], len(engine_walls),
                                                      w["walls"][0], spec["bins"],
                                                      spec["bin_size"]))
            engine_walls += w["walls"]
        if kept is None:  # one wall appended: the others keep their place
            kept = list(range(len(engine_walls) - len(self._walls[-1]["walls"]))) + \
                [-1] * len(self._walls[-1]["walls"])
        self._core.set_walls(engine_walls, sensors, kept)

    @property
    def wall_names(self):
        return [w["spec"]["name"] for w in self._walls]

    @property
    def wall_forces(self):
        """N, (n_walls, 3), in wall_names' order: the grains' mean force on each wall over the
        steps since the sums were last zeroed (reset_sensors, or a change of walls or state)."""
        per_engine_wall = self._core.wall_forces()
        out = np.zeros((len(self._walls), 3))
        k = 0
        for i, w in enumerate(self._walls):
            n = len(w["walls"])
            out[i] = per_engine_wall[k:k + n].sum(axis=0)
            k += n
        return out

    @property
    def sensor_readings(self):
        """per rectangle wall with bins, by its name: "bin_loads" (N, each bin's mean load along
        -normal), "force" (N) and "moment" (N m, about its u edge), means since the last reset."""
        return self._core.sensor_readings()

    @property
    def kinetic_energy(self):
        """J, (translational, rotational), summed in body-id order."""
        return self._core.kinetic_energy()

    def reset_sensors(self):
        self._core.reset_sensors()

    # ---- time ----

    def critical_time_step(self):
        """s, the smallest contact time sqrt(m_eff / k_n) of the bodies against each other and
        the walls (the automatic step is dt_factor times this); 0 with no bodies."""
        return self._core.contact_time()

    def set_time_step(self, dt):
        self._core.set_time_step(float(dt))
        self._dt = float(dt)

    @property
    def time_step(self):
        """s; None until set or chosen at the first step."""
        return self._dt

    def _ensure_time_step(self):
        if self._dt is None:
            contact = self.critical_time_step()
            if not contact > 0:
                raise RuntimeError("no bodies: add some or set_time_step first")
            self.set_time_step(self._settings["dt_factor"] * contact)

    def step(self, n=1):
        """n steps, without the gil."""
        self._ensure_time_step()
        self._core.step(int(n))

    def run(self, seconds, on_interval=None, every=None):
        """steps for `seconds` of simulated time (whole steps, rounded); on_interval(world) is
        called every `every` s (whole steps; None: once at the end) and may return False to stop
        early. returns the steps taken."""
        self._ensure_time_step()
        total = max(0, round(seconds / self._dt))
        chunk = total if every is None else max(1, round(every / self._dt))
        done = 0
        while done < total:
            n = min(chunk, total - done)
            self._core.step(n)
            done += n
            if on_interval is not None and on_interval(self) is False:
                break
        return done

    @property
    def time(self):
        """s of simulated time."""
        return self._core.time

    @property
    def step_count(self):
        return self._core.step_count

    # ---- the state ----

    def set_body_state(self, positions=None, velocities=None, orientations=None,
                       angular_velocities=None):
        """sets bodies' poses and momenta, (n_bodies, 3) arrays (orientations (n_bodies, 4),
        w, x, y, z), any left None kept. the members follow, and the neighbour lists and forces
        are made again before the next step; the wall sums start again from zero."""
        def rows(a):
            return None if a is None else np.ascontiguousarray(a, dtype=float)
        self._core.set_body_state(rows(positions), rows(velocities), rows(orientations),
                                  rows(angular_velocities))

    body_count = property(lambda self: self._core.body_count)
    sphere_positions = property(lambda self: self._core.sphere_positions,
                                doc="m, (n_spheres, 3): member sphere centres (a copy)")
    radii = property(lambda self: self._core.radii, doc="m, per sphere")
    sphere_ids = property(lambda self: self._core.sphere_ids)
    sphere_body = property(lambda self: self._core.sphere_body,
                           doc="each sphere's body, an index into the body arrays")
    body_ids = property(lambda self: self._core.body_ids)
    masses = property(lambda self: self._core.masses, doc="kg, per body")
    diameters = property(lambda self: self._core.diameters, doc="m, per body")

    body_positions = property(
        lambda self: self._core.body_positions,
        lambda self, x: self.set_body_state(positions=x),
        doc="m, (n_bodies, 3): centres of mass (a copy; assign to set them)")
    velocities = property(
        lambda self: self._core.velocities,
        lambda self, v: self.set_body_state(velocities=v),
        doc="m/s, (n_bodies, 3) (a copy; assign to set them)")
    orientations = property(
        lambda self: self._core.orientations,
        lambda self, q: self.set_body_state(orientations=q),
        doc="(n_bodies, 4): w, x, y, z, body -> world (a copy; assign to set them)")
    angular_velocities = property(
        lambda self: self._core.angular_velocities,
        lambda self, w: self.set_body_state(angular_velocities=w),
        doc="rad/s, (n_bodies, 3), world frame (a copy; assign to set them)")

    # ---- save and load ----

    def save(self, path):
        """the world into `path` in the checkpoint format (checkpoint.bin's): its settings and
        walls as json, the engine state and the wall sums. World.load continues it to the same
        bytes as if it had never stopped."""
        self._ensure_time_step()
        config = {"talus_world": 1, "settings": self._settings, "dt": self._dt,
                  "walls": [w["spec"] for w in self._walls]}
        self._core.save(os.fspath(path), json.dumps(config))

    @classmethod
    def load(cls, path):
        """a world saved by save (an stl wall is read again from its file)."""
        config = json.loads(_core.read_world_config(os.fspath(path)))
        if config.get("talus_world") != 1:
            raise ValueError(f"{path}: not a saved talus.World")
        world = cls(**{k: config["settings"][k] for k in _SETTINGS})
        for spec in config["walls"]:
            spec = dict(spec)
            kind = spec.pop("type")
            if kind == "rectangle":
                world.add_rectangle_wall(**spec)
            elif kind == "box":
                world.add_box_wall(**spec)
            else:
                spec.pop("mesh")
                world.add_stl_walls(**spec)
        world.set_time_step(config["dt"])
        world._core.restore(os.fspath(path))
        return world

    def __repr__(self):
        return (f"talus.World({self.body_count} bodies, {len(self.sphere_positions)} spheres, "
                f"{len(self._walls)} walls, t = {self.time:g} s)")


__all__ = ["World"]
