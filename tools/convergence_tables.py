#!/usr/bin/env python3
"""the time-step convergence study's table and figure, from the runs' files.

usage: convergence_tables.py RESULTS_DIR... --doc docs/convergence.md [--figure FIGURE.png]
                              [--seeds-figure FIGURE.png]

reads, in each RESULTS_DIR, dt-<C_dt>/ (one settled packing, flows at each run.dt_factor),
seed-<n>/ (full runs at c_dt 0.1, one seed each) and dt-<C_dt>-seed-<n>/ (full runs at a
larger factor): their summary.json, run.json and timing.json (or the wall time their .log ends
with). two blocks of the doc: the one-packing series (written only where its runs are there)
and the seeds' means (the default rule: the largest C_dt whose seeds' mean differs from the
0.1 seeds' mean by less than their sample standard deviation in every metric). every number is read from a file talus wrote; a missing run is named, never
filled in.
"""
import argparse
import glob
import os
import random
import re
import statistics

from readme_block import load, write_block

BEGIN, END = "<!-- convergence:begin -->", "<!-- convergence:end -->"
SEEDS_BEGIN, SEEDS_END = "<!-- convergence-seeds:begin -->", "<!-- convergence-seeds:end -->"

# (key, label, unit, scale, how to read it from summary.json)
METRICS = [
    ("peak", "F_total peak", "N/m", 1, lambda s: s["curves"]["F_total"]["peak"]),
    ("peak_time", "time of peak", "ms", 1e3, lambda s: s["curves"]["F_total"]["peak_time_s"]),
    ("residual", "residual", "N/m", 1, lambda s: s["curves"]["F_total"]["residual"]),
    ("first_load", "first load", "ms", 1e3,
     lambda s: s["curves"]["F_total"]["first_load_time_s"]),
    ("thickness", "flow thickness", "mm", 1e3,
     lambda s: s["flow_state"]["pooled"]["thickness_m"]),
]


def wall_time(folder):
    """the run's own wall time: timing.json, else the line its .log ends with."""
    try:
        return load(os.path.join(folder, "timing.json"))["wall_seconds"]["total"]
    except (OSError, KeyError):
        pass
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
    return row


def runs(results, pattern):
    """folder name -> facts, for the folders whose name matches pattern (its group 1: the key),
    over the results folders in turn (a later folder's run of a name wins)."""
    out = {}
    for where in results:
        for folder in sorted(glob.glob(os.path.join(where, "*"))):
            m = re.fullmatch(pattern, os.path.basename(folder))
            if m and os.path.exists(os.path.join(folder, "summary.json")):
                out[m.group(1)] = facts(folder)
    return out


# student's t, two-sided 95 %, by whole degrees of freedom (welch's are rounded down: wider).
T975 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228]


def welch(xs, ys):
    """difference of means mean(xs) - mean(ys) and its welch 95 % interval."""
    mx, my = statistics.fmean(xs), statistics.fmean(ys)
    vx, vy = statistics.variance(xs) / len(xs), statistics.variance(ys) / len(ys)
    d = mx - my
    if vx + vy == 0:
        return d, d, d
    df = (vx + vy) ** 2 / (vx ** 2 / (len(xs) - 1) + vy ** 2 / (len(ys) - 1))
    t = T975[min(len(T975), max(1, int(df))) - 1] if df < 11 else 1.96 + 2.5 / df
    half = t * (vx + vy) ** 0.5
    return d, d - half, d + half


def within(a, b, spread):
    return all(abs(a[k] - b[k]) < spread[k] for k, *_ in METRICS)


def packing_table(factors, finest, spread):
    order = sorted(factors, key=float)
    lines = ["| C_dt | dt (µs) | flow steps | " + " | ".join(
        f"{label} ({unit})" for _, label, unit, *_ in METRICS) +
        " | every metric within the spread |", "|" + " --- |" * (4 + len(METRICS))]
    for f in order:
        r = factors[f]
        cells = [f"{r[k]:.4g}" + ("" if f == order[0] else f" ({r[k] - finest[k]:+.3g})")
                 for k, *_ in METRICS]
        verdict = "reference" if f == order[0] else ("yes" if within(r, finest, spread) else "no")
        lines.append(f"| {f} | {r['dt_us']:.3g} | {r['steps']:,} | " + " | ".join(cells) +
                     f" | {verdict} |")
    return lines


