"""draws a calibration sweep: the metric against the swept value, each seed and the mean, and
the target. usage: plot_calibration.py calibration.json calibration.csv out.png"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

summary_file, table_file, out_file = sys.argv[1:4]
with open(summary_file) as f:
    summary = json.load(f)
with open(table_file) as f:
    rows = list(csv.DictReader(f))
key, metric = summary["key"], summary["metric"]

def number(text):
    try:
        return float(text)
    except ValueError:
        return None

values = [number(v) for v in summary["values"]]
numeric = all(v is not None for v in values)
positions = values if numeric else list(range(len(values)))
where = {v: p for v, p in zip(summary["values"], positions)}

fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
ax.plot([where[r[key]] for r in rows], [float(r[metric]) for r in rows], "o", color="0.6",
        label="each seed")
mean = [v if v is not None else float("nan") for v in summary["mean"]]
per_value = summary.get("per_value", [])
low = [p["ci95"][0] for p in per_value]
high = [p["ci95"][1] for p in per_value]
if per_value and all(x is not None for x in low + high):
    ax.errorbar(positions, mean, yerr=[[m - lo for m, lo in zip(mean, low)],
                                       [hi - m for m, hi in zip(mean, high)]],
                fmt="-s", color="tab:blue", capsize=4, label="mean, 95 % interval")
else:
    ax.plot(positions, mean, "-s", color="tab:blue", label="mean")
ax.axhline(summary["target"], color="tab:red", linestyle="--", label=f"target {summary['target']:g}")
if not numeric:
    ax.set_xticks(positions, summary["values"])
ax.set_xlabel(key)
ax.set_ylabel(metric)
ax.set_title(f"calibration: {metric} against {key}\n"
             f"closest to the target: {key} = {summary['best']}", fontsize=10)
ax.grid(alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(out_file)
