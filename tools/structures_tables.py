#!/usr/bin/env python3
"""the tables of docs/structures.md: L44-H15-a40 against a rigid end wall, a rigid plate and a
flexible net in front of the wall, seed by seed from each ensemble's case summaries (mean and the
95 % interval of the mean), and the net's mass scaling on a small sample.

usage: structures_tables.py --wall DIR --plate DIR --net DIR [--strong-net DIR]
                            [--scale LABEL=DIR ...]
                            [--width M] [--doc docs/structures.md] [--out FILE]
each DIR is an ensemble folder (cases/seed*/summary.json)."""
import argparse
import glob
import math
import os

from readme_block import fmt, load, write_block

BEGIN, END = "<!-- structures-tables:begin -->", "<!-- structures-tables:end -->"

# two-sided 95 % student t quantiles by degrees of freedom.
T95 = {1: 12.71, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262}


def summaries(folder):
    files = sorted(glob.glob(os.path.join(folder, "cases", "**", "summary.json"), recursive=True))
    return [load(f) for f in files]


def interval(values):
    """mean ± half the 95 % interval of the mean ('' for one value), as text."""
    values = [v for v in values if v is not None and not math.isnan(v)]
    if not values:
        return "–"
    n = len(values)
    mean = sum(values) / n
    if n < 2:
        return fmt(mean)
    sd = math.sqrt(sum((v - mean) ** 2 for v in values) / (n - 1))
    return f"{fmt(mean)} ± {fmt(T95.get(n - 1, 1.96) * sd / math.sqrt(n), 2)}"


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else float("nan")


def end_wall(s, width, what):
    return s["curves"]["F_total"][what] * width  # N/m -> N


def plate(s, width, what):
    return s["barriers"][0]["curves"]["F_total"][what] * width


def net(s, what):
    # the grains' load on the anchors: their sum less the nodes' (mass-scaled) weight.
    return s["net"]["grain_load"][what]


