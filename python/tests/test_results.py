import numpy as np

import talus


def test_results_read_wall_forces_with_the_csvs_columns_and_rows(module_run):
    out, _, _ = module_run
    lines = (out / "wall_forces.csv").read_text().splitlines()
    r = talus.Results(out)
    forces = r.wall_forces
    assert list(forces.dtype.names) == lines[0].split(",")
    assert len(forces) == len(lines) - 1
    last = [float(v) for v in lines[-1].split(",")]
    assert np.array_equal(np.array(forces[-1].tolist()), np.array(last))
    assert len(r.energy) > 0 and "E_translational" in r.energy.dtype.names
    assert r.flow_window.dtype.names == ("t", "grain", "z", "v_x")
    # the flow window holds no grain in so short a flume: its header alone, zero rows.
    assert len(r.flow_window) == 0
    # the mass past each barrier, the end wall the only one.
    assert r.overflow.dtype.names == ("t", "end") and len(r.overflow) == len(forces)
    assert r.barriers == {}


def test_results_dicts_and_report(module_run, tmp_path):
    out, result, _ = module_run
    r = talus.Results(out)
    assert r.run["spheres"] == result.spheres
    assert r.summary["test"] == r.run["test"]
    assert r.scenario.to_dict() == r.run["scenario"]
    # talus report --lambda: the smoothing given is the one used.
    import shutil
    copy = tmp_path / "run"
    shutil.copytree(out, copy)
    summary = talus.Results(copy).report(lambda_s3=1e-5)
    assert "1e-05" in (copy / "summary.json").read_text()
    assert summary["test"] == r.summary["test"]


def test_ensemble_reads_its_cases(module_run, tmp_path):
    out, _, _ = module_run
    import shutil
    shutil.copytree(out, tmp_path / "cases" / "seed-1")
    (tmp_path / "ensemble.csv").write_text("point,metric,mean\na,curves.F_total.peak,1.5\n")
    e = talus.Ensemble(tmp_path)
    assert list(e.cases) == ["seed-1"]
    assert len(e.cases["seed-1"].wall_forces) == len(talus.Results(out).wall_forces)
    assert e.table["mean"][0] == 1.5 and e.table["metric"][0] == "curves.F_total.peak"


def test_a_folder_without_a_run_is_refused(tmp_path):
    import pytest
    with pytest.raises(talus.InputError):
        talus.Results(tmp_path)
