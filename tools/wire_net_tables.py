#!/usr/bin/env python3
"""docs/verification.md's wire-net block and figure: yade's wire-net tensile check
(data/yade-wire-net) against talus' run of it (build/verification/wire_net_tensile).

usage: wire_net_tables.py --talus DIR [--yade data/yade-wire-net] [--doc docs/verification.md]
                          [--figure docs/images/wire-net-tensile.png] [--out FILE.md]

every quantity comes from the two codes' records (force_displacement.csv and breaks.csv, and
talus' talus_force_displacement.csv and talus_breaks.csv of the same columns) through one
function for both, so that a difference in the table is a difference in the simulations.
"""
import argparse
import csv
import os

from readme_block import fmt, load, write_block

BEGIN, END = "<!-- wire-net:begin -->", "<!-- wire-net:end -->"
AT_MM = [0.2, 0.5, 1, 2, 5, 10, 20, 30, 40]  # displacements of the table, mm
RISE_FRACTION = 0.9  # of yade's peak displacement: the rise compared record by record
RINGING_M = 1e-3  # the start's first millimetre, where the pulled border wires ring


def rows_of(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]


def force_at(rows, u):
    """the pulled edge's force at displacement u (m), linear between records."""
    for a, b in zip(rows, rows[1:]):
        if u <= b["displacement_m"]:
            span = b["displacement_m"] - a["displacement_m"]
            f = (u - a["displacement_m"]) / span if span > 0 else 1.0
            return a["force_pulled_n"] + f * (b["force_pulled_n"] - a["force_pulled_n"])
    return rows[-1]["force_pulled_n"]


def summary(rows, breaks):
    """the peak of the rise (the largest force before the first record with a broken link),
    the first break, the links broken at the end: the same for either code."""
    peak, at, first = 0.0, 0.0, None
    for r in rows:
        if r["broken_links"] > 0:
            first = r["displacement_m"]
            break
        if r["force_pulled_n"] > peak:
            peak, at = r["force_pulled_n"], r["displacement_m"]
    first_links = [b for b in breaks if first is not None and
                   abs(b["displacement_m"] - first) < 1e-9]
    return {"peak": peak, "peak_at": at, "first_break": first,
            "first_links": [(int(b["link"]), int(b["a"]), int(b["b"])) for b in first_links],
            "broken_end": int(rows[-1]["broken_links"]), "end": rows[-1]["displacement_m"],
            "breaks": [(b["displacement_m"], int(b["link"])) for b in breaks]}


def relative(a, b):
    return (a - b) / abs(b)


def pct(x, digits=2):
    return "–" if x is None else f"{100 * x:+.{digits}f} %"


def rise(yade_rows, talus_rows, upto):
    """(displacement, relative difference) at each of yade's records in (0, upto]."""
    return [(r["displacement_m"], relative(force_at(talus_rows, r["displacement_m"]),
                                           r["force_pulled_n"]))
            for r in yade_rows if 0 < r["displacement_m"] <= upto]


def break_list(breaks):
    """the breaks grouped by record: 'u mm (links)'."""
    groups = {}
    for u, link in breaks:
        groups.setdefault(round(u * 1e3, 2), []).append(link)
    return ", ".join(f"{u:.2f} ({' '.join(str(k) for k in sorted(ls))})"
                     for u, ls in sorted(groups.items()))