def seeds_table(groups, spread):
    """groups: C_dt -> {seed: facts}; the means against the 0.1 seeds' mean."""
    base = groups["0.1"]
    mean = {f: {k: statistics.fmean(r[k] for r in g.values()) for k, *_ in METRICS}
            for f, g in groups.items()}
    lines = ["| C_dt | seeds | " + " | ".join(
        f"{label} ({unit}): mean ± s.d." for _, label, unit, *_ in METRICS) +
        " | every mean within the 0.1 seeds' s.d. of theirs |",
        "|" + " --- |" * (3 + len(METRICS))]
    for f in sorted(groups, key=float):
        g = groups[f]
        cells = []
        for k, *_ in METRICS:
            sd = statistics.stdev(r[k] for r in g.values()) if len(g) > 1 else float("nan")
            d = "" if f == "0.1" else f" ({mean[f][k] - mean['0.1'][k]:+.3g})"
            cells.append(f"{mean[f][k]:.4g} ± {sd:.2g}{d}")
        verdict = ("reference" if f == "0.1" else
                   "yes" if within(mean[f], mean["0.1"], spread) and len(g) == len(base) else "no")
        lines.append(f"| {f} | {', '.join(sorted(g))} | " + " | ".join(cells) + f" | {verdict} |")
    lines += ["", "Each mean minus the 0.1 seeds' mean, with welch's 95 % interval (an interval that "
              "holds 0: the seeds cannot tell the step from 0.1's):", "",
              "| C_dt | " + " | ".join(f"{label} ({unit})" for _, label, unit, *_ in METRICS) + " |",
              "|" + " --- |" * (1 + len(METRICS))]
    for f in sorted(groups, key=float):
        if f == "0.1" or len(groups[f]) < 2:
            continue
        cells = []
        for k, *_ in METRICS:
            d, lo, hi = welch([r[k] for r in groups[f].values()], [r[k] for r in base.values()])
            cells.append(f"{d:+.3g} ({lo:+.3g} to {hi:+.3g})" + ("" if lo <= 0 <= hi else " ≠ 0"))
        lines.append(f"| {f} | " + " | ".join(cells) + " |")
    largest = "0.1"
    for f in sorted(groups, key=float):
        if float(f) <= 0.1:
            continue
        if len(groups[f]) == len(base) and within(mean[f], mean["0.1"], spread):
            largest = f
        else:
            break
    return lines, mean, largest


def spread_line(base, spread):
    return (f"The spread, the sample standard deviation of seeds {', '.join(sorted(base, key=int))} "
            "at C_dt 0.1 (settled and flowing): " + ", ".join(
                f"{label} {spread[k]:.3g} {unit}" for k, label, unit, *_ in METRICS) +
            "; their max − min: " + ", ".join(
                f"{max(r[k] for r in base.values()) - min(r[k] for r in base.values()):.3g}"
                for k, *_ in METRICS) + ".")


def packing_block(factors, base, spread):
    order = sorted(factors, key=float)
    lines = ["From one packing (seed 1's), each C_dt against the finest, " + order[0] + ":", ""]
    lines += packing_table(factors, factors[order[0]], spread)
    lines += ["", spread_line(base, spread), ""]
    largest_packing = None
    for f in order[1:]:
        if within(factors[f], factors[order[0]], spread):
            largest_packing = f
        else:
            break
    lines.append("The largest C_dt with every metric of it and of every finer C_dt within that "
                 f"spread of the {order[0]} run (the issue's rule): "
                 f"**{largest_packing or 'none, not even 0.1'}**.")
    walls = [(f, factors[f]["wall_s"]) for f in order if factors[f]["wall_s"]]
    if walls:
        lines += ["", "Wall time of each flow from the packing (1 thread, two runs at once on the "
                  "2-core machine, not a speed figure): " +
                  ", ".join(f"C_dt {f}: {w:,.0f} s" for f, w in walls) + "."]
    return lines