def comparison(args):
    w = args.width
    walls, plates, nets = summaries(args.wall), summaries(args.plate), summaries(args.net)
    strong = summaries(args.strong_net) if args.strong_net else []
    rows = [
        "| structure | seeds | peak load (N) | its time (s) | residual load (N) | end wall "
        "behind it, peak (N) | its residual (N) | mass past (kg) | deflection, peak (mm) |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    if walls:
        rows.append(
            f"| rigid end wall, x = 2.19 m | {len(walls)} "
            f"| {interval([end_wall(s, w, 'peak') for s in walls])} "
            f"| {interval([s['curves']['F_total']['peak_time_s'] for s in walls])} "
            f"| {interval([end_wall(s, w, 'residual') for s in walls])} | – | – | – | 0 |"
        )
    if plates:
        rows.append(
            f"| rigid plate 20 cm high, x = 1.99 m | {len(plates)} "
            f"| {interval([plate(s, w, 'peak') for s in plates])} "
            f"| {interval([s['barriers'][0]['curves']['F_total']['peak_time_s'] for s in plates])} "
            f"| {interval([plate(s, w, 'residual') for s in plates])} "
            f"| {interval([end_wall(s, w, 'peak') for s in plates])} "
            f"| {interval([end_wall(s, w, 'residual') for s in plates])} "
            f"| {interval([s['barriers'][0].get('overflow_final_kg') for s in plates])} | 0 |"
        )
    for label, group in (("net 20 cm high, x = 1.99 m, 1 mm wire", nets),
                         ("the same net of 2 mm wire", strong)):
        if not group:
            continue
        rows.append(
            f"| {label} | {len(group)} "
            f"| {interval([net(s, 'peak') for s in group])} "
            f"| {interval([net(s, 'peak_time_s') for s in group])} "
            f"| {interval([net(s, 'residual') for s in group])} "
            f"| {interval([end_wall(s, w, 'peak') for s in group])} "
            f"| {interval([end_wall(s, w, 'residual') for s in group])} "
            f"| {interval([s['net']['mass_past_kg'] for s in group])} "
            f"| {interval([1000 * s['net']['deflection_peak_m'] for s in group])} |"
        )
    text = [
        "Loads in N over the flume's 0.30 m width (the walls' N/m times the width; the net's: "
        "the magnitude of the sum of its anchors' loads less its nodes' weight, each load the "
        "wires' pull at the interval's last step), smoothed as the paper's curves "
        "(λ = 1e-4 s³); mean ± the 95 % interval of the mean over the seeds. Mass past: a "
        "plate's, the grains downslope of its plane at the end; a net's, those beyond every "
        "one of its nodes.",
        "",
    ] + rows
    for label, group in (("The 1 mm net", nets), ("The 2 mm net", strong)):
        if not group:
            continue
        text += [
            "",
            f"{label}, further (same seeds): its anchors' load, its weight and all, peaks at "
            f"{interval([s['net']['anchor_force']['peak'] for s in group])} N, its downslope "
            f"share F_x at {interval([s['net']['anchor_force_x']['peak'] for s in group])} N; "
            "its wires' "
            f"plastic work at the end {interval([s['net']['wire_plastic_J'] for s in group])} J; "
            f"broken wires {interval([s['net']['broken_wires'] for s in group])}; deflection at "
            f"the end {interval([1000 * s['net']['deflection_final_m'] for s in group])} mm.",
        ]
        if plates:
            ratio = mean([net(s, "peak") for s in group]) / mean(
                [plate(s, w, "peak") for s in plates]
            )
            text.append(f"Its anchors carry {ratio:.2f} × the rigid plate's peak load (means).")
    return text


def scaling(args):
    if not args.scale:
        return []
    rows = [
        "| node_mass_scale | seeds | net mass (kg) | step (µs) | grain load peak (N) | residual (N) "
        "| deflection, peak (mm) | mass past (kg) |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for item in args.scale:
        label, folder = item.split("=", 1)
        cases = summaries(folder)
        runs = [load(f) for f in sorted(glob.glob(os.path.join(folder, "cases", "**", "run.json"),
                                                  recursive=True))]
        if not cases:
            continue
        rows.append(
            f"| {label} | {len(cases)} | {fmt(mean([r['net']['node_mass_kg'] for r in runs]))} "
            f"| {fmt(1e6 * mean([r['dt_s'] for r in runs]))} "
            f"| {interval([net(s, 'peak') for s in cases])} "
            f"| {interval([net(s, 'residual') for s in cases])} "
            f"| {interval([1000 * s['net']['deflection_peak_m'] for s in cases])} "
            f"| {interval([s['net']['mass_past_kg'] for s in cases])} |"
        )
    return ["", "The net's mass scaling, on L14-H5-α40 (the same net, 1.5 s of flow):", ""] + rows


def figure(args, path):
    """each structure's load against time, seed 1 of each (its report's plot data)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    def plot_data(folder):
        f = os.path.join(folder, "cases", "seed1", "figures", "plot_data.json")
        return load(f)["runs"][0] if os.path.isfile(f) else None

    w = args.width
    fig, ax = plt.subplots(figsize=(8, 4.5))
    wall = plot_data(args.open_wall) if args.open_wall else None
    if wall:
        total = next(c for c in wall["curves"] if c["name"] == "F_total")
        ax.plot(wall["t_s"], [w * v for v in total["smoothed"]], color="black",
                label="rigid end wall alone")
    plate = plot_data(args.plate)
    if plate:
        b = plate["barriers"][0]
        ax.plot(b["t_s"], [w * v for v in b["smoothed"]], color="C0", label="rigid plate")
    for folder, label, color in ((args.net, "net, 1 mm wire", "C3"),
                                 (args.strong_net, "net, 2 mm wire", "C1")):
        run = plot_data(folder) if folder else None
        if run and "smoothed_grains" in run.get("net", {}):
            ax.plot(run["net"]["t_s"], run["net"]["smoothed_grains"], color=color, label=label)
    ax.set_xlabel("t from gate removal (s)")
    ax.set_ylabel("load on the structure (N)")
    ax.set_title("L44-H15-α40, seed 1: the structure 20 cm upstream of the end wall, 20 cm high")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(path + ".part.png", dpi=120)
    plt.close(fig)
    os.replace(path + ".part.png", path)


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--wall", required=True)
    p.add_argument("--plate", required=True)
    p.add_argument("--net", required=True)
    p.add_argument("--strong-net", help="the same net of 2 mm wire")
    p.add_argument("--scale", action="append", default=[])
    p.add_argument("--width", type=float, default=0.30)
    p.add_argument("--open-wall", help="an ensemble of the open flume with its cases' figures")
    p.add_argument("--figure", help="the loads against time, seed 1 of each, as a png")
    p.add_argument("--doc")
    p.add_argument("--out")
    args = p.parse_args()
    lines = [BEGIN, "<!-- written by tools/reproduce.sh structures: do not edit by hand -->", ""]
    lines += comparison(args) + scaling(args) + ["", END, ""]
    write_block("\n".join(lines), BEGIN, END, args.doc, args.out, "structures_tables.py")
    if args.figure:
        figure(args, args.figure)


if __name__ == "__main__":
    main()
