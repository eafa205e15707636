#!/usr/bin/env python3
"""the time-step convergence study's table and figure, from its sweeps' tables.

usage: convergence_tables.py SEEDS_SWEEP [--packing PACKING_SWEEP] --doc docs/convergence.md
                              [--figure FIGURE.png] [--seeds-figure FIGURE.png]

each folder is a `talus sweep` (scenarios/convergence-seeds.toml: seeds settled and flowing at
each run.dt_factor, 0.1 first; scenarios/convergence-packing.toml: one settled packing flowing at
each factor, the finest first) or its record (data/convergence): its ensemble.json, whose
statistics (means, standard deviations, min and max, each point minus the first with welch's
interval) are the C++ ones, read here, never reckoned again; and each case's run.json (the step,
the flow's steps) and timing.json (its wall time). two blocks of the doc: the one-packing series
(written only where its sweep is there) and the seeds' means (the default rule: the largest C_dt
whose seeds' mean differs from the 0.1 seeds' mean by less than their sample standard deviation
in every metric). what stays here is what is no statistic of the runs: the rule's verdicts and
the monte carlo of how far it can be read. a missing run is named, never filled in.
"""
import argparse
import os
import random
import statistics

from readme_block import load, write_block

BEGIN, END = "<!-- convergence:begin -->", "<!-- convergence:end -->"
SEEDS_BEGIN, SEEDS_END = "<!-- convergence-seeds:begin -->", "<!-- convergence-seeds:end -->"

# (key, label, unit, scale, the metric of ensemble.json)
METRICS = [
    ("peak", "F_total peak", "N/m", 1, "curves.F_total.peak"),
    ("peak_time", "time of peak", "ms", 1e3, "curves.F_total.peak_time_s"),
    ("residual", "residual", "N/m", 1, "curves.F_total.residual"),
    ("first_load", "first load", "ms", 1e3, "curves.F_total.first_load_time_s"),
    ("thickness", "flow thickness", "mm", 1e3, "flow_state.pooled.thickness_m"),
]


def number(x, scale=1):
    """a json number in the table's unit; null (no value) as nan."""
    return float("nan") if x is None else x * scale


class Group:
    """one point of a sweep: its factor, the seeds' values and the C++ statistics, each metric
    in the table's unit; the run facts of each case from its run.json and timing.json."""

    def __init__(self, root, point):
        factors = [s.split("=", 1)[1] for s in point["set"] if s.startswith("run.dt_factor=")]
        if len(factors) != 1:
            raise SystemExit(f"convergence: {root}: point {point['label']!r} sets no "
                             "run.dt_factor")
        self.factor = factors[0]
        self.seeds = [c.rsplit("/seed", 1)[1] for c in point["cases"]]
        m = point["metrics"]
        self.values, self.mean, self.sd, self.min, self.max = {}, {}, {}, {}, {}
        self.minus_first = {}  # metric -> (difference, welch's 95 % low, high)
        for k, _, _, scale, name in METRICS:
            s = m[name]
            self.values[k] = [number(v, scale) for v in s["values"]]
            self.mean[k] = number(s["mean"], scale)
            self.sd[k] = number(s["sd"], scale)
            self.min[k], self.max[k] = number(s["min"], scale), number(s["max"], scale)
            d = s.get("minus_first_point")
            if d:
                self.minus_first[k] = (number(d["difference"], scale),
                                       number(d["welch95"][0], scale),
                                       number(d["welch95"][1], scale))
        self.runs = [facts(os.path.join(root, c)) for c in point["cases"]]

    def __len__(self):
        return len(self.seeds)


def facts(folder):
    run = load(os.path.join(folder, "run.json"))
    try:
        wall = load(os.path.join(folder, "timing.json"))["wall_seconds"]["total"]
    except (OSError, KeyError):
        wall = None
    return {"dt_us": run["dt_s"] * 1e6, "steps": run["flow"]["steps"], "wall_s": wall}


def sweep(root):
    """factor -> Group of the sweep in root (its points with a finished case), and the factor
    of its first point: the one its ensemble.json tells the others from."""
    points = load(os.path.join(root, "ensemble.json"))["points"]
    groups = {}
    first = None
    for i, point in enumerate(points):
        if not point["cases"]:
            print(f"convergence: {root}: {point['label']} has no finished case")
            continue
        g = Group(root, point)
        groups[g.factor] = g
        first = g.factor if i == 0 else first
    for f, g in groups.items():
        if f != first and not g.minus_first:
            raise SystemExit(f"convergence: {root}: run.dt_factor={f} has no difference from the "
                             "first point (an ensemble.json older than the welch intervals)")
    return groups, first


