#!/usr/bin/env python3
"""the python module's costs, measured (not a timed test):
  1. a run with on_interval every sampling interval against the same run without one (the
     tests' small flume with 1.0 s of flow, one thread, no report), best of --repeat, by
     timing.json's stepping seconds (settling + flow);
  2. World.step(1) called in a python loop against World.step(1000), one dyad on a plate and
     a bed of dyads, microseconds a step, best of --repeat.

    PYTHONPATH=build/python TALUS_PYTHON=/usr/bin/python3 /usr/bin/python3 bench/python_module.py
"""
import argparse
import json
import os
import tempfile
import time

import talus

SMALL_FLUME = {"flume.length": 0.12, "sample.length": 0.10, "sample.height": 0.04,
               "settling.max_time": 0.1}


def stepping_seconds(out):
    with open(os.path.join(out, "timing.json")) as f:
        wall = json.load(f)["wall_seconds"]
    return wall["settling"] + wall["flow"]


def run_seconds(root, flow_time, callback):
    scenario = talus.Scenario.load(os.path.join(root, "scenarios", "L44-H15-a40.toml"),
                                   set=dict(SMALL_FLUME, **{"run.flow_time": flow_time}))
    calls = [0]

    def watch(view):
        calls[0] += 1
        view.sphere_positions.shape  # a view made, as a user's callback makes one

    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "run")
        talus.run(scenario, out=out, threads=1, report=False,
                  on_interval=watch if callback else None, every=0)
        return stepping_seconds(out), calls[0]


def bed(n_side):
    world = talus.World(threads=1)
    world.add_box_wall(centre=(0, 0, -0.025), size=(0.5, 0.5, 0.05), name="plate")
    d = 0.015
    for i in range(n_side):
        for j in range(n_side):
            world.add_dyad(d, position=(i * 1.2 * d, j * 1.2 * d, 0.02))
    return world


def step_microseconds(world, steps, one_at_a_time):
    begin = time.perf_counter()
    if one_at_a_time:
        for _ in range(steps):
            world.step(1)
    else:
        world.step(steps)
    return 1e6 * (time.perf_counter() - begin) / steps


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--flow-time", type=float, default=1.0, help="s of flow of the run")
    a = parser.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    for label, callback in (("no callback", False), ("on_interval every interval", True)):
        results = [run_seconds(root, a.flow_time, callback) for _ in range(a.repeat)]
        best = min(r[0] for r in results)
        print(f"run, {label}: best of {a.repeat} {best:.3f} s stepping ({results[0][1]} calls)")
    for name, n_side in (("one dyad on a plate", 1), ("a bed of 144 dyads", 12)):
        world = bed(n_side)
        world.step(1000)  # past the first contacts
        # interleaved, so that both see the same states of the settling bed.
        loops, blocks = [], []
        for _ in range(a.repeat):
            loops.append(step_microseconds(world, 1000, True))
            blocks.append(step_microseconds(world, 1000, False))
        loop, block = min(loops), min(blocks)
        print(f"world, {name}: step(1) in a loop {loop:.1f} us a step, step(1000) {block:.1f} us "
              f"a step")


if __name__ == "__main__":
    main()
