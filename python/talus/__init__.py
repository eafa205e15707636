"""talus in python: scenarios, runs with a callback on the state, and results as arrays.

    import talus
    s = talus.Scenario.load("scenarios/L44-H15-a40.toml", set={"flume.slope_deg": 45})
    talus.run(s, out="results/a45", on_interval=lambda v: print(v.time), every=0.05)
    r = talus.Results("results/a45")
    r.wall_forces["F_total"]

    w = talus.World()                      # a world built by hand: bodies, walls, steps
    w.add_box_wall(centre=(0, 0, -0.01), size=(0.2, 0.2, 0.02))
    w.add_dyad(0.015, position=(0, 0, 0.05))
    w.run(0.2)
    w.body_positions, w.wall_forces

the compiled part (talus._core) binds the libraries the command line uses: a run here writes
the same folder, byte for byte, as `talus run` with the same keys.
"""
from talus import _core
from talus._core import DivergenceError, InputError, IntervalView, WriteError
from talus.results import Ensemble, Results
from talus.running import resume, run
from talus.scenario import Scenario, keys
from talus.world import World

__version__ = _core.version

__all__ = [
    "DivergenceError", "Ensemble", "InputError", "IntervalView", "Results", "Scenario",
    "World", "WriteError", "keys", "resume", "run", "__version__",
]