def within(g, spread):
    """every metric of g's mean within the spread of the first point's mean."""
    return all(abs(g.minus_first[k][0]) < spread[k] for k, *_ in METRICS)


def packing_table(factors, spread):
    order = sorted(factors, key=float)
    lines = ["| C_dt | dt (µs) | flow steps | " + " | ".join(
        f"{label} ({unit})" for _, label, unit, *_ in METRICS) +
        " | every metric within the spread |", "|" + " --- |" * (4 + len(METRICS))]
    for f in order:
        g = factors[f]
        r = g.runs[0]
        cells = [f"{g.values[k][0]:.4g}" +
                 ("" if f == order[0] else f" ({g.minus_first[k][0]:+.3g})") for k, *_ in METRICS]
        verdict = "reference" if f == order[0] else ("yes" if within(g, spread) else "no")
        lines.append(f"| {f} | {r['dt_us']:.3g} | {r['steps']:,} | " + " | ".join(cells) +
                     f" | {verdict} |")
    return lines


def seeds_table(groups, spread):
    """groups: C_dt -> Group; the means against the 0.1 seeds' mean."""
    base = groups["0.1"]
    lines = ["| C_dt | seeds | " + " | ".join(
        f"{label} ({unit}): mean ± s.d." for _, label, unit, *_ in METRICS) +
        " | every mean within the 0.1 seeds' s.d. of theirs |",
        "|" + " --- |" * (3 + len(METRICS))]
    for f in sorted(groups, key=float):
        g = groups[f]
        cells = []
        for k, *_ in METRICS:
            d = "" if f == "0.1" else f" ({g.minus_first[k][0]:+.3g})"
            cells.append(f"{g.mean[k]:.4g} ± {g.sd[k]:.2g}{d}")
        verdict = ("reference" if f == "0.1" else
                   "yes" if within(g, spread) and len(g) == len(base) else "no")
        lines.append(f"| {f} | {', '.join(sorted(g.seeds))} | " + " | ".join(cells) +
                     f" | {verdict} |")
    lines += ["", "Each mean minus the 0.1 seeds' mean, with welch's 95 % interval (an interval that "
              "holds 0: the seeds cannot tell the step from 0.1's):", "",
              "| C_dt | " + " | ".join(f"{label} ({unit})" for _, label, unit, *_ in METRICS) + " |",
              "|" + " --- |" * (1 + len(METRICS))]
    for f in sorted(groups, key=float):
        if f == "0.1" or len(groups[f]) < 2:
            continue
        cells = []
        for k, *_ in METRICS:
            d, lo, hi = groups[f].minus_first[k]
            cells.append(f"{d:+.3g} ({lo:+.3g} to {hi:+.3g})" + ("" if lo <= 0 <= hi else " ≠ 0"))
        lines.append(f"| {f} | " + " | ".join(cells) + " |")
    largest = "0.1"
    for f in sorted(groups, key=float):
        if float(f) <= 0.1:
            continue
        if len(groups[f]) == len(base) and within(groups[f], spread):
            largest = f
        else:
            break
    return lines, largest


def spread_line(base, spread):
    seeds = ", ".join(sorted(base.seeds, key=int))
    return (f"The spread, the sample standard deviation of seeds {seeds} at C_dt 0.1 "
            "(settled and flowing): " + ", ".join(
                f"{label} {spread[k]:.3g} {unit}" for k, label, unit, *_ in METRICS) +
            "; their max − min: " + ", ".join(
                f"{base.max[k] - base.min[k]:.3g}" for k, *_ in METRICS) + ".")


