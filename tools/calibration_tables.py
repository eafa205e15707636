#!/usr/bin/env python3
"""the calibration tables of docs/calibration.md, from a talus calibrate folder.

usage: calibration_tables.py DIR [--readme docs/calibration.md] [--out FILE.md]
                            [--against POINT_LABEL [--against-name NAME]] [--block NAME]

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


def table(folder, against=None, against_name="the other point", block="calibration-tables"):
    global BEGIN, END
    BEGIN, END = f"<!-- {block}:begin -->", f"<!-- {block}:end -->"
    path = os.path.join(folder, "calibration.json")
    if not os.path.exists(path):
        return (f"{BEGIN}\n(no calibration in {folder}: tools/reproduce.sh calibration --run makes "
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
    unranked = [p for p in points if p["rank"] == 0 and p["seeds"] > 0]
    waiting = sum(1 for p in points if p["seeds"] == 0)
    if unranked:
        lines += ["", f"Not ranked ({len(unranked)}): fewer than two finished seeds, or a target "
                      "without a spread: " + "; ".join(
                          f"{p['label']} ({p['seeds']} seeds)" for p in unranked) + "."]
    if waiting:
        lines += ["", f"Not run yet: {waiting} points (the same command continues the grid)."]
    best = next((p for p in points if p["label"] == cal["best"]), None)
    other = next((p for p in points if p["label"] == against), None) if against else None
    if best:
        head = f"| target | paper model | best: {best['label']} | z |"
        rule = "|---|---:|---:|---:|"
        if other and other is not best:
            head += f" {against_name}: {other['label']} | z |"
            rule += "---:|---:|"
        lines += ["", "**The best point against every target** (mean ± half the 95 % interval of "
                      "its seeds; z against the seeds' spread)"
                      + (f", beside {against_name}" if other and other is not best else "") + ":",
                  "", head, rule]
        for t in cal["targets"]:
            m = best["metrics"][t["metric"]]
            row = (f"| {short(t['metric'])} | {fmt(t['value'])} | {interval(m)} "
                   f"| {fmt(m['z'], 2)} |")
            if other and other is not best:
                o = other["metrics"][t["metric"]]
                row += f" {interval(o)} | {fmt(o['z'], 2)} |"
            lines.append(row)
    lines.append(END)
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("folder")
    parser.add_argument("--readme")
    parser.add_argument("--out")
    parser.add_argument("--against", help="a point's label to set beside the best")
    parser.add_argument("--against-name", default="the other point")
    parser.add_argument("--block", default="calibration-tables",
                        help="the name of the page's block the tables go to")
    a = parser.parse_args()
    text = table(a.folder, a.against, a.against_name, a.block)
    write_block(text, BEGIN, END, a.readme, a.out, "calibration_tables")


if __name__ == "__main__":
    main()
