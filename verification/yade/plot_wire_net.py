#!/usr/bin/env python3
"""Draws the force-displacement curve of yade's wire-net tensile test.

usage: plot_wire_net.py DIR

DIR is what verification/yade/wire_net_tensile.py wrote (force_displacement.csv, breaks.csv,
materials.json). Writes DIR/force_displacement.png: the force on the pulled edge against its
displacement, the peak and the first break marked, the check's point (30000 steps) beside
yade's reference value. The PNG goes through a temporary name.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display on the machines that run talus
import matplotlib.pyplot as plt  # noqa: E402


def column(rows, name):
    return [float(r[name]) for r in rows]


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_wire_net.py DIR")
    folder = sys.argv[1]
    with open(os.path.join(folder, "force_displacement.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(folder, "materials.json")) as f:
        meta = json.load(f)
    result = meta["result"]
    u_mm = [1e3 * u for u in column(rows, "displacement_m")]
    force_kn = [1e-3 * x for x in column(rows, "force_pulled_n")]

    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.plot(u_mm, force_kn, lw=0.8, color="tab:blue", label="yade, pulled edge")
    ax.plot(1e3 * result["displacement_at_peak_m"], 1e-3 * result["peak_force_n"], "v",
            color="tab:red", label="peak %.1f kN at %.1f mm" % (
                1e-3 * result["peak_force_n"], 1e3 * result["displacement_at_peak_m"]))
    if result["first_break_displacement_m"] is not None:
        ax.axvline(1e3 * result["first_break_displacement_m"], color="tab:red", lw=0.6, ls=":",
                   label="first link broken by %.2f mm" % (
                       1e3 * result["first_break_displacement_m"]))
    check, ref = result["at_check_step"], result["check_reference"]
    ax.plot(1e3 * check["displacement_m"], 1e-3 * check["force_pulled_n"], "o", ms=4,
            color="black", label="step %d: %.0f N (check: %.1f N)" % (
                check["step"], check["force_pulled_n"], ref["force_n"]))
    net = meta["net"]
    ax.set_title("yade WirePM net %.2f x %.2f m, %d nodes, %d links, strain rate %g/s" % (
        net["made_m"][0], net["made_m"][1], net["nodes"], net["links"],
        meta["loading"]["strain_rate_per_s"]), fontsize=9)
    ax.set_xlabel("displacement of the pulled edge (mm)")
    ax.set_ylabel("force on the pulled edge (kN)")
    ax.set_xlim(0, max(u_mm))
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    out = os.path.join(folder, "force_displacement.png")
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=120)
    os.replace(tmp, out)


if __name__ == "__main__":
    main()
