#!/usr/bin/env python3
"""Draws the figures of a talus ensemble or sweep from the tables the C++ side writes.

usage: plot_ensemble.py ENSEMBLE_JSON PAPER_VALUES_JSON

ENSEMBLE_JSON is DIR/ensemble.json (talus::campaign::write_tables). For every point with a
curves file (DIR/curves/<point>.csv: per curve the ensemble mean of the smoothed records and
the 95 % interval of the mean) writes DIR/figures/<point>.png: the six segment forces and the
total force, each mean with its band, the paper's model peaks (and the experiment's where the
paper gives them) marked at the ensemble's time of peak. PNGs go through a temporary name.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display on the machines that run talus
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_curves(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    names = rows[0]
    data = np.array([[float(x) if x else np.nan for x in r] for r in rows[1:]], dtype=float)
    return {n: data[:, i] for i, n in enumerate(names)}


def paper_marks(paper, test):
    # the model's (and the experiment's) peaks per curve, where the paper gives them.
    t = paper.get("tests", {}).get(test, {})
    model = dict(t.get("model", {}).get("peak", {}))
    if "total" in t.get("model", {}):
        model["F_total"] = t["model"]["total"].get("peak")
    experiment = dict(t.get("experiment", {}).get("peak", {}))
    six = t.get("segment_6_spheres_vs_clumps", {}).get("experiment", {})
    if "peak" in six:
        experiment.setdefault("F6", six["peak"])
    return model, experiment


def band(ax, c, name, color, label):
    t = c["t"]
    ax.plot(t, c[name + "_mean"], color=color, lw=1.2, label=label)
    ax.fill_between(t, c[name + "_low"], c[name + "_high"], color=color, alpha=0.25, lw=0)


def mark(ax, point, name, value, color, marker, label):
    if value is None:
        return
    peak_time = point["metrics"].get(f"curves.{name}.peak_time_s", {}).get("mean")
    if peak_time is None:
        return
    ax.plot([peak_time], [value], marker=marker, color=color, ls="none", ms=7, mfc="none",
            label=label)


def draw(point, root, paper, out):
    c = read_curves(os.path.join(root, point["curves"]))
    model, experiment = paper_marks(paper, point["test"])
    n = len(point["cases"])
    fig, (seg, tot) = plt.subplots(1, 2, figsize=(12, 4.5))
    colors = plt.cm.viridis(np.linspace(0, 0.9, 6))
    segments = [k[:-5] for k in c if k.endswith("_mean") and k[:-5].startswith("F")
                and k[:-5][1:].isdigit()]
    for i, name in enumerate(segments):
        color = colors[i % len(colors)]
        band(seg, c, name, color, name)
        mark(seg, point, name, model.get(name), color, "o", None)
        mark(seg, point, name, experiment.get(name), color, "s", None)
    if any(model.get(name) is not None for name in segments):
        seg.plot([], [], "ko", mfc="none", label="paper model peak")
    if any(experiment.get(name) is not None for name in segments):
        seg.plot([], [], "ks", mfc="none", label="experiment peak")
    seg.set_title(f"segment forces: mean of {n} seeds, 95 % band of the mean")
    band(tot, c, "F_total", "C3", "F_total")
    mark(tot, point, "F_total", model.get("F_total"), "k", "o", "paper model peak")
    tot.set_title(f"total force: mean of {n} seeds, 95 % band of the mean")
    for ax in (seg, tot):
        ax.set_xlabel("t from gate removal (s)")
        ax.set_ylabel("force per width (N/m)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"{point['test']} {point['label']}".strip())
    fig.tight_layout()
    part = out + ".part"
    fig.savefig(part, format="png", dpi=120)
    plt.close(fig)
    os.replace(part, out)


def main(argv):
    if len(argv) != 3:
        sys.exit(__doc__)
    with open(argv[1]) as f:
        ensemble = json.load(f)
    paper = {}
    if os.path.exists(argv[2]):
        with open(argv[2]) as f:
            paper = json.load(f)
    root = os.path.dirname(os.path.abspath(argv[1]))
    os.makedirs(os.path.join(root, "figures"), exist_ok=True)
    for point in ensemble["points"]:
        if point.get("curves"):
            draw(point, root, paper, os.path.join(root, point["figure"]))


if __name__ == "__main__":
    main(sys.argv)
