#!/usr/bin/env python3
"""the time-step convergence study's table and figure, from the runs' files.

usage: convergence_tables.py RESULTS_DIR --doc docs/convergence.md [--figure FIGURE.png]

reads RESULTS_DIR/dt-<C_dt>/ (one settled packing, flows at each run.dt_factor) and
RESULTS_DIR/seed-<n>/ (full runs at the default, one seed each): their summary.json, run.json
and the wall time their .log ends with. the default rule: the largest C_dt whose every metric
differs from the finest run by less than the seeds' spread (their sample standard deviation).
every number is read from a file talus wrote; a missing run is named, never filled in.
"""
import argparse
import glob
import os
import re
import statistics

from readme_block import load, write_block

BEGIN, END = "<!-- convergence:begin -->", "<!-- convergence:end -->"

# (key, label, unit, scale, how to read it from summary.json)
METRICS = [
    ("peak", "F_total peak", "N/m", 1, lambda s: s["curves"]["F_total"]["peak"]),
    ("peak_time", "time of peak", "ms", 1e3, lambda s: s["curves"]["F_total"]["peak_time_s"]),
    ("residual", "residual", "N/m", 1, lambda s: s["curves"]["F_total"]["residual"]),
    ("first_load", "first load", "ms", 1e3,
     lambda s: s["curves"]["F_total"]["first_load_time_s"]),
    ("thickness", "flow thickness", "mm", 1e3, lambda s: s["flow_state"]["thickness_m"]),
]


def wall_time(folder):
    try:
        with open(folder + ".log") as f:
            found = re.findall(r"wall time ([0-9.]+) s", f.read())
    except OSError:
        return None
    return float(found[-1]) if found else None


def facts(folder):
    summary = load(os.path.join(folder, "summary.json"))
    run = load(os.path.join(folder, "run.json"))
    row = {k: read(summary) * scale for k, _, _, scale, read in METRICS}
    row["dt_us"] = run["dt_s"] * 1e6
    row["steps"] = run["flow"]["steps"]
    row["wall_s"] = wall_time(folder)
    row["dashpot"] = run["scenario"]["contact"]["dashpot"]
    return row


def runs(results, prefix):
    out = {}
    for folder in sorted(glob.glob(os.path.join(results, prefix + "*"))):
        if os.path.isdir(folder) and os.path.exists(os.path.join(folder, "summary.json")):
            out[os.path.basename(folder)[len(prefix):]] = facts(folder)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results")
    ap.add_argument("--doc", required=True)
    ap.add_argument("--figure")
    a = ap.parse_args()
    factors = runs(a.results, "dt-")
    seeds = runs(a.results, "seed-")
    order = sorted(factors, key=float)
    lines = []
    if not order or len(seeds) < 2:
        raise SystemExit(f"convergence: too few runs in {a.results} "
                         f"(factors {order}, seeds {sorted(seeds)})")
    finest = factors[order[0]]
    spread = {k: statistics.stdev(s[k] for s in seeds.values()) for k, *_ in METRICS}
    mean = {k: statistics.fmean(s[k] for s in seeds.values()) for k, *_ in METRICS}
    head = "| C_dt | dt (µs) | flow steps | " + " | ".join(
        f"{label} ({unit})" for _, label, unit, *_ in METRICS) + " | every metric within the spread |"
    lines += [head, "|" + " --- |" * (4 + len(METRICS))]
    for f in order:
        r = factors[f]
        cells, inside = [], True
        for k, *_ in METRICS:
            d = r[k] - finest[k]
            inside &= abs(d) < spread[k]
            cells.append(f"{r[k]:.4g}" + ("" if f == order[0] else f" ({d:+.3g})"))
        verdict = "reference" if f == order[0] else ("yes" if inside else "no")
        lines.append(f"| {f} | {r['dt_us']:.3g} | {r['steps']:,} | " + " | ".join(cells) +
                     f" | {verdict} |")
    lines.append(f"| seeds {', '.join(sorted(seeds))} at {seeds[min(seeds)]['dt_us']:.3g} µs: "
                 "mean | | | " + " | ".join(f"{mean[k]:.4g}" for k, *_ in METRICS) + " | |")
    lines.append("| seeds: standard deviation (the spread) | | | " +
                 " | ".join(f"{spread[k]:.3g}" for k, *_ in METRICS) + " | |")
    lines.append("| seeds: max - min | | | " + " | ".join(
        f"{max(s[k] for s in seeds.values()) - min(s[k] for s in seeds.values()):.3g}"
        for k, *_ in METRICS) + " | |")
    # the rule holds for every factor up to the chosen one, not only the chosen one.
    largest = None
    for f in order[1:]:
        if all(abs(factors[f][k] - finest[k]) < spread[k] for k, *_ in METRICS):
            largest = f
        else:
            break
    walls = [(f, factors[f]["wall_s"]) for f in order if factors[f]["wall_s"]]
    text = "\n".join(lines) + "\n\n"
    text += (f"The largest C_dt with every metric of it and of every finer C_dt within the seeds' "
             f"spread of the {order[0]} run: **{largest or 'none'}**.\n")
    if walls:
        text += ("\nWall time of each flow (1 thread, two runs at once on the 2-core machine, "
                 "not a speed figure): " +
                 ", ".join(f"C_dt {f}: {w:,.0f} s" for f, w in walls) + ".\n")
    write_block(BEGIN + "\n" + text + END + "\n", BEGIN, END, readme=a.doc,
                program="convergence")
    print(text)
    if a.figure:
        plot(factors, order, seeds, spread, mean, a.figure)


def plot(factors, order, seeds, spread, mean, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(METRICS), figsize=(3.2 * len(METRICS), 3.0))
    x = [float(f) for f in order]
    for ax, (k, label, unit, *_) in zip(axes, METRICS):
        y = [factors[f][k] for f in order]
        ref = factors[order[0]][k]
        ax.axhspan(ref - spread[k], ref + spread[k], color="0.85", label="finest ± seeds' s.d.")
        ax.plot(x, y, "o-", color="C0", label="one packing")
        ax.plot([0.1] * len(seeds), [s[k] for s in seeds.values()], "x", color="C3",
                label="seeds at 0.1")
        ax.set_title(f"{label} ({unit})", fontsize=9)
        ax.set_xlabel("run.dt_factor")
        ax.tick_params(labelsize=8)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


if __name__ == "__main__":
    main()
