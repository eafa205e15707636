#!/usr/bin/env python3
"""the calibration tables of docs/calibration.md, from a talus calibrate folder.

usage: calibration_tables.py DIR [--readme docs/calibration.md] [--out FILE.md]

reads DIR/calibration.json (the targets, every point's fits, misfit and rank, the best set) and
writes the ranking, the best set and the best point against every target, between the page's
<!-- calibration-tables:begin --> and <!-- calibration-tables:end --> lines with --readme.
every number is read from the file talus wrote; a missing folder is named in the table's place.
"""
import argparse
import os

from readme_block import fmt, load, write_block

BEGIN, END = "<!-- calibration-tables:begin -->", "<!-- calibration-tables:end -->"


def short(metric):
    """curves.F1.peak -> F1 peak; flow_state.pooled.thickness_m -> thickness (m)."""
    if metric.startswith("curves."):
        curve, quantity = metric.split(".")[1:3]
        return f"{curve} {quantity}"
    return metric.replace("flow_state.pooled.", "pooled ").replace("_", " ")


def interval(m):
    if m["mean"] is None:
        return "–"
    low, high = m["ci95"]
    if low is None:
        return fmt(m["mean"])
    return f"{fmt(m['mean'])} ± {fmt((high - low) / 2, 2)}"


def table(folder):
    path = os.path.join(folder, "calibration.json")
    if not os.path.exists(path):
        return (f"{BEGIN}\n(no calibration in {folder}: tools/calibration-tables.sh --run makes "
                f"it)\n{END}\n")
    cal = load(path)
    points = cal["points"]
    keys = cal["params"]
    seeds = [p["seeds"] for p in points]
    done = sum(1 for s in seeds if s > 0)
    lines = [BEGIN, "",
             f"**{len(points)} points** ({' × '.join(short(k) for k in keys)}), "
             f"{cal['seeds']} seeds a point planned, {done} points with a finished case, "
             f"{sum(seeds)} cases in all; {len(cal['targets'])} targets. "
             f"Misfit: {cal['misfit']}. Best set: {cal['best_set']}.", ""]
    ranked = [p for p in points if p["rank"] > 0]
    ranked.sort(key=lambda p: p["rank"])
    lines += ["| rank | " + " | ".join(keys) + " | seeds | misfit | best set |",
              "|---:|" + "---|" * len(keys) + "---:|---:|---|"]
    for p in ranked:
        lines.append(f"| {p['rank']} | " + " | ".join(p["params"][k] for k in keys)
                     + f" | {p['seeds']} | {fmt(p['misfit'])} | "
                     + ("best" if p["rank"] == 1 else "yes" if p["in_best_set"] else "")
                     + " |")
    unranked = [p for p in points if p["rank"] == 0]
    if unranked:
        lines += ["", f"Not ranked ({len(unranked)}): fewer than two finished seeds, or a target "
                      "without a spread: " + "; ".join(
                          f"{p['label']} ({p['seeds']} seeds)" for p in unranked) + "."]
    best = next((p for p in points if p["label"] == cal["best"]), None)
    if best:
        lines += ["", f"**The best point**, {best['label']}, against every target (mean ± half "
                      "the 95 % interval of its seeds; z against the seeds' spread):", "",
                  "| target | paper model | talus | z |", "|---|---:|---:|---:|"]
        for t in cal["targets"]:
            m = best["metrics"][t["metric"]]
            lines.append(f"| {short(t['metric'])} | {fmt(t['value'])} | {interval(m)} "
                         f"| {fmt(m['z'], 2)} |")
    lines.append(END)
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("folder")
    parser.add_argument("--readme")
    parser.add_argument("--out")
    a = parser.parse_args()
    write_block(table(a.folder), BEGIN, END, a.readme, a.out, "calibration_tables")


if __name__ == "__main__":
    main()
