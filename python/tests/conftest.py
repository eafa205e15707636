"""the module's tests: the small flume of the c++ run tests (tests/support/small_flume.h),
run once by the command line and once by the module, shared by the tests."""
import filecmp
import os
import subprocess
from pathlib import Path

import pytest

import talus

SOURCE = Path(os.environ.get("TALUS_SOURCE", Path(__file__).resolve().parents[2]))
TALUS_BIN = Path(os.environ.get("TALUS_BIN", SOURCE / "build" / "talus"))
SCENARIO = SOURCE / "scenarios" / "L44-H15-a40.toml"
# 10 x 4 cm of dyads behind a gate 2 cm from the end wall, settled 0.1 s, flowing 0.1 s.
SMALL = {"flume.length": 0.12, "sample.length": 0.10, "sample.height": 0.04,
         "settling.max_time": 0.1, "run.flow_time": 0.1}
# what differs between two runs of one scenario: the clock, and the lock while it runs.
UNCOMPARED = {"timing.json", ".talus-lock"}


def run_files(folder):
    """every file of a run's folder, by its path inside it, the uncompared left out."""
    folder = Path(folder)
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*")
                  if p.is_file() and p.name not in UNCOMPARED)


def differing_files(a, b):
    """the files of two run folders that are not byte-equal (or are in one only)."""
    fa, fb = run_files(a), run_files(b)
    different = sorted(set(fa) ^ set(fb))
    for name in sorted(set(fa) & set(fb)):
        if not filecmp.cmp(Path(a) / name, Path(b) / name, shallow=False):
            different.append(name)
    return different


@pytest.fixture(scope="session")
def small_scenario():
    return talus.Scenario.load(SCENARIO, set=SMALL)


@pytest.fixture(scope="session")
def cli_run(tmp_path_factory):
    """the small flume by `talus run`, one thread (a folder named `run`, as the module's, so
    the report's labels match)."""
    out = tmp_path_factory.mktemp("cli") / "run"
    command = [str(TALUS_BIN), "run", str(SCENARIO), "--out", str(out), "--threads", "1"]
    for key, value in SMALL.items():
        command += ["--set", f"{key}={value}"]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL,
                   env=os.environ | {"TALUS_PYTHON": os.environ.get("TALUS_PYTHON",
                                                                    "/usr/bin/python3")})
    return out


class Recorder:
    """an on_interval callback that copies what the tests compare."""

    def __init__(self):
        self.calls = []
        self.last_settling = None
        self.last_flow = None

    def __call__(self, view):
        order = view.body_ids.argsort()
        seen = {
            "phase": view.phase, "interval": view.interval, "time": view.time,
            "spheres": view.sphere_positions.shape, "radii": view.radii.shape,
            "bodies": view.body_positions.shape, "orientations": view.orientations.shape,
            "body_positions": view.body_positions[order].copy(),
            "orientations_wxyz": view.orientations[order].copy(),
            "sphere_positions": view.sphere_positions.copy(),
            "segment_forces": {k: v.copy() for k, v in view.segment_forces.items()},
            "wall_forces": view.wall_forces.copy(),
            "writeable": view.sphere_positions.flags.writeable,
            "owns": view.sphere_positions.flags.owndata,
        }
        self.calls.append({k: seen[k] for k in ("phase", "interval", "time")})
        if view.phase == "settling":
            self.last_settling = seen
        else:
            self.last_flow = seen


@pytest.fixture(scope="session")
def module_run(tmp_path_factory, small_scenario):
    """the same run by talus.run, a callback every 10 ms of simulated time."""
    out = tmp_path_factory.mktemp("module") / "run"
    recorder = Recorder()
    result = talus.run(small_scenario, out=out, threads=1, on_interval=recorder, every=0.01)
    return out, result, recorder