def no_effect_pass_rate(n_base, n_other, trials=4000):
    """how often a step that changes nothing passes the seeds' rule: n_base and n_other seeds of
    normal metrics with one mean, every metric's mean difference within the base seeds' s.d.
    (monte carlo, a fixed seed: the same text each time)."""
    rng = random.Random(1)
    passed = 0
    for _ in range(trials):
        ok = True
        for _ in METRICS:
            base = [rng.gauss(0, 1) for _ in range(n_base)]
            other = [rng.gauss(0, 1) for _ in range(n_other)]
            if abs(statistics.fmean(other) - statistics.fmean(base)) >= statistics.stdev(base):
                ok = False
        passed += ok
    return passed / trials


def equal_spread_range(n_other, n_base, trials=20000):
    """the 2.5 % and 97.5 % points of s.d.(n_other seeds) / s.d.(n_base seeds) when both come
    from one normal spread (monte carlo, a fixed seed: the same text each time). for 6 and 6
    seeds the f distribution gives 0.374 to 2.67."""
    rng = random.Random(2)
    ratios = sorted(statistics.stdev([rng.gauss(0, 1) for _ in range(n_other)]) /
                    statistics.stdev([rng.gauss(0, 1) for _ in range(n_base)])
                    for _ in range(trials))
    return ratios[int(0.025 * trials)], ratios[int(0.975 * trials) - 1]


def spread_lines(groups):
    """whether a step changes the seed-to-seed spread: each factor's s.d. over the 0.1 seeds',
    metric by metric, against the range that ratio takes for one spread."""
    base = groups["0.1"]
    lines = []
    for f in sorted((f for f in groups if f != "0.1" and len(groups[f]) >= 2), key=float):
        lo, hi = equal_spread_range(len(groups[f]), len(base))
        parts = []
        for k, label, *_ in METRICS:
            a = statistics.stdev(r[k] for r in groups[f].values())
            b = statistics.stdev(r[k] for r in base.values())
            ratio = a / b if b > 0 else float("inf")
            parts.append(f"{label} {ratio:.2f}" + ("" if lo <= ratio <= hi else " (outside)"))
        lines += ["", f"Does C_dt {f} change the seeds' spread? Its seeds' standard deviation over "
                  f"the 0.1 seeds', metric by metric: {', '.join(parts)}; for {len(groups[f])} "
                  f"and {len(base)} seeds of one spread that ratio lies within {lo:.2f} to "
                  f"{hi:.2f} 95 % of the time (monte carlo, normal metrics)."]
    return lines


