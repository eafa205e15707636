"""a results folder (or an ensemble's, a sweep's) read as numpy record arrays and dicts."""
import json
import os
from pathlib import Path

import numpy as np

from talus import _core


def read_csv(path):
    """a talus csv (one header line of names, numbers below) as a record array, one field a
    column in the header's order, float64; a file with only its header gives zero rows."""
    path = Path(path)
    with open(path, encoding="utf-8") as f:
        names = f.readline().strip().split(",")
        rows = f.read()
    if rows.strip():
        values = np.loadtxt(rows.splitlines(), delimiter=",", ndmin=2, dtype=np.float64)
    else:
        values = np.zeros((0, len(names)))
    if values.shape[1] != len(names):
        raise _core.InputError(f"{path}: {values.shape[1]} columns under {len(names)} names")
    dtype = np.dtype([(name, np.float64) for name in names])
    return np.rec.fromarrays([values[:, i] for i in range(len(names))], dtype=dtype)


def _to_pandas(records):
    try:
        import pandas
    except ImportError as e:
        raise ImportError("to_pandas needs pandas, which talus does not require") from e
    return pandas.DataFrame.from_records(records)


class Table(np.recarray):
    """a record array with .to_pandas() (where pandas is installed)."""

    def to_pandas(self):
        return _to_pandas(np.asarray(self))


def _table(path):
    return read_csv(path).view(Table)


def _json(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


class Results:
    """one run's folder: its records as record arrays, run.json and summary.json as dicts."""

    def __init__(self, dir):
        self.dir = Path(dir)
        if not (self.dir / "run.json").is_file() and not (self.dir / "wall_forces.csv").is_file():
            raise _core.InputError(f"{self.dir}: no talus run here (no run.json)")

    def _csv(self, name):
        path = self.dir / name
        if not path.is_file():
            raise _core.InputError(f"{path}: not written (an unfinished run leaves .part files)")
        return _table(path)

    @property
    def wall_forces(self):
        """wall_forces.csv: t and the end wall's segment, total force and moment per width."""
        return self._csv("wall_forces.csv")

    @property
    def energy(self):
        return self._csv("energy.csv")

    @property
    def flow_window(self):
        return self._csv("flow_window.csv")

    @property
    def overflow(self):
        """overflow.csv (runs with barriers), else None."""
        return self._csv("overflow.csv") if (self.dir / "overflow.csv").is_file() else None

    @property
    def smoothed(self):
        return self._csv("smoothed.csv")

    @property
    def barriers(self):
        """each barrier's record, by name (run.json's "barriers"), the end wall's left out."""
        out = {}
        for entry in self.run.get("barriers", []):
            name = entry.get("file", "")
            if name.startswith("wall_forces_") and (self.dir / name).is_file():
                out[entry.get("name", name[len("wall_forces_"):-len(".csv")])] = self._csv(name)
        return out

    @property
    def run(self):
        return _json(self.dir / "run.json")

    @property
    def summary(self):
        return _json(self.dir / "summary.json")

    @property
    def scenario(self):
        from talus.scenario import Scenario
        return Scenario.from_dict(self.run["scenario"])

    def report(self, lambda_s3=None, df=None, residual_window=None, flow_time=None,
               flow_pool=0.05, compare=None, paper_values=None):
        """talus report with its options: summary.json, smoothed.csv, the figures and
        report.html made again; returns the new summary."""
        _core.write_report(os.fspath(self.dir), lambda_s3, df, residual_window, flow_time,
                           flow_pool, None if compare is None else os.fspath(compare),
                           None if paper_values is None else os.fspath(paper_values))
        return self.summary

    def __repr__(self):
        return f"<talus.Results {self.dir}>"


class Ensemble:
    """an ensemble's or a sweep's folder: its table (ensemble.csv, ensemble.json) and its cases
    (the folders under cases/ that hold a run) as Results, by their path under cases/."""

    def __init__(self, dir):
        self.dir = Path(dir)
        if not (self.dir / "cases").is_dir():
            raise _core.InputError(f"{self.dir}: no ensemble or sweep here (no cases/)")

    @property
    def table(self):
        """ensemble.csv as a record array of texts (its point and metric columns)."""
        path = self.dir / "ensemble.csv"
        if not path.is_file():
            raise _core.InputError(f"{path}: not written (talus ensemble --tables-only makes it)")
        import csv
        with open(path, encoding="utf-8", newline="") as f:
            rows = list(csv.reader(f))
        names, rows = rows[0], rows[1:]
        columns = []
        for i in range(len(names)):
            column = [r[i] if i < len(r) else "" for r in rows]
            try:
                columns.append(np.array([float(v) if v != "" else np.nan for v in column]))
            except ValueError:
                columns.append(np.array(column, dtype=str))
        return np.rec.fromarrays(columns, names=names).view(Table) if rows else None

    @property
    def json(self):
        return _json(self.dir / "ensemble.json")

    @property
    def cases(self):
        found = sorted(p.parent for p in (self.dir / "cases").rglob("run.json"))
        return {str(p.relative_to(self.dir / "cases")): Results(p) for p in found}

    def __repr__(self):
        return f"<talus.Ensemble {self.dir}>"
