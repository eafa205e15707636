#!/usr/bin/env python3
"""docs/verification.md's tables: talus against yade, case by case, from the files the two codes
wrote (tools/verification.sh makes them).

usage: verification_tables.py --contacts TALUS_JSON [--yade-contacts YADE_JSON]
                              [--flume FLUME_JSON] [--doc docs/verification.md] [--out FILE.md]

every quantity is computed here from the codes' raw records (states at the sample times, mean
wall forces) by one function for all codes, so that a difference in the table is a difference
in the simulations. a code that did not run shows a dash, never a number from elsewhere.
"""
import argparse
import math
import os

from readme_block import fmt, load, write_block

CONTACT_BEGIN, CONTACT_END = "<!-- contact-cases:begin -->", "<!-- contact-cases:end -->"
FLUME_BEGIN, FLUME_END = "<!-- flume-cases:begin -->", "<!-- flume-cases:end -->"
CODES = ["talus-member", "yade", "talus-body"]


def last(result, body=0):
    return result["samples"][-1]["bodies"][body]


def restitution(case, result):
    before = case["bodies"]
    after = result["samples"][-1]["bodies"]
    if len(before) == 2:  # along the line of centres, x
        return -(after[1]["v"][0] - after[0]["v"][0]) / (before[1]["v"][0] - before[0]["v"][0])
    return -after[0]["v"][2] / before[0]["v"][2]


def sliding_acceleration(case, result):
    first, second = result["samples"][0], result["samples"][1]
    return (second["bodies"][0]["v"][0] - first["bodies"][0]["v"][0]) / (second["t"] - first["t"])


def slope_of(case):
    g = case["gravity_mps2"]
    return math.atan2(g[0], -g[2])


def downslope_weight(case):
    g = math.hypot(*case["gravity_mps2"])
    return sum(b["mass_kg"] for b in case["bodies"]) * g * math.sin(slope_of(case))


def wall_friction(case, name):
    return math.tan(math.radians(next(w for w in case["walls"] if w["name"] == name)["friction_deg"]))


# a group's rows: (label, unit, analytic or None, function of (case, result) -> value); an
# analytic answer that depends on the damping-mass mode is a dict by mode.
def rows_of(case):
    group = case["group"]
    if group == "head-on":
        return [("ε", "", case["expected_restitution"], restitution)]
    if group == "oblique":
        v0 = case["bodies"][0]["v"]
        vn, vt = -v0[2], v0[0]
        mu = wall_friction(case, "floor")
        radius = case["bodies"][0]["members"][0]["radius"]
        eps = case["restitution"]
        # gross sliding through the whole contact (coulomb impulse mu (1 + eps) m v_n) when the
        # contact point cannot stop: v_t > 7/2 mu (1 + eps) v_n for a solid sphere.
        sliding = vt > 3.5 * mu * (1 + eps) * vn
        dv = mu * (1 + eps) * vn
        return [("v_t after", "m/s", vt - dv if sliding else None, lambda c, r: last(r)["v"][0]),
                ("ω after", "rad/s", 2.5 * dv / radius if sliding else None,
                 lambda c, r: last(r)["w"][1]),
                ("ε", "", None, lambda c, r: last(r)["v"][2] / vn)]
    if group == "sliding":
        alpha = slope_of(case)
        g = math.hypot(*case["gravity_mps2"])
        mu = wall_friction(case, "floor")
        a = max(0.0, g * (math.sin(alpha) - mu * math.cos(alpha)))
        return [("acceleration", "m/s²", a, sliding_acceleration)]
    if group == "static":
        frictionless = wall_friction(case, "floor") == 0
        return [("end-wall force / downslope weight", "",
                 1.0 if frictionless else None,
                 lambda c, r: r["wall_force_n"][1][0] / downslope_weight(c))]
    raise ValueError(f"unknown group {group}")


def diff(a, b):
    if a is None or b is None:
        return "–"
    if abs(b) < 1e-6:
        return f"{a - b:+.2g}"
    return f"{100 * (a - b) / abs(b):+.2f} %"


