#!/usr/bin/env python3
"""the campaign table and figure of docs/paper-comparison.md, from a talus sweep folder over the
campaign grid.

usage: campaign_tables.py SWEEP_DIR [--readme docs/paper-comparison.md] [--out FILE.md]
                          [--figure FILE.png]

reads SWEEP_DIR/ensemble.json (talus sweep scenarios/campaign*.toml) and writes, per point, the
F_total peak and residual beside the wall design formulas per unit width: hydrodynamic
F = alpha_d rho v^2 h and hydrostatic F = k rho g h^2 / 2, with h, v and rho talus's own flow
thickness, velocity and bulk density of the incoming flow (pooled over the records around the
one with the most grains in the window 0.40-0.50 m upstream of the wall); alpha_d and k against the Froude number in the figure. with --readme,
between <!-- campaign-tables:begin --> and <!-- campaign-tables:end -->.
"""
import argparse
import os

from readme_block import fmt, load, write_block

BEGIN, END = "<!-- campaign-tables:begin -->", "<!-- campaign-tables:end -->"


def mean(point, name):
    m = point["metrics"].get(name)
    return None if m is None else m["mean"]


def rows(folder, ensemble):
    out = []
    for p in ensemble["points"]:
        if not p["cases"]:
            continue
        # the point's geometry as its first case resolved it (grid keys or the base's).
        scenario = load(os.path.join(folder, p["cases"][0], "run.json"))["scenario"]
        out.append({
            "L": scenario["sample"]["length"], "H": scenario["sample"]["height"],
            "slope": scenario["flume"]["slope_deg"], "n": len(p["cases"]),
            "peak": mean(p, "curves.F_total.peak"), "residual": mean(p, "curves.F_total.residual"),
            "t": mean(p, "flow_state.incoming.time_s"),
            "h": mean(p, "flow_state.incoming.thickness_m"),
            "v": mean(p, "flow_state.incoming.velocity_mps"),
            "rho": mean(p, "flow_state.incoming.density_kg_m3"),
            "fr": mean(p, "flow_state.incoming.froude"),
            "alpha": mean(p, "design.alpha_d"), "k": mean(p, "design.k_hydrostatic")})
    return out


def power_fit(table, name):
    """least squares of log(coefficient) on log(Fr): coefficient = a Fr^b; None below 3 points."""
    import math
    pts = [(math.log(r["fr"]), math.log(r[name])) for r in table
           if r["fr"] and r[name] and r["fr"] > 0 and r[name] > 0]
    if len(pts) < 3:
        return None
    n = len(pts)
    mx = sum(x for x, _ in pts) / n
    my = sum(y for _, y in pts) / n
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    if sxx == 0:
        return None
    b = sum((x - mx) * (y - my) for x, y in pts) / sxx
    return math.exp(my - b * mx), b, n


def figure(table, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    good = [r for r in table if r["alpha"] is not None and r["fr"] is not None]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for r in good:
        color = {30: "C0", 35: "C1", 40: "C2", 45: "C3"}.get(int(r["slope"]), "k")
        a.plot(r["fr"], r["alpha"], "o", color=color)
        b.plot(r["fr"], r["k"], "o", color=color)
    for slope, color in [(30, "C0"), (35, "C1"), (40, "C2"), (45, "C3")]:
        if any(int(r["slope"]) == slope for r in good):
            a.plot([], [], "o", color=color, label=f"{slope}°")
    import numpy as np
    frs = [r["fr"] for r in good]
    for ax, name in ((a, "alpha"), (b, "k")):
        fit = power_fit(good, name)
        if fit and frs:
            x = np.linspace(min(frs), max(frs), 50)
            ax.plot(x, fit[0] * x ** fit[1], "k--", lw=1,
                    label=f"fit {fit[0]:.3g} Fr^{fit[1]:.2f}")
            ax.legend(fontsize=8)
    a.set_ylabel("α_d = F_peak / (ρ v² h)")
    b.set_ylabel("k = 2 F_peak / (ρ g h²)")
    for ax in (a, b):
        ax.set_xlabel("Froude number v / √(g h cos α) of the incoming flow")
        ax.grid(alpha=0.3)
    if good:
        a.legend(title="slope")
    fig.suptitle("design coefficients of the total-force peak, talus campaign")
    fig.tight_layout()
    fig.savefig(path + ".part", format="png", dpi=120)
    os.replace(path + ".part", path)


def markdown(folder, ensemble, table):
    plan = ensemble["plan"]
    lines = [f"**{len(table)} points of the campaign** (`{os.path.relpath(plan['scenario'])}` with "
             f"{', '.join('`' + s + '`' for s in plan['set']) or 'no --set'}; {plan['seeds']} seed(s) "
             "a point; the incoming flow 0.40–0.50 m upstream: h, v, ρ pooled over the 5 ms "
             "records within ±50 ms of the one with the most grains in the window, at t; ρ = "
             "grains in the window × the sample's mean grain mass / the window's volume up to h):",
             "",
             "| L (cm) | H (cm) | slope | F_total peak (N/m) | residual (N/m) | t (s) | h (cm) | "
             "v (m/s) | ρ (kg/m³) | Fr | α_d | k |",
             "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in sorted(table, key=lambda r: (r["slope"], r["L"], r["H"])):
        lines.append(f"| {100 * r['L']:.0f} | {100 * r['H']:.0f} | {r['slope']:.0f}° | "
                     f"{fmt(r['peak'])} | {fmt(r['residual'])} | {fmt(r['t'])} | "
                     f"{fmt(r['h'] and 100 * r['h'])} | {fmt(r['v'])} | {fmt(r['rho'])} | "
                     f"{fmt(r['fr'])} | {fmt(r['alpha'])} | {fmt(r['k'])} |")
    for name, what in (("alpha", "α_d"), ("k", "k")):
        fit = power_fit(table, name)
        if fit:
            lines += ["", f"Fitted over {fit[2]} points (least squares in logs): "
                      f"{what} ≈ {fit[0]:.3g} Fr^{fit[1]:.2f}."]
    failed = [f for p in ensemble["points"] for f in p["failed"]]
    if failed:
        lines += ["", "Not in the table: " + "; ".join(failed)]
    lines.append("")
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    parser.add_argument("--readme")
    parser.add_argument("--out")
    parser.add_argument("--figure")
    args = parser.parse_args()
    path = os.path.join(args.folder, "ensemble.json")
    lines = [BEGIN, "<!-- written by tools/reproduce.sh campaign: do not edit by hand -->", ""]
    if os.path.exists(path):
        ensemble = load(path)
        table = rows(args.folder, ensemble)
        lines += markdown(args.folder, ensemble, table)
        if args.figure:
            figure(table, args.figure)
    else:
        lines += [f"**campaign**: no `talus sweep` folder in `{args.folder}`.", ""]
    lines.append(END)
    text = "\n".join(lines) + "\n"
    write_block(text, BEGIN, END, args.readme, args.out, "campaign_tables.py")


if __name__ == "__main__":
    main()