def seeds_block(groups, spread):
    lines = ["The seeds at each C_dt, settled and flowing (in brackets: the mean minus the 0.1 "
             "seeds' mean):", ""]
    table, mean, largest = seeds_table(groups, spread)
    lines += table
    lines += ["", spread_line(groups["0.1"], spread)]
    lines += spread_lines(groups)
    lines += ["",
              "The largest C_dt whose seeds' mean, and every finer C_dt's, lies within the "
              f"0.1 seeds' standard deviation of their mean in every metric: **{largest}**."]
    n = len(groups["0.1"])
    lines += ["", "How far the rule can be read: a step that changes nothing passes it with "
              f"probability {no_effect_pass_rate(n, n):.2f} at {n} seeds a step, "
              f"{no_effect_pass_rate(2 * n, 2 * n):.2f} at {2 * n} (monte carlo, normal metrics); "
              "a \"no\" with every welch interval holding 0 is the seeds' noise as much as the "
              "step's."]
    walls = {f: [r["wall_s"] for r in g.values() if r["wall_s"]] for f, g in groups.items()}
    if any(walls.values()):
        lines += ["", "Wall time of a run, settling and flow (1 thread, two runs at once on the "
                  "2-core machine, not a speed figure): " + ", ".join(
                      f"C_dt {f}: {statistics.fmean(w):,.0f} s (mean of {len(w)})"
                      for f, w in sorted(walls.items(), key=lambda x: float(x[0])) if w) + "."]
    return lines, mean


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("results", nargs="+", help="folders of runs (data/convergence: the record)")
    ap.add_argument("--doc", required=True)
    ap.add_argument("--figure", help="the one-packing series' figure (where its runs are there)")
    ap.add_argument("--seeds-figure", help="the seeds' figure")
    a = ap.parse_args()
    factors = runs(a.results, r"dt-([0-9.]+)")
    groups = {"0.1": runs(a.results, r"seed-([0-9]+)")}
    for f in ["0.2", "0.3", "0.4"]:
        g = runs(a.results, rf"dt-{re.escape(f)}-seed-([0-9]+)")
        if g:
            groups[f] = g
    if len(groups["0.1"]) < 2 or len(groups) < 2:
        raise SystemExit(f"convergence: too few runs in {' '.join(a.results)} (seeds at 0.1: "
                         f"{sorted(groups['0.1'], key=int)}, factors with seeds: {sorted(groups)})")
    spread = {k: statistics.stdev(r[k] for r in groups["0.1"].values()) for k, *_ in METRICS}
    lines, mean = seeds_block(groups, spread)
    text = "\n".join(lines) + "\n"
    write_block(SEEDS_BEGIN + "\n" + text + SEEDS_END + "\n", SEEDS_BEGIN, SEEDS_END,
                readme=a.doc, program="convergence")
    print(text)
    if a.seeds_figure:
        plot_seeds(groups, mean, spread, a.seeds_figure)
    if not factors:
        print("convergence: no one-packing runs (dt-<C_dt>) in "
              f"{' '.join(a.results)}: that block is left as it stands")
        return
    text = "\n".join(packing_block(factors, groups["0.1"], spread)) + "\n"
    write_block(BEGIN + "\n" + text + END + "\n", BEGIN, END, readme=a.doc, program="convergence")
    print(text)
    if a.figure:
        plot(factors, sorted(factors, key=float), groups, mean, spread, a.figure)


def metric_panels():
    """one panel a metric, side by side."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt.subplots(1, len(METRICS), figsize=(3.2 * len(METRICS), 3.0))


def seeds_and_means(ax, groups, mean, k):
    for f, g in groups.items():
        ax.plot([float(f)] * len(g), [r[k] for r in g.values()], "x", color="C3",
                label="seeds" if f == "0.1" else None)
        ax.plot([float(f)], [mean[f][k]], "s", color="C0", mfc="none", ms=9,
                label="seeds' mean" if f == "0.1" else None)


def finish(fig, axes, path):
    for ax, (_, label, unit, *_) in zip(axes, METRICS):
        ax.set_title(f"{label} ({unit})", fontsize=9)
        ax.set_xlabel("run.dt_factor")
        ax.tick_params(labelsize=8)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def plot_seeds(groups, mean, spread, path):
    fig, axes = metric_panels()
    for ax, (k, *_) in zip(axes, METRICS):
        ref = mean["0.1"][k]
        ax.axhspan(ref - spread[k], ref + spread[k], color="0.88",
                   label="0.1 seeds' mean ± s.d.")
        seeds_and_means(ax, groups, mean, k)
        ax.set_xticks([float(f) for f in sorted(groups, key=float)])
    finish(fig, axes, path)


def plot(factors, order, groups, mean, spread, path):
    fig, axes = metric_panels()
    x = [float(f) for f in order]
    for ax, (k, *_) in zip(axes, METRICS):
        ref = factors[order[0]][k]
        ax.axhspan(ref - spread[k], ref + spread[k], color="0.88",
                   label=f"C_dt {order[0]} ± 0.1 seeds' s.d.")
        ax.plot(x, [factors[f][k] for f in order], "o-", color="C0", label="one packing")
        seeds_and_means(ax, groups, mean, k)
    finish(fig, axes, path)


if __name__ == "__main__":
    main()