GROUP_TITLES = {
    "head-on": "Head-on impacts (analytic: the clamped collision of the damping ratio each mode "
               "gives the mass a contact stops; the ε asked for in body mode, but for a dyad "
               "side-first, whose two contacts each stop half the dyad)",
    "oblique": "Oblique sphere–wall impacts (Chung & Ooi 2011, test 3, as a linear law; analytic: "
               "gross sliding, where it holds)",
    "sliding": "A dyad on the inclined base (analytic: g (sin α − μ cos α), or at rest)",
    "static": "A row of dyads resting against the end wall on the 40° base",
}


def contact_block(cases, yade):
    lines = [CONTACT_BEGIN, "<!-- written by tools/verification.sh: do not edit by hand -->", ""]
    groups = []
    for c in cases:
        if c["group"] not in groups:
            groups.append(c["group"])
    for group in groups:
        lines += [f"**{GROUP_TITLES[group]}**", "",
                  "| case | quantity | analytic (member) | talus (member) | yade | talus − yade | "
                  "analytic (body) | talus (body) |",
                  "|---|---|---:|---:|---:|---:|---:|---:|"]
        for c in (c for c in cases if c["group"] == group):
            results = dict(c["results"])
            if yade and c["name"] in yade["cases"]:
                results["yade"] = yade["cases"][c["name"]]
            for label, unit, analytic, value in rows_of(c):
                v = {code: value(c, results[code]) if code in results else None for code in CODES}
                unit_text = f" ({unit})" if unit else ""
                by_mode = analytic if isinstance(analytic, dict) else \
                    {"talus-member": analytic, "talus-body": analytic}
                lines.append(f"| {c['name']} | {label}{unit_text} | "
                             f"{fmt4(by_mode['talus-member'])} | {fmt4(v['talus-member'])} | "
                             f"{fmt4(v['yade'])} | {diff(v['talus-member'], v['yade'])} | "
                             f"{fmt4(by_mode['talus-body'])} | {fmt4(v['talus-body'])} |")
        lines.append("")
    lines.append(CONTACT_END)
    return "\n".join(lines) + "\n"


def fmt4(x):
    if x is None:
        return "–"
    if abs(x) < 5e-5:
        return "0"
    return f"{x:.4g}" if abs(x) < 100 else f"{x:.0f}"


FLUME_ROWS = [  # (label, unit, curve, field)
    ("F_total peak", "N/m", "F_total", "peak"),
    ("F_total peak time", "s", "F_total", "peak_time_s"),
    ("first load", "s", "F_total", "first_load_time_s"),
    ("final F_total (last 0.2 s)", "N/m", "F_total", "residual"),
] + [(f"F{k} peak", "N/m", f"F{k}", "peak") for k in range(1, 7)]


def flume_cases(flume_dir):
    """{point: {seed: (talus summary, yade summary or None, talus run.json, summary of talus'
    flow from the settled sample with no springs or None)}} from a sweep folder and its twins
    (cases/<point>/seed<N>/, yade/<point>/seed<N>/, talus-packing/<point>/seed<N>/)."""
    cases_dir = os.path.join(flume_dir, "cases")
    out = {}
    if not os.path.isdir(cases_dir):
        return out
    for point in sorted(os.listdir(cases_dir)):
        for seed in sorted(os.listdir(os.path.join(cases_dir, point))):
            mine = os.path.join(cases_dir, point, seed, "summary.json")
            theirs = os.path.join(flume_dir, "yade", point, seed, "summary.json")
            if not os.path.exists(mine):
                continue
            run = load(os.path.join(cases_dir, point, seed, "run.json"))
            fresh = os.path.join(flume_dir, "talus-packing", point, seed, "summary.json")
            out.setdefault(point, {})[seed] = (load(mine), load(theirs) if os.path.exists(theirs)
                                               else None, run,
                                               load(fresh) if os.path.exists(fresh) else None)
    return out


def point_name(run):
    s = run["scenario"]
    return (f"L{round(s['sample']['length'] * 100)}-H{round(s['sample']['height'] * 100)}"
            f"-a{s['flume']['slope_deg']:g}")


