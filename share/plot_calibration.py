"""draws a calibration (talus calibrate): the misfit over each pair of its keys (the lowest over
the other keys, the best set outlined), and each target metric against each key with the other
keys held at the best point's values (mean and 95 % interval, the target dashed).
usage: plot_calibration.py calibration.json FIGURES_DIR"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

summary_file, out_dir = sys.argv[1:3]
with open(summary_file) as f:
    cal = json.load(f)
keys = cal["params"]
points = cal["points"]
best = next((p for p in points if p["label"] == cal["best"]), None)


def nan(x):
    return float("nan") if x is None else x


def values_of(key):
    """the key's values in the plan's order."""
    seen = []
    for p in points:
        if p["params"][key] not in seen:
            seen.append(p["params"][key])
    return seen


def short(key):
    return key.split(".")[-1]


# the misfit map: one panel a pair of keys (a single key: the misfit against it).
pairs = [(a, b) for i, a in enumerate(keys) for b in keys[i + 1:]]
if pairs:
    fig, axes = plt.subplots(1, len(pairs), figsize=(5.2 * len(pairs), 4.4), dpi=110,
                             squeeze=False)
    for ax, (a, b) in zip(axes[0], pairs):
        va, vb = values_of(a), values_of(b)
        grid = [[float("nan")] * len(va) for _ in vb]
        in_set = [[False] * len(va) for _ in vb]
        for p in points:
            i, j = va.index(p["params"][a]), vb.index(p["params"][b])
            m = nan(p["misfit"])
            if not math.isnan(m) and (math.isnan(grid[j][i]) or m < grid[j][i]):
                grid[j][i] = m
            in_set[j][i] = in_set[j][i] or p["in_best_set"]
        shown = [[math.log10(x) if x > 0 else float("nan") for x in row] for row in grid]
        image = ax.imshow(shown, origin="lower", cmap="viridis_r", aspect="auto")
        finite = [x for row in shown for x in row if not math.isnan(x)]
        middle = sum(finite) / len(finite) if finite else 0
        for j, row in enumerate(grid):
            for i, m in enumerate(row):
                if not math.isnan(m):
                    ax.text(i, j, f"{m:.3g}", ha="center", va="center", fontsize=7,
                            color="white" if shown[j][i] > middle else "black")
                if in_set[j][i]:
                    ax.add_patch(plt.Rectangle((i - 0.5, j - 0.5), 1, 1, fill=False,
                                               edgecolor="tab:red", linewidth=2))
        ax.set_xticks(range(len(va)), va)
        ax.set_yticks(range(len(vb)), vb)
        ax.set_xlabel(a)
        ax.set_ylabel(b)
        fig.colorbar(image, ax=ax, label="log10 misfit (lowest over the other keys)")
    fig.suptitle("misfit: mean z² over the targets; red: the best set", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "calibration-misfit.png"))
    plt.close(fig)
else:
    fig, ax = plt.subplots(figsize=(6, 4), dpi=110)
    key = keys[0] if keys else "point"
    labels = [p["params"].get(key, p["label"]) for p in points]
    ax.bar(range(len(points)), [nan(p["misfit"]) for p in points],
           color=["tab:red" if p["in_best_set"] else "tab:blue" for p in points])
    ax.set_xticks(range(len(points)), labels)
    ax.set_yscale("log")
    ax.set_xlabel(key)
    ax.set_ylabel("misfit (mean z²)")
    ax.set_title("misfit; red: the best set", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "calibration-misfit.png"))
    plt.close(fig)

# each metric against each key, the others at the best point's values.
targets = cal["targets"]
if best and targets and keys:
    fig, axes = plt.subplots(len(targets), len(keys), figsize=(3.4 * len(keys),
                                                                 2.3 * len(targets)),
                             dpi=90, squeeze=False)
    for r, t in enumerate(targets):
        for c, key in enumerate(keys):
            ax = axes[r][c]
            others = {k: v for k, v in best["params"].items() if k != key}
            line = [p for p in points
                    if all(p["params"][k] == v for k, v in others.items())]
            values = values_of(key)
            xs, mean, err = [], [], []
            for p in line:
                m = p["metrics"][t["metric"]]
                if m["mean"] is None:
                    continue
                xs.append(values.index(p["params"][key]))
                mean.append(m["mean"])
                low, high = m["ci95"]
                err.append(0 if low is None else (high - low) / 2)
            ax.errorbar(xs, mean, yerr=err, fmt="-o", color="tab:blue", capsize=3, markersize=3)
            ax.axhline(t["value"], color="tab:red", linestyle="--", linewidth=1)
            ax.set_xticks(range(len(values)), values, fontsize=7)
            ax.tick_params(axis="y", labelsize=7)
            if r == len(targets) - 1:
                ax.set_xlabel(key, fontsize=8)
            if c == 0:
                ax.set_ylabel(t["metric"].replace("curves.", "").replace("flow_state.", ""),
                              fontsize=7)
            ax.grid(alpha=0.3)
    fig.suptitle(f"each target against each key, the others at the best point;\n"
                 f"{cal['best']}; dashed: the target", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "calibration-metrics.png"))
    plt.close(fig)
