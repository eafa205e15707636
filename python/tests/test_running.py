import json

import numpy as np
import pytest

import talus
import conftest
from conftest import differing_files, run_files


def test_a_run_writes_the_command_lines_bytes(cli_run, module_run):
    out, result, _ = module_run
    assert not result.stopped
    assert len(run_files(out)) > 10  # records, settled sample, summary, figures, report
    assert "report.html" in run_files(out)
    assert differing_files(cli_run, out) == []


def test_the_result_counts_are_run_jsons(module_run):
    out, result, _ = module_run
    run = json.loads((out / "run.json").read_text())
    assert result.spheres == run["spheres"] and result.grains == run["grains"]
    assert result.dt_s == run["dt_s"]


def test_the_callback_comes_every_10_ms_of_each_phase(module_run):
    _, _, recorder = module_run
    flow = [c for c in recorder.calls if c["phase"] == "flow"]
    assert [c["interval"] for c in flow] == list(range(10, 101, 10))
    assert flow[-1]["time"] == pytest.approx(0.1)
    assert all(c["interval"] % 10 == 0 for c in recorder.calls)


def test_the_views_are_the_engines_arrays_read_only(module_run):
    out, result, recorder = module_run
    seen = recorder.last_flow
    assert seen["spheres"] == (result.spheres, 3) and seen["radii"] == (result.spheres,)
    assert seen["bodies"] == (result.grains, 3) and seen["orientations"] == (result.grains, 4)
    assert seen["writeable"] is False and seen["owns"] is False


def test_the_last_settling_view_is_the_settled_sample(module_run):
    out, _, recorder = module_run
    settled = talus.results.read_csv(out / "settled_grains.csv")
    seen = recorder.last_settling
    # the view of the settling's last interval is the state settled_grains.csv is written from.
    xyz = np.column_stack([settled["x_m"], settled["y_m"], settled["z_m"]])
    assert np.array_equal(seen["body_positions"], xyz)
    q = np.column_stack([settled["q_w"], settled["q_x"], settled["q_y"], settled["q_z"]])
    assert np.array_equal(seen["orientations_wxyz"], q)


def test_the_views_wall_loads_are_the_records_row(module_run):
    out, _, recorder = module_run
    forces = talus.Results(out).wall_forces
    seen = recorder.last_flow
    end_wall = [v for k, v in seen["segment_forces"].items()][-1]
    segments = [n for n in forces.dtype.names if n[0] == "F" and n[1:].isdigit()]
    row = forces[-1]
    assert len(end_wall) == len(segments) == 6
    assert end_wall[0] > 1  # the grains have reached the end wall
    # the record rounds to its printed digits.
    assert np.allclose(end_wall, [row[n] for n in segments], rtol=1e-5, atol=1e-6)
    # spheres stay in the flume (x in [0, length], its walls' side of y).
    assert np.all(np.isfinite(seen["sphere_positions"]))
    assert seen["sphere_positions"][:, 0].min() > -0.01
    assert seen["sphere_positions"][:, 0].max() < 0.12 + 0.01


def test_a_view_kept_past_its_call_refuses(small_scenario, tmp_path):
    kept = []

    def stop_at_once(view):
        kept.append(view)
        return False

    result = talus.run(small_scenario, out=tmp_path / "run", threads=1, on_interval=stop_at_once)
    assert result.stopped
    with pytest.raises(RuntimeError, match="valid during the callback only"):
        kept[0].sphere_positions


def test_a_stop_from_the_callback_resumes_to_the_same_bytes(small_scenario, cli_run, tmp_path):
    out = tmp_path / "run"
    stop = lambda view: not (view.phase == "flow" and view.interval == 50)
    result = talus.run(small_scenario, out=out, threads=1, on_interval=stop)
    assert result.stopped
    assert (out / "checkpoint.bin").is_file() and not (out / "run.json").exists()
    again = talus.resume(out, threads=1)
    assert not again.stopped and 0.1 < again.resumed_at_s < 0.3
    assert not (out / "checkpoint.bin").exists()
    assert differing_files(cli_run, out) == []


def test_an_exception_in_the_callback_stops_with_a_checkpoint(small_scenario, tmp_path):
    def fail(view):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        talus.run(small_scenario, out=tmp_path / "run", threads=1, on_interval=fail, every=0.005)
    assert (tmp_path / "run" / "checkpoint.bin").is_file()


def test_an_existing_run_is_refused_without_force(small_scenario, module_run):
    out, _, _ = module_run
    with pytest.raises(talus.InputError):
        talus.run(small_scenario, out=out, threads=1)


def test_ctrl_c_stops_a_run_with_a_checkpoint(tmp_path):
    import os
    import signal
    import threading

    # a longer flow, so that the interrupt comes while the engine steps (without the gil).
    longer = talus.Scenario.load(
        conftest.SCENARIO, set=conftest.SMALL | {"run.flow_time": 5.0})
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            talus.run(longer, out=tmp_path / "run", threads=1)
    finally:
        timer.cancel()
    assert (tmp_path / "run" / "checkpoint.bin").is_file()
    assert not (tmp_path / "run" / "run.json").exists()
