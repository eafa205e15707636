#!/usr/bin/env python3
"""Draws the figures of a talus report from the plot data the C++ side writes.

usage: plot_report.py PLOT_DATA_JSON OUT_DIR

PLOT_DATA_JSON is DIR/figures/plot_data.json (written by talus::analysis::write_report): the run
and, in compare mode, a second run, each with its raw and smoothed wall-force curves, energy
ratio and flow state. Writes into OUT_DIR: segment_forces.png (the paper's figure 4),
total_force_moment.png (figure 5), flow_state.png (figure 3), energy_ratio.png (figure 2a),
for a run with barriers upstream of the end wall barriers.png (each barrier's total force
and the mass past it), and for a run with a net net.png (its anchors' load, its deflection and
the mass past it).
Each PNG is written under a temporary name and renamed into place.
"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display on the machines that run talus
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

TIME_LABEL = "t from gate removal (s)"
RUN_STYLES = ["-", "--", ":", "-."]  # run A solid, run B dashed, ...


def as_array(values):
    # json null (an undefined ratio) becomes nan, which matplotlib leaves as a gap.
    return np.array([np.nan if v is None else v for v in values], dtype=float)


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    part = path + ".part"
    fig.savefig(part, format="png", dpi=120)
    plt.close(fig)
    os.replace(part, path)


def curve(run, name):
    for c in run["curves"]:
        if c["name"] == name:
            return c
    return None


def legend_for_runs(ax, runs):
    # which line style is which run, when there is more than one.
    if len(runs) < 2:
        return
    handles = [
        matplotlib.lines.Line2D([], [], color="black", linestyle=RUN_STYLES[i % len(RUN_STYLES)])
        for i in range(len(runs))
    ]
    ax.add_artist(
        ax.legend(handles, [r["label"] for r in runs], loc="upper left", fontsize="small")
    )


def segment_forces(data, out_dir):
    runs = data["runs"]
    fig, ax = plt.subplots(figsize=(10, 6))
    colours = plt.get_cmap("tab10")
    segments = runs[0]["segments"]
    for r, run in enumerate(runs):
        t = as_array(run["t_s"])
        style = RUN_STYLES[r % len(RUN_STYLES)]
        for i, name in enumerate(run["segments"]):
            c = curve(run, name)
            colour = colours(i % 10)
            if r == 0:  # raw data of the compared run would bury the first
                ax.plot(t, as_array(c["raw"]), color=colour, alpha=0.25, linewidth=0.6)
            ax.plot(t, as_array(c["smoothed"]), color=colour, linestyle=style, linewidth=1.8,
                    label=name if r == 0 else None)
    ax.set_title(f"Wall segment forces, {data['test']} (1 = bottom): raw faint, smoothed solid")
    ax.set_xlabel(TIME_LABEL)
    ax.set_ylabel("force per flume width (N/m)")
    ax.grid(alpha=0.3)
    legend_for_runs(ax, runs)
    if segments:
        ax.legend(loc="upper right", fontsize="small", title="segment")
    fig.tight_layout()
    save(fig, out_dir, "segment_forces.png")


def total_force_moment(data, out_dir):
    runs = data["runs"]
    fig, (ax_f, ax_m) = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    for ax, name, colour, ylabel in (
        (ax_f, "F_total", "tab:blue", "total force per width (N/m)"),
        (ax_m, "M", "tab:red", "moment about the base per width (N·m/m)"),
    ):
        for r, run in enumerate(runs):
            c = curve(run, name)
            if c is None:
                continue
            t = as_array(run["t_s"])
            style = RUN_STYLES[r % len(RUN_STYLES)]
            if r == 0:
                ax.plot(t, as_array(c["raw"]), color=colour, alpha=0.25, linewidth=0.6)
            ax.plot(t, as_array(c["smoothed"]), color=colour, linestyle=style, linewidth=1.8,
                    label=f"{run['label']}: smoothed, peak {c['peak']:.4g} at {c['peak_time_s']:.3f} s")
            ax.plot([c["peak_time_s"]], [c["peak"]], "o", color=colour, markersize=5)
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend(loc="upper right", fontsize="small")
    ax_f.set_title(f"Total force and moment on the wall, {data['test']}")
    ax_m.set_xlabel(TIME_LABEL)
    fig.tight_layout()
    save(fig, out_dir, "total_force_moment.png")


def flow_state(data, out_dir):
    runs = data["runs"]
    with_flow = [r for r in runs if r["flow_state"] is not None]
    if not with_flow:
        fig, ax = plt.subplots(figsize=(10, 5))
        ax.set_title(f"Flow state 0.40-0.50 m upstream of the wall, {data['test']}")
        ax.text(0.5, 0.5, "no flow window record", ha="center", va="center", fontsize=16,
                transform=ax.transAxes)
        ax.set_xlabel("cumulative frequency (-)")
        ax.set_ylabel("centre height above the base (m)")
        ax.set_xticks([])
        ax.set_yticks([])
        save(fig, out_dir, "flow_state.png")
        return
    fig, (ax_c, ax_v) = plt.subplots(1, 2, figsize=(11, 5.5), sharey=True)
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:purple"]
    for r, run in enumerate(runs):
        colour = colours[r % len(colours)]
        style = RUN_STYLES[r % len(RUN_STYLES)]
        f = run["flow_state"]
        if f is None:
            ax_c.plot([], [], color=colour, linestyle=style, label=f"{run['label']}: no flow window record")
            continue
        # the k-th lowest height holds over frequencies ((k - 1) / n, k / n]: a staircase from 0.
        heights = as_array(f["heights_sorted_m"])
        frequency = np.concatenate([[0.0], as_array(f["cumulative_frequency"])])
        ax_c.step(frequency, np.concatenate([heights, heights[-1:]]), where="post",
                  color=colour, linestyle=style, linewidth=1.8,
                  label=f"{run['label']} at t = {f['record_time_s']:.3f} s ({len(heights)} grains)")
        ax_c.axhline(f["height_at_quantile_m"], color=colour, linestyle=":", linewidth=1)
        ax_c.plot([f["quantile"]], [f["height_at_quantile_m"]], "o", color=colour,
                  label=f"{f['quantile']:.0%} height; thickness + D50/2 = {f['thickness_m']:.4g} m")
        z = as_array([b["z_mid_m"] for b in f["profile"]])
        v = as_array([b["mean_v_x_mps"] for b in f["profile"]])
        ax_v.plot(v, z, marker="o", color=colour, linestyle=style, linewidth=1.8,
                  label=f"{run['label']}: v = {f['velocity_mps']:.3g} m/s at the surface")
    ax_c.set_title("Cumulative frequency of centre heights")
    ax_c.set_xlabel("cumulative frequency (-)")
    ax_c.set_ylabel("centre height above the base (m)")
    ax_c.set_xlim(0, 1.02)
    ax_v.set_title("Downslope velocity profile (bins of D50/2)")
    ax_v.set_xlabel("mean downslope velocity v_x (m/s)")
    for ax in (ax_c, ax_v):
        ax.grid(alpha=0.3)
        ax.legend(loc="upper left", fontsize="small")
    fig.suptitle(f"Flow state 0.40-0.50 m upstream of the wall, {data['test']}")
    fig.tight_layout()
    save(fig, out_dir, "flow_state.png")


def energy_ratio(data, out_dir):
    runs = data["runs"]
    fig, ax = plt.subplots(figsize=(10, 5))
    colours = ["tab:blue", "tab:orange", "tab:green", "tab:purple"]
    for r, run in enumerate(runs):
        e = run["energy"]
        colour = colours[r % len(colours)]
        label = run["label"]
        if e["mean"] is not None:
            label += f" (mean {e['mean']:.3g})"
            ax.axhline(e["mean"], color=colour, linestyle=":", linewidth=1)
        ax.plot(as_array(e["t_s"]), as_array(e["rotational_fraction"]), color=colour,
                linestyle=RUN_STYLES[r % len(RUN_STYLES)], linewidth=1.5, label=label)
    ax.set_title(f"Rotational share of the kinetic energy, {data['test']}")
    ax.set_xlabel(TIME_LABEL)
    ax.set_ylabel("E_rot / (E_trans + E_rot) (-)")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize="small")
    fig.tight_layout()
    save(fig, out_dir, "energy_ratio.png")


def barriers(data, out_dir):
    run = data["runs"][0]
    if not run.get("barriers"):
        return
    fig, (forces, passed) = plt.subplots(2, 1, figsize=(8, 7), sharex=True)
    for i, b in enumerate(run["barriers"]):
        color = f"C{i}"
        forces.plot(b["t_s"], b["raw"], color=color, alpha=0.25, linewidth=0.6)
        forces.plot(b["t_s"], b["smoothed"], color=color, label=b["name"])
    forces.set_ylabel("F_total (N/m)")
    forces.legend(fontsize="small")
    overflow = run.get("overflow")
    if overflow:
        for i, name in enumerate(overflow["names"]):
            passed.plot(overflow["t_s"], overflow["mass_kg"][i], color=f"C{i}", label=name)
    passed.set_ylabel("mass past the barrier (kg)")
    passed.set_xlabel(TIME_LABEL)
    passed.legend(fontsize="small")
    fig.tight_layout()
    save(fig, out_dir, "barriers.png")


def net(data, out_dir):
    run = data["runs"][0]
    n = run.get("net")
    if not n:
        return
    fig, (load, bulge, passed) = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    load.plot(n["t_s"], n["raw"], color="C0", alpha=0.25, linewidth=0.6)
    load.plot(n["t_s"], n["smoothed"], color="C0", label="|F| of the anchors")
    load.plot(n["t_s"], n["smoothed_x"], color="C1", label="its downslope share F_x")
    load.set_ylabel("anchor load (N)")
    load.legend(fontsize="small")
    bulge.plot(n["t_s"], 1000 * np.array(n["deflection_m"]), color="C2")
    bulge.set_ylabel("deflection (mm)")
    passed.plot(n["t_s"], n["mass_past_kg"], color="C3")
    passed.set_ylabel("mass past the net (kg)")
    passed.set_xlabel(TIME_LABEL)
    for ax in (load, bulge, passed):
        ax.grid(alpha=0.3)
    fig.suptitle(f"net \"{n['name']}\"")
    fig.tight_layout()
    save(fig, out_dir, "net.png")


def main(argv):
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[1], encoding="utf-8") as f:
        data = json.load(f)
    out_dir = argv[2]
    os.makedirs(out_dir, exist_ok=True)
    segment_forces(data, out_dir)
    total_force_moment(data, out_dir)
    flow_state(data, out_dir)
    energy_ratio(data, out_dir)
    barriers(data, out_dir)
    net(data, out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
