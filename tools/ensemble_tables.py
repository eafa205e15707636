#!/usr/bin/env python3
"""the ensemble of the paper's calibration test in docs/paper-comparison.md, from a talus ensemble
folder.

usage: ensemble_tables.py ENSEMBLE_DIR [--readme docs/paper-comparison.md] [--out FILE.md]

reads ENSEMBLE_DIR/ensemble.json (talus ensemble) and writes two markdown tables: every metric's
mean with the 95 % interval of the mean against the paper's model and the experiment, and the
variability of each segment's peak and residual beside the total's; with --readme, between the
page's <!-- ensemble-tables:begin --> and <!-- ensemble-tables:end --> lines. every number is
read from a file talus wrote; a missing folder is named in the tables' place.
"""
import argparse
import os

from readme_block import fmt, load, write_block

BEGIN, END = "<!-- ensemble-tables:begin -->", "<!-- ensemble-tables:end -->"


def paper_rows(test):
    """(label, metric, unit, model, experiment, scale) in the order of the paper's tables."""
    t = test or {}
    model, cal = t.get("model", {}), t.get("calibration", {})
    six = t.get("segment_6_spheres_vs_clumps", {}).get("experiment", {})
    rows = []
    for c in ["F1", "F2", "F3", "F4", "F5", "F6"]:
        rows.append((f"{c} peak", f"curves.{c}.peak", "N/m", model.get("peak", {}).get(c),
                     six.get("peak") if c == "F6" else None, 1))
    rows.append(("F_total peak", "curves.F_total.peak", "N/m",
                 model.get("total", {}).get("peak"), None, 1))
    rows.append(("M peak", "curves.M.peak", "N*m/m", model.get("moment", {}).get("peak"), None, 1))
    for c in ["F1", "F2", "F3", "F4", "F5", "F6"]:
        rows.append((f"{c} residual", f"curves.{c}.residual", "N/m",
                     model.get("residual", {}).get(c), six.get("residual") if c == "F6" else None, 1))
    rows.append(("F_total residual", "curves.F_total.residual", "N/m",
                 model.get("total", {}).get("residual"), None, 1))
    total_time = model.get("total", {}).get("peak_time")
    for c in ["F1", "F2", "F3", "F4", "F5", "F6", "M"]:
        when = (model.get("moment", {}) if c == "M" else model.get("peak_time", {})).get("peak_time" if c == "M" else c)
        lag = when - total_time if when is not None and total_time is not None else None
        rows.append((f"{c} peak time − F_total peak time", f"curves.{c}.peak_lag_ms", "ms", lag, None, 1))
    rows.append(("first load of F_total (from gate removal)", "curves.F_total.first_load_time_s", "s",
                 None, None, 1))
    rows.append(("impulse", "impulse_N_s_per_m", "N·s/m", None, None, 1))
    thick, vel = cal.get("flow_thickness_m", {}), cal.get("flow_velocity_mps", {})
    rows.append(("flow thickness", "flow_state.thickness_m", "cm",
                 thick.get("model") and 100 * thick["model"],
                 thick.get("experiment") and 100 * thick["experiment"], 100))
    rows.append(("flow velocity", "flow_state.velocity_mps", "m/s", vel.get("model"),
                 vel.get("experiment"), 1))
    rows.append(("Froude number", "flow_state.froude", "–", None, None, 1))
    rows.append(("flow thickness, pooled ±50 ms", "flow_state.pooled.thickness_m", "cm",
                 thick.get("model") and 100 * thick["model"],
                 thick.get("experiment") and 100 * thick["experiment"], 100))
    rows.append(("flow velocity, pooled ±50 ms", "flow_state.pooled.velocity_mps", "m/s",
                 vel.get("model"), vel.get("experiment"), 1))
    rows.append(("flow bulk density, pooled ±50 ms", "flow_state.pooled.density_kg_m3", "kg/m³",
                 None, None, 1))
    return rows


def tables(folder, paper):
    path = os.path.join(folder, "ensemble.json")
    if not os.path.exists(path):
        return [f"**ensemble**: no `talus ensemble` folder in `{folder}`.", ""]
    ensemble = load(path)
    point = ensemble["points"][0]
    test = point["test"]
    metrics = point["metrics"]
    n = len(point["cases"])
    first = ensemble["plan"]["first_seed"]
    failed = f"; failed: {', '.join(point['failed'])}" if point["failed"] else ""
    lines = [f"**{test}, {n} seeds** (run.seed {first} to {first + ensemble['plan']['seeds'] - 1}"
             f"{failed}; mean ± the 95 % interval of the mean, Student t with {n - 1} dof; "
             "sd: seed-to-seed standard deviation; cv = sd / mean):", "",
             "| quantity | unit | paper model | experiment | talus mean ± 95 % | sd | cv | mean vs model |",
             "|---|---|---:|---:|---:|---:|---:|---:|"]
    for label, name, unit, model, experiment, scale in paper_rows(paper.get("tests", {}).get(test)):
        m = metrics.get(name)
        if m is None or m["mean"] is None:
            continue
        mean, sd = m["mean"] * scale, (m["sd"] or 0) * scale
        half = (m["ci95"][1] - m["mean"]) * scale if m["ci95"][1] is not None else None
        cv = f"{100 * m['cv']:.0f} %" if m["cv"] is not None and unit != "ms" else "–"
        if model is None:
            versus = "–"
        elif unit == "ms":
            versus = f"{mean - model:+.0f} ms"
        else:
            rel = round(100 * (mean - model) / model)
            versus = f"{rel:+d} %" if rel != 0 else "0 %"
        lines.append(f"| {label} | {unit} | {fmt(model)} | {fmt(experiment)} | "
                     f"{fmt(mean)} ± {fmt(half, 2)} | {fmt(sd, 2)} | {cv} | {versus} |")
    lines += ["", "Lags are times of peak after the F_total peak, per run, then averaged (the "
              "paper's time origin is not the gate release). An interval that holds the paper's "
              "value means the ensemble cannot tell talus from the paper's model on that metric.",
              "", f"**How variable are the loads?** ({test}, {n} seeds: coefficient of variation "
              "of each curve's peak and residual over the seeds)", "",
              "| curve | peak mean (N/m) | peak cv | residual mean (N/m) | residual cv |",
              "|---|---:|---:|---:|---:|"]
    for row in point["variability"]:
        pcv = f"{100 * row['peak_cv']:.0f} %" if row["peak_cv"] is not None else "–"
        rcv = f"{100 * row['residual_cv']:.0f} %" if row["residual_cv"] is not None else "–"
        lines.append(f"| {row['curve']} | {fmt(row['peak_mean'])} | {pcv} | "
                     f"{fmt(row['residual_mean'])} | {rcv} |")
    lines.append("")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("--readme")
    parser.add_argument("--out")
    parser.add_argument("--paper", default=os.path.join(os.path.dirname(__file__), "..", "data",
                                                        "paper-values.json"))
    args = parser.parse_args()
    lines = [BEGIN, "<!-- written by tools/reproduce.sh ensemble: do not edit by hand -->", ""]
    lines += tables(args.folder, load(args.paper))
    lines.append(END)
    text = "\n".join(lines) + "\n"
    write_block(text, BEGIN, END, args.readme, args.out, "ensemble_tables.py")


if __name__ == "__main__":
    main()