def block(yade_dir, talus_dir):
    y_rows = rows_of(os.path.join(yade_dir, "force_displacement.csv"))
    t_rows = rows_of(os.path.join(talus_dir, "talus_force_displacement.csv"))
    y = summary(y_rows, rows_of(os.path.join(yade_dir, "breaks.csv")))
    t = summary(t_rows, rows_of(os.path.join(talus_dir, "talus_breaks.csv")))
    run = load(os.path.join(talus_dir, "wire_net.json"))
    meta = load(os.path.join(yade_dir, "materials.json"))
    diffs = rise(y_rows, t_rows, RISE_FRACTION * y["peak_at"])
    ringing = [d for u, d in diffs if u <= RINGING_M]
    on_rise = [d for u, d in diffs if u > RINGING_M]
    far = [d for u, d in diffs if u > 10e-3]
    lines = [BEGIN, "<!-- written by tools/verification.sh: do not edit by hand -->", ""]
    lines += ["| displacement (mm) | yade (N) | talus (N) | talus − yade |",
              "|---:|---:|---:|---:|"]
    for mm in AT_MM:
        u = mm * 1e-3
        fy, ft = force_at(y_rows, u), force_at(t_rows, u)
        lines.append(f"| {mm:g} | {fy:.0f} | {ft:.0f} | {pct(relative(ft, fy), 3)} |")
    lines.append("")

    def links_text(s):
        return ", ".join(f"{k} (nodes {a}–{b})" for k, a, b in s["first_links"]) or "–"

    worst = lambda ds: max(abs(d) for d in ds) if ds else None  # noqa: E731
    mean = lambda ds: sum(ds) / len(ds) if ds else None  # noqa: E731
    lines += ["| quantity | yade | talus | talus − yade |", "|---|---:|---:|---:|",
              f"| peak force, before the first break (N) | {y['peak']:.0f} | {t['peak']:.0f} | "
              f"{pct(relative(t['peak'], y['peak']), 4)} |",
              f"| its displacement (mm) | {1e3 * y['peak_at']:.2f} | {1e3 * t['peak_at']:.2f} | "
              f"{1e3 * (t['peak_at'] - y['peak_at']):+.2f} mm |",
              f"| first break, first record without the link (mm) | "
              f"{1e3 * y['first_break']:.2f} | {1e3 * t['first_break']:.2f} | "
              f"{1e3 * (t['first_break'] - y['first_break']):+.2f} mm |",
              f"| first broken link | {links_text(y)} | {links_text(t)} | |",
              f"| links broken at {1e3 * y['end']:.0f} mm | {y['broken_end']} | "
              f"{t['broken_end']} | |",
              ""]
    lines += [f"Along the rise, record by record ({len(diffs)} records, every "
              f"{meta['loading']['record_every_steps']} steps, to {100 * RISE_FRACTION:.0f} % of "
              f"yade's peak displacement): the largest |talus − yade| is "
              f"{pct(worst(ringing)).lstrip('+')} over the first millimetre "
              f"({len(ringing)} records), {pct(worst(on_rise)).lstrip('+')} after it and "
              f"{pct(worst(far), 3).lstrip('+')} after 10 mm; the mean difference after the "
              f"first millimetre is {pct(mean(on_rise), 4)}.", ""]
    after = [(abs(force_at(t_rows, r["displacement_m"]) - r["force_pulled_n"]), r["force_pulled_n"])
             for r in y_rows if y["first_break"] is not None and
             r["displacement_m"] >= y["first_break"]]
    if after:
        top = max(f for _, f in after)
        lines += [f"After the first break, where the net recoils and loads again as the middle "
                  f"row unzips, the largest |talus − yade| is {max(d for d, _ in after):.0f} N "
                  f"({100 * max(d for d, _ in after) / top:.1f} % of yade's largest force after "
                  f"it, {top:.0f} N).", ""]
    lines += [f"Breaks, mm (links): yade {break_list(y['breaks'])}.", "",
              f"Breaks, mm (links): talus {break_list(t['breaks'])}.", ""]
    c, r = run["curve_check"], run["run"]
    lines += [f"Link curves: talus' force of each of the {c['links']} links at {c['points']} "
              f"elongations (the middle and the end of every segment of yade's curve) and its "
              f"elastic stiffness lie within {c['worst_relative']:.1e} of yade's (the record's 9 "
              f"digits); {c['links'] - c['unbroken_past_the_end']} of {c['links']} break just "
              f"past yade's last point. talus: {r['bodies']} node bodies, {r['anchors']} anchors, "
              f"{r['links']} links ({r['links_left_out']} between two anchors left out), "
              f"{r['steps']} steps of {r['dt_s']:.4e} s in {r['wall_s']:.1f} s "
              f"({r['ns_per_step'] / 1e3:.1f} µs a step, {r['threads']} thread, on the shared "
              f"2-core machine); yade: {meta['result']['steps']} steps in "
              f"{meta['result']['wall_s']} s.", ""]
    lines.append(END)
    return "\n".join(lines) + "\n", y_rows, t_rows, y, t, diffs


def figure(path, y_rows, t_rows, y, t, diffs):
    import matplotlib

    matplotlib.use("Agg")  # no display on the machines that run talus
    import matplotlib.pyplot as plt

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    for rows, label, style in ((y_rows, "yade 2023.02a", dict(color="tab:blue", lw=1.6)),
                               (t_rows, "talus", dict(color="tab:orange", lw=0.8, ls="--"))):
        left.plot([1e3 * r["displacement_m"] for r in rows],
                  [1e-3 * r["force_pulled_n"] for r in rows], label=label, **style)
    left.plot(1e3 * y["peak_at"], 1e-3 * y["peak"], "v", color="tab:blue",
              label=f"yade peak {1e-3 * y['peak']:.2f} kN at {1e3 * y['peak_at']:.2f} mm")
    left.plot(1e3 * t["peak_at"], 1e-3 * t["peak"], "^", color="tab:orange", ms=5,
              label=f"talus peak {1e-3 * t['peak']:.2f} kN at {1e3 * t['peak_at']:.2f} mm")
    left.set_xlabel("displacement of the pulled edge (mm)")
    left.set_ylabel("force on the pulled edge (kN)")
    left.set_xlim(0, 1e3 * max(r["displacement_m"] for r in y_rows))
    left.set_ylim(bottom=0)
    left.grid(alpha=0.3)
    left.legend(fontsize=8, loc="upper right")
    left.set_title("the hexagonal net pulled apart (178 nodes, 239 links)", fontsize=9)
    right.plot([1e3 * u for u, _ in diffs], [100 * d for _, d in diffs], lw=0.8, color="black")
    right.axvline(1e3 * RINGING_M, color="grey", lw=0.6, ls=":")
    right.set_xscale("log")
    right.set_xlabel("displacement of the pulled edge (mm)")
    right.set_ylabel("talus − yade (% of yade's force)")
    right.set_title(f"record by record, to {100 * RISE_FRACTION:.0f} % of the peak's "
                    "displacement", fontsize=9)
    right.grid(alpha=0.3, which="both")
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--talus", required=True)
    parser.add_argument("--yade", default="data/yade-wire-net")
    parser.add_argument("--doc")
    parser.add_argument("--figure")
    parser.add_argument("--out")
    args = parser.parse_args()
    text, y_rows, t_rows, y, t, diffs = block(args.yade, args.talus)
    if args.figure:
        figure(args.figure, y_rows, t_rows, y, t, diffs)
    write_block(text, BEGIN, END, args.doc, args.out, "wire_net_tables.py")


if __name__ == "__main__":
    main()