def mean(values):
    values = [v for v in values if v is not None]
    return sum(values) / len(values) if values else None


def flume_block(flume_dir, begin=FLUME_BEGIN, end=FLUME_END):
    lines = [begin, "<!-- written by tools/verification.sh: do not edit by hand -->", ""]
    cases = flume_cases(flume_dir)
    if not cases:
        lines += [f"No flume runs in `{flume_dir}` (make them with `tools/verification.sh --run`).",
                  ""]
    verdicts = []
    for point, seeds in cases.items():
        names = list(seeds)
        name = point_name(next(iter(seeds.values()))[2])
        header = "| quantity | " + " | ".join(f"talus {n} | yade {n}" for n in names) + \
            " | talus mean | yade mean | talus − yade | yade spread | talus, no springs, mean | " \
            "no springs − yade |"
        lines += [f"**{name}** (`{point}`, {len(names)} settled samples):", "",
                  header, "|---|" + "---:|" * (2 * len(names) + 6)]
        for label, unit, curve, field in FLUME_ROWS:
            mine = [seeds[n][0]["curves"][curve][field] for n in names]
            theirs = [seeds[n][1]["curves"][curve][field] if seeds[n][1] else None for n in names]
            cells = " | ".join(f"{fmt(a)} | {fmt(b)}" for a, b in zip(mine, theirs))
            # the means over the samples both codes ran (a pair a sample).
            paired = [n for n in names if seeds[n][1]]
            m = mean([seeds[n][0]["curves"][curve][field] for n in paired])
            y = mean([seeds[n][1]["curves"][curve][field] for n in paired])
            known = [v for v in theirs if v is not None]
            spread = max(known) - min(known) if len(known) > 1 else None
            if unit == "s":
                gap = f"{(m - y) * 1000:+.0f} ms" if y is not None else "–"
            else:
                gap = diff(m, y)
            fresh = mean([seeds[n][3]["curves"][curve][field] for n in paired]) \
                if paired and all(seeds[n][3] for n in paired) else None
            if unit == "s":
                fresh_gap = f"{(fresh - y) * 1000:+.0f} ms" if None not in (fresh, y) else "–"
            else:
                fresh_gap = diff(fresh, y)
            lines.append(f"| {label} ({unit}) | {cells} | {fmt(m)} | {fmt(y)} | {gap} | "
                         f"{fmt(spread)} | {fmt(fresh)} | {fresh_gap} |")
            if curve == "F_total" and field in ("peak", "residual") and y is not None:
                within = abs(m - y) <= max(0.1 * abs(y), spread or 0)
                verdicts.append(f"{name} {label}: talus {fmt(m)}, yade {fmt(y)} "
                                f"({diff(m, y)}): {'within' if within else 'outside'} ±10 % "
                                "or the yade spread")
        lines.append("")
    if verdicts:
        lines += ["Against the target (member mode within ±10 % of yade on the F_total peak and "
                  "final force, or within yade's sample-to-sample spread where larger):", ""]
        lines += [f"- {v}" for v in verdicts]
        lines.append("")
    lines.append(end)
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--contacts", required=True)
    parser.add_argument("--yade-contacts")
    parser.add_argument("--flume")
    parser.add_argument("--flume-block", default="flume-cases",
                        help="the name of the doc's block the flume table goes to")
    parser.add_argument("--doc")
    parser.add_argument("--out")
    args = parser.parse_args()
    cases = load(args.contacts)["cases"]
    yade = load(args.yade_contacts) if args.yade_contacts else None
    text = contact_block(cases, yade)
    begin, end = f"<!-- {args.flume_block}:begin -->", f"<!-- {args.flume_block}:end -->"
    flume = flume_block(args.flume, begin, end) if args.flume else ""
    if args.doc:
        write_block(text, CONTACT_BEGIN, CONTACT_END, args.doc, None, "verification_tables.py")
        if flume:
            write_block(flume, begin, end, args.doc, None, "verification_tables.py")
    if args.out or not args.doc:
        write_block(text + flume, CONTACT_BEGIN, end, None, args.out, "verification_tables.py")

if __name__ == "__main__":
    main()
