#!/usr/bin/env python3
"""the comparison with the paper in docs/paper-comparison.md, from the runs' summary.json files.

usage: paper_tables.py RESULTS_DIR [--readme docs/paper-comparison.md] [--out FILE.md]

reads RESULTS_DIR/<test>/summary.json for the three paper tests and
RESULTS_DIR/L44-H15-a40-spheres;
writes the markdown tables to --out and, with --readme, between the page's
<!-- paper-tables:begin --> and <!-- paper-tables:end --> lines. a missing run is named in
its table's place, never filled in. every number is read from a file talus wrote.
"""
import argparse
import csv
import math
import os

from readme_block import fmt, load, write_block

TESTS = ["L44-H15-a40", "L34-H15-a45", "L44-H20-a40"]
BEGIN, END = "<!-- paper-tables:begin -->", "<!-- paper-tables:end -->"


def pct(x):
    return "–" if x is None else f"{x:+.0f} %"


def run_facts(folder):
    run = load(os.path.join(folder, "run.json"))
    summary = load(os.path.join(folder, "summary.json"))
    flow_time = run["scenario"]["run"]["flow_time"]
    smoothing = summary["smoothing"]
    if smoothing["lambda_s3"] is not None:
        how = f"λ = {smoothing['lambda_s3']:g} s³"
    elif smoothing["degrees_of_freedom"] is not None:
        how = f"df = {smoothing['degrees_of_freedom']:g}"
    else:
        how = "gcv"
    basis = run["scenario"]["sample"].get("mass_basis", "grading")
    weight = ("the paper's weight V_t γ_t" if basis == "eq6"
              else f"{run.get('sample_mass_over_eq6', float('nan')):.2f} × V_t γ_t")
    contact = run["scenario"]["contact"]
    dashpot = contact.get("dashpot", "continuous")  # runs before the key had the continuous one
    return (f"{run['grains']} grains, {run['sample_mass_kg']:.2f} kg = {weight}, "
            f"{contact['damping_mass']} damping mass, {dashpot} dashpot at "
            f"C_dt {run['scenario']['run']['dt_factor']:g}, "
            f"{flow_time:g} s of flow, smoothed with {how}")


def test_table(results, test):
    folder = os.path.join(results, test)
    title = f"**{test}**"
    if not os.path.exists(os.path.join(folder, "summary.json")):
        return [title + f": no run in `{folder}`.", ""]
    summary = load(os.path.join(folder, "summary.json"))
    lines = [f"{title} ({run_facts(folder)}):", "",
             "| quantity | unit | paper model | experiment | talus | vs model |",
             "|---|---|---:|---:|---:|---:|"]
    for row in summary["paper_comparison"]["rows"]:
        if row["model"] is None and row["experiment"] is None:
            continue
        mine = row["runs"][0]
        unit = "ms" if row["kind"] == "lag" else row["unit"]
        if row["kind"] == "lag":  # a lag is a difference: a relative one says nothing
            versus = f"{mine['talus'] - row['model']:+.0f} ms" if row["model"] is not None else "–"
        else:
            versus = pct(mine["vs_model"]["relative_pct"]) if mine["vs_model"] else "–"
        lines.append(f"| {row['label']} | {unit} | {fmt(row['model'])} | "
                     f"{fmt(row['experiment'])} | {fmt(mine['talus'])} | {versus} |")
    lag = summary["paper_comparison"]["lag_reference"]
    lines += ["", f"Lags are peak times after the {lag} peak (the paper's time origin is not the "
              "gate release).", ""]
    return lines


def energy_mean(folder, column, energy):
    # over the same rows as the summary's ratio mean: those in motion before the flow ends
    # (talus report's rule; a summary without flow_end_s counts every row in motion).
    in_motion_j, end = energy["in_motion_j"], energy.get("flow_end_s")
    with open(os.path.join(folder, "energy.csv")) as f:
        rows = [r for r in csv.DictReader(f)
                if float(r["E_translational"]) + float(r["E_rotational"]) >= in_motion_j
                and (end is None or float(r["t"]) < end)]
    return sum(float(r[column]) for r in rows) / len(rows)


def spheres_table(results, paper):
    clumps, spheres = os.path.join(results, "L44-H15-a40"), os.path.join(results, "L44-H15-a40-spheres")
    missing = [d for d in (clumps, spheres) if not os.path.exists(os.path.join(d, "summary.json"))]
    if missing:
        return [f"**spheres vs clumps**: no run in {', '.join('`' + d + '`' for d in missing)}.", ""]
    sc, ss = load(os.path.join(clumps, "summary.json")), load(os.path.join(spheres, "summary.json"))
    exp = paper["tests"]["L44-H15-a40"]["segment_6_spheres_vs_clumps"]["experiment"]
    model = paper["tests"]["L44-H15-a40"]["model"]
    reduction = paper["clumps_vs_spheres"]["rotational_velocity_reduction"]
    rot_c = energy_mean(clumps, "E_rotational", sc["energy"])
    rot_s = energy_mean(spheres, "E_rotational", ss["energy"])
    lines = [f"**spheres vs clumps on L44-H15-a40** (the paper's Figure 2; clumps: "
             f"{run_facts(clumps)}; spheres: {run_facts(spheres)}):", "",
             "| quantity | clumps | spheres | paper |", "|---|---:|---:|---|",
             f"| rotational / total kinetic energy, mean over the flow | "
             f"{sc['energy']['rotational_fraction_mean']:.4f} | "
             f"{ss['energy']['rotational_fraction_mean']:.4f} | Figure 2a: clumps lower |",
             f"| rotational energy, mean over the flow (J) | {rot_c:.4g} | {rot_s:.4g} | – |",
             f"| rotational velocity, clumps against spheres, at equal inertia: 1 − √(E_c/E_s) | "
             f"−{100 * (1 - math.sqrt(rot_c / rot_s)):.0f} % | | −{100 * reduction:.0f} % |",
             f"| F6 peak (N/m) | {fmt(sc['curves']['F6']['peak'])} | "
             f"{fmt(ss['curves']['F6']['peak'])} | experiment {exp['peak']}, model "
             f"{model['peak']['F6']} |",
             f"| F6 residual (N/m) | {fmt(sc['curves']['F6']['residual'])} | "
             f"{fmt(ss['curves']['F6']['residual'])} | experiment {exp['residual']}, model "
             f"{model['residual']['F6']} |",
             f"| F_total peak (N/m) | {fmt(sc['curves']['F_total']['peak'])} | "
             f"{fmt(ss['curves']['F_total']['peak'])} | model {model['total']['peak']} |",
             ""]
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("results")
    parser.add_argument("--readme")
    parser.add_argument("--out")
    parser.add_argument("--paper", default=os.path.join(os.path.dirname(__file__), "..", "data",
                                                        "paper-values.json"))
    args = parser.parse_args()
    paper = load(args.paper)
    lines = [BEGIN, "<!-- written by tools/reproduce.sh paper: do not edit by hand -->", ""]
    for test in TESTS:
        lines += test_table(args.results, test)
    lines += ["The calibration of ε is the seeded one below (`tools/reproduce.sh calibration`): one "
              "seed a value cannot tell the values apart.", ""]
    lines += spheres_table(args.results, paper)
    lines.append(END)
    text = "\n".join(lines) + "\n"
    write_block(text, BEGIN, END, args.readme, args.out, "paper_tables.py")


if __name__ == "__main__":
    main()