def packing_block(factors, base, spread):
    order = sorted(factors, key=float)
    lines = ["From one packing (seed 1's), each C_dt against the finest, " + order[0] + ":", ""]
    lines += packing_table(factors, spread)
    lines += ["", spread_line(base, spread), ""]
    largest_packing = None
    for f in order[1:]:
        if within(factors[f], spread):
            largest_packing = f
        else:
            break
    lines.append("The largest C_dt with every metric of it and of every finer C_dt within that "
                 f"spread of the {order[0]} run (the issue's rule): "
                 f"**{largest_packing or 'none, not even 0.1'}**.")
    walls = [(f, factors[f].runs[0]["wall_s"]) for f in order if factors[f].runs[0]["wall_s"]]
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
            a, b = groups[f].sd[k], base.sd[k]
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
    table, largest = seeds_table(groups, spread)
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
    walls = {f: [r["wall_s"] for r in g.runs if r["wall_s"]] for f, g in groups.items()}
    if any(walls.values()):
        lines += ["", "Wall time of a run, settling and flow (1 thread, two runs at once on the "
                  "2-core machine, not a speed figure): " + ", ".join(
                      f"C_dt {f}: {statistics.fmean(w):,.0f} s (mean of {len(w)})"
                      for f, w in sorted(walls.items(), key=lambda x: float(x[0])) if w) + "."]
    return lines


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("seeds", help="the seeds' sweep (data/convergence/seeds: the record)")
    ap.add_argument("--packing", help="the one-packing sweep (data/convergence/packing)")
    ap.add_argument("--doc", required=True)
    ap.add_argument("--figure", help="the one-packing series' figure (where its runs are there)")
    ap.add_argument("--seeds-figure", help="the seeds' figure")
    a = ap.parse_args()
    groups, first = sweep(a.seeds)
    if first != "0.1":
        raise SystemExit(f"convergence: {a.seeds}: the first point must be run.dt_factor=0.1 with "
                         f"a finished case (the seeds' reference), not {first}")
    if len(groups["0.1"]) < 2 or len(groups) < 2:
        raise SystemExit(f"convergence: too few runs in {a.seeds} (seeds at 0.1: "
                         f"{sorted(groups['0.1'].seeds, key=int)}, factors with seeds: "
                         f"{sorted(groups, key=float)})")
    spread = groups["0.1"].sd
    text = "\n".join(seeds_block(groups, spread)) + "\n"
    write_block(SEEDS_BEGIN + "\n" + text + SEEDS_END + "\n", SEEDS_BEGIN, SEEDS_END,
                readme=a.doc, program="convergence")
    print(text)
    if a.seeds_figure:
        plot_seeds(groups, spread, a.seeds_figure)
    if not a.packing or not os.path.exists(os.path.join(a.packing, "ensemble.json")):
        print(f"convergence: no one-packing sweep ({a.packing or 'no --packing'}): that block is "
              "left as it stands")
        return
    factors, first = sweep(a.packing)
    if not factors or first != min(factors, key=float):
        raise SystemExit(f"convergence: {a.packing}: the first point must be the finest "
                         f"run.dt_factor with a finished case, not {first}")
    text = "\n".join(packing_block(factors, groups["0.1"], spread)) + "\n"
    write_block(BEGIN + "\n" + text + END + "\n", BEGIN, END, readme=a.doc, program="convergence")
    print(text)
    if a.figure:
        plot(factors, groups, spread, a.figure)


def metric_panels():
    """one panel a metric, side by side."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt.subplots(1, len(METRICS), figsize=(3.2 * len(METRICS), 3.0))


def seeds_and_means(ax, groups, k):
    for f, g in groups.items():
        ax.plot([float(f)] * len(g), g.values[k], "x", color="C3",
                label="seeds" if f == "0.1" else None)
        ax.plot([float(f)], [g.mean[k]], "s", color="C0", mfc="none", ms=9,
                label="seeds' mean" if f == "0.1" else None)


def finish(fig, axes, path):
    for ax, (_, label, unit, *_) in zip(axes, METRICS):
        ax.set_title(f"{label} ({unit})", fontsize=9)
        ax.set_xlabel("run.dt_factor")
        ax.tick_params(labelsize=8)
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def plot_seeds(groups, spread, path):
    fig, axes = metric_panels()
    for ax, (k, *_) in zip(axes, METRICS):
        ref = groups["0.1"].mean[k]
        ax.axhspan(ref - spread[k], ref + spread[k], color="0.88",
                   label="0.1 seeds' mean ± s.d.")
        seeds_and_means(ax, groups, k)
        ax.set_xticks([float(f) for f in sorted(groups, key=float)])
    finish(fig, axes, path)


def plot(factors, groups, spread, path):
    order = sorted(factors, key=float)
    fig, axes = metric_panels()
    x = [float(f) for f in order]
    for ax, (k, *_) in zip(axes, METRICS):
        ref = factors[order[0]].values[k][0]
        ax.axhspan(ref - spread[k], ref + spread[k], color="0.88",
                   label=f"C_dt {order[0]} ± 0.1 seeds' s.d.")
        ax.plot(x, [factors[f].values[k][0] for f in order], "o-", color="C0", label="one packing")
        seeds_and_means(ax, groups, k)
    finish(fig, axes, path)


if __name__ == "__main__":
    main()
