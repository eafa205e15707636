#!/usr/bin/env python3
"""the seeded calibration of epsilon in docs/paper-comparison.md, from talus calibrate folders.

usage: calibration_tables.py BODY_DIR [--member MEMBER_DIR] [--readme docs/paper-comparison.md]
                            [--out FILE.md]

reads each folder's calibration.json (the target, each value's mean and 95 % interval, its
difference from the best, the values the seeds cannot tell from it) and ensemble.json (the other
metrics of each value) and writes one markdown table, between the page's
<!-- calibration-tables:begin --> and <!-- calibration-tables:end --> lines with --readme. every
number is read from a file talus wrote; a missing folder is named in the table's place.
"""
import argparse
import os

from readme_block import fmt, load, write_block

BEGIN, END = "<!-- calibration-tables:begin -->", "<!-- calibration-tables:end -->"


def interval(m, scale=1.0):
    """mean ± half the 95 % interval, scaled."""
    if m is None or m.get("mean") is None:
        return "–"
    low, high = m["ci95"]
    if low is None or high is None:
        return fmt(m["mean"] * scale)
    return f"{fmt(m['mean'] * scale)} ± {fmt((high - low) / 2 * scale, 2)}"


def rows(folder, mode):
    cal = load(os.path.join(folder, "calibration.json"))
    ens = load(os.path.join(folder, "ensemble.json"))
    by_value = {}
    for point in ens["points"]:
        for s in point["set"]:
            if s.startswith(cal["key"] + "="):
                by_value[s.split("=", 1)[1]] = point
    out = []
    for v in cal["per_value"]:
        metrics = by_value.get(str(v["value"]), {}).get("metrics", {})
        target = cal["target"]
        diff = v["minus_best"]
        if len(cal["per_value"]) == 1:
            against = "–"  # a sweep of one value: nothing to be the best among
        elif v["value"] == cal["best"]:
            against = "best"
        elif diff[0] is None:
            against = "–"
        else:
            same = v["value"] in cal["not_distinguishable_from_best"]
            against = f"{fmt(100 * diff[0], 2)} to {fmt(100 * diff[1], 2)}" + (
                " (not told apart)" if same else "")
        mean = v["mean"]
        off = f"{100 * (mean - target) / target:+.0f} %" if mean is not None else "–"
        out.append(f"| {v['value']} | {mode} | {v['n']} | {interval(v, 100)} | {off} | {against} "
                   f"| {interval(metrics.get('flow_state.thickness_m'), 100)} "
                   f"| {interval(metrics.get('flow_state.pooled.velocity_mps'))} "
                   f"| {interval(metrics.get('curves.F_total.peak'))} |")
    return cal, out


def table(body, member):
    lines = [BEGIN]
    if not os.path.exists(os.path.join(body, "calibration.json")):
        return "\n".join(lines + [f"(no seeded calibration in {body}: tools/calibration-tables.sh "
                                  "--run makes it)", END]) + "\n"
    cal, body_rows = rows(body, "body")
    member_rows = []
    if member and os.path.exists(os.path.join(member, "calibration.json")):
        member_rows = rows(member, "member")[1]
    target = cal["target"]
    lines += [
        "",
        f"**ε calibrated with {cal['seeds']} seeds a value** on L44-H15-a40 (1.8 s of flow; the "
        f"target {fmt(100 * target)} cm is the paper's model and experiment; intervals are 95 % "
        "of the mean, Student t; the difference from the best is Welch's 95 % interval):",
        "",
        "| ε | damping mass | seeds | flow thickness, pooled ±50 ms (cm) | vs target "
        "| minus the best (cm) | one record (cm) | velocity, pooled (m/s) | F_total peak (N/m) |",
        "|---:|---|---:|---:|---:|---|---:|---:|---:|",
    ] + body_rows + member_rows
    same = cal["not_distinguishable_from_best"]
    lines += ["", f"Closest to {fmt(100 * target)} cm with body damping mass: ε = {cal['best']}"
              + (f"; the seeds cannot tell it from ε = {', '.join(str(x) for x in same)}."
                 if same else "; every other value differs from it beyond its interval."), END]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("body")
    parser.add_argument("--member")
    parser.add_argument("--readme")
    parser.add_argument("--out")
    a = parser.parse_args()
    write_block(table(a.body, a.member), BEGIN, END, a.readme, a.out, "calibration_tables")


if __name__ == "__main__":
    main()
