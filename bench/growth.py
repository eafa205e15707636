#!/usr/bin/python3
"""how talus' cost grows with the size of the flume: the paper's scenario
(scenarios/L44-H15-a40.toml, 11,416 spheres) with its sample and flume scaled to 1x, 4x, 16x and
64x the grains, each run short, read from what talus writes; and a strong-scaling table of one
large flume. docs/performance.md, "how cost grows with size", has its figures read.
  bench/growth.py                                   # 1x 4x 16x 64x on 1 and 2 threads, strong
  bench/growth.py --sizes "1 4" --stages growth --repeat 1 --no-append   # a quick check
  bench/growth.py --stages strong --strong-size 20 --strong-threads "1 2"
  bench/growth.py --stages dense --packing results/L44-H15-a40/settled_grains.csv
run it on an otherwise idle machine: every number is a wall time (the table prints the load).

a size factor k scales the sample's length and the flume's width by sqrt(k) each, so that the
sample box (and eq. 6's grain count) is k times the paper's; the sample's height stays (the
flume's walls would have to grow), and the flume keeps its run-out below the gate: flume.length
= 2.19 + 0.44 (sqrt(k) - 1) m. each run settles for --settle s and flows for --flow s (a few
hundred steps each: the cost of a step right after placement and right after the gate, not
that of a whole test's mean).
from each run: timing.json (wall s of setup = placing the sample, settling and flow; the engine's
stage timers; neighbour builds; the thread governor's share on all threads), run.json (grains,
spheres, steps of each phase) and /proc/PID/status (talus' own peak rss, VmHWM, read every
50 ms: /usr/bin/time's figure would be the report's python child's); the process' wall time
counts the results and the report written too.
ns per sphere-step = wall s * 1e9 / (spheres * steps).
memory: peak rss / spheres and / grains, and the rss added per added sphere against the
smallest size (what the arrays cost, without the program's fixed share).

stages:
  growth   every --sizes factor on each of --threads
  strong   the --strong-size factor on every --strong-threads count ("all": every core)
  dense    the flow alone (--flow s) from the paper's settled sample laid side by side
           sqrt(k) x sqrt(k) times (sample.packing; k a square): the cost of a step in a bed
           of contacts, which the short growth runs (a loose cloud falling) barely have. the
           tiles' seams are not settled, so it is a cost, not a flow to read physics from.

options:
  --sizes "1 4 16 64"     size factors of the growth and dense stages
  --threads LIST          thread counts of the growth stage ("1 2"; "all": every core)
  --strong-size K         size factor of the strong-scaling stage (20: ~228,000 spheres)
  --strong-threads LIST   thread counts of the strong stage ("1 2 all"; repeats dropped)
  --stages LIST           "growth strong" (dense: on its own, it needs a settled sample)
  --settle S              settling.max_time in s (0.01)
  --flow S                run.flow_time in s (0.01)
  --repeat N              runs of every point (1); the table, csv and figure keep the fastest
                          (least stepping wall time): the load of a shared machine only slows
  --build-dir DIR         cmake build folder with talus built (build)
  --csv FILE              rows appended (bench/growth.csv)
  --figure FILE           the growth stage's figure (docs/images/growth.png; dense: FILE with
                          -dense before .png); "" for none
  --no-append             print the tables, leave the csv alone
  --keep                  keep each run's results folder (build/bench/growth/...)
  --packing FILE          stage dense: the 1x scenario's settled_grains.csv (unset: settled
                          once here, settling.max_time 1 s, kept in build/bench/growth/)
  --dense-threads LIST    stage dense: thread counts ("1 2")
exit codes: 0 done, 1 a run failed, 2 a bad option.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import time
from pathlib import Path

from workloads import commit, machine  # the csv's commit and machine columns, as its rows

ROOT = Path(__file__).resolve().parent.parent
SCENARIO = "scenarios/L44-H15-a40.toml"
PAPER = {"sample.length": 0.44, "flume.width": 0.3, "flume.length": 2.19}  # m
STAGES = ("contacts", "gather", "integrate", "links", "neighbours", "sensors", "sort")
FIELDS = ("date,commit,machine,stage,size,threads,grains,spheres,settling_steps,flow_steps,"
          "setup_s,settling_s,flow_s,ns_settling,ns_flow,ns_step,"
          + ",".join(f"ns_{s}" for s in STAGES)
          + ",neighbour_builds,builds_per_1000_steps,peak_rss_kb,rss_b_per_sphere,"
            "rss_b_per_grain,process_s,share_all_threads,load_1min").split(",")


class Failed(Exception):
    """a run failed: the message is printed, the exit code is 1."""


def note(text):
    print(f"growth: {text}", file=sys.stderr, flush=True)


class Parser(argparse.ArgumentParser):
    def error(self, message):
        print(f"growth: {message}", file=sys.stderr)
        sys.exit(2)


def positive_numbers(text, kind, name):
    try:
        values = [kind(v) for v in text.split()]
    except ValueError:
        values = []
    if not values or any(v <= 0 for v in values):
        print(f"growth: {name} must be a list of numbers > 0, not '{text}'", file=sys.stderr)
        sys.exit(2)
    return values


def parse_options(argv):
    p = Parser(description="talus' cost against the flume's size", add_help=True)
    p.add_argument("--sizes", default="1 4 16 64")
    p.add_argument("--threads", default="1 2")
    p.add_argument("--strong-size", type=float, default=20)
    p.add_argument("--strong-threads", default="1 2 all")
    p.add_argument("--stages", default="growth strong")
    p.add_argument("--settle", type=float, default=0.01)
    p.add_argument("--flow", type=float, default=0.01)
    p.add_argument("--repeat", type=int, default=1)
    p.add_argument("--build-dir", type=Path, default=Path("build"))
    p.add_argument("--csv", type=Path, default=Path("bench/growth.csv"))
    p.add_argument("--figure", default="docs/images/growth.png")
    p.add_argument("--no-append", dest="append", action="store_false")
    p.add_argument("--keep", action="store_true")
    p.add_argument("--packing", default="")
    p.add_argument("--dense-threads", default="1 2")
    o = p.parse_args(argv)
    o.sizes = positive_numbers(o.sizes, float, "--sizes")
    all_cores = str(os.cpu_count() or 1)
    threads = positive_numbers(o.strong_threads.replace("all", all_cores), int, "--strong-threads")
    o.strong_threads = sorted(set(threads))
    o.threads = sorted(set(positive_numbers(o.threads.replace("all", all_cores), int, "--threads")))
    o.dense_threads = sorted(set(positive_numbers(o.dense_threads.replace("all", all_cores), int,
                                                  "--dense-threads")))
    o.stages = o.stages.split()
    for s in o.stages:
        if s not in ("growth", "strong", "dense"):
            p.error(f"--stages: '{s}' is none of growth, strong, dense")
    if "dense" in o.stages:
        for k in o.sizes:
            if math.isqrt(round(k)) ** 2 != k:
                p.error(f"--sizes: stage dense lays tiles sqrt(k) x sqrt(k): {k:g} is no square")
    if o.packing and not Path(o.packing).is_file():
        p.error(f"--packing: no file '{o.packing}'")
    for name in ("strong_size", "settle", "flow", "repeat"):
        if not getattr(o, name) > 0:
            p.error(f"--{name.replace('_', '-')} must be > 0, not {getattr(o, name)}")
    o.talus = o.build_dir / "talus"
    if not os.access(o.talus, os.X_OK):
        p.error(f"--build-dir: no talus in {o.build_dir} "
                f"(cmake --build {o.build_dir} --target talus)")
    return o


# ---- one run ------------------------------------------------------------------------------------

def scaled_keys(size):
    """the --set keys of size factor `size`: sample length and flume width by sqrt(size)."""
    s = math.sqrt(size)
    length = PAPER["sample.length"] * s
    return {"sample.length": length, "flume.width": PAPER["flume.width"] * s,
            "flume.length": PAPER["flume.length"] + length - PAPER["sample.length"]}


def load_1min():
    return float(Path("/proc/loadavg").read_text().split()[0])


def high_water_kb(pid):
    """the process' own peak rss so far (VmHWM), None once it has exited. its children (the
    report's python) are not in it, as they would be in /usr/bin/time's figure."""
    try:
        for line in Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
    except OSError:
        pass
    return None


def run_watched(command, log):
    """runs talus, reading its peak rss every 50 ms until it exits: (exit code, peak kB)."""
    peak = 0
    with open(log, "w") as out:
        process = subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT)
        while process.poll() is None:
            peak = max(peak, high_water_kb(process.pid) or 0)
            time.sleep(0.05)
    return process.returncode, peak


def growth_folder(o):
    return ROOT / o.build_dir / "bench" / "growth"


def settled_packing(o):
    """the 1x scenario's settled grains: --packing, or settled here once and kept."""
    if o.packing:
        return Path(o.packing).resolve()
    out = growth_folder(o) / "settled-x1"
    if not (out / "settled_grains.csv").is_file():
        note(f"settling the paper's sample once (up to 1 s simulated) into {out}")
        command = [str(o.talus), "run", SCENARIO, "--out", str(out), "--force",
                   "--set", "settling.max_time=1", "--set", "run.flow_time=0.005"]
        with open(str(out) + ".log", "w") as log:
            if subprocess.run(command, stdout=log, stderr=subprocess.STDOUT).returncode != 0:
                raise Failed(f"the settling run failed: see {out}.log")
    return out / "settled_grains.csv"


def tiled_packing(source, size, into):
    """the settled grains laid n x n times (n = sqrt(size)): copies along x by the sample's
    length and along y by the flume's width, ids renumbered; every other column as read."""
    n = math.isqrt(round(size))
    lines = Path(source).read_text().splitlines()
    header = lines[0].split(",")
    ix, iy, iid = header.index("x_m"), header.index("y_m"), header.index("id")
    rows = [line.split(",") for line in lines[1:] if line]
    out = [lines[0]]
    for i in range(n):
        for j in range(n):
            for r in rows:
                copy = list(r)
                copy[iid] = str(len(out) - 1)
                copy[ix] = repr(float(r[ix]) + i * PAPER["sample.length"])
                copy[iy] = repr(float(r[iy]) + j * PAPER["flume.width"])
                out.append(",".join(copy))
    into.write_text("\n".join(out) + "\n")
    return into


def run_once(o, stage, size, threads, repeat):
    out = growth_folder(o) / f"{stage}-x{size:g}-t{threads}-r{repeat}"
    out.parent.mkdir(parents=True, exist_ok=True)
    command = [str(o.talus), "run", SCENARIO,
               "--threads", str(threads), "--out", str(out), "--force",
               "--set", f"settling.max_time={o.settle}", "--set", f"run.flow_time={o.flow}"]
    if stage == "dense":
        # laid again for every run: a file left by a run from another --packing is not reused.
        packing = tiled_packing(settled_packing(o), size,
                                growth_folder(o) / f"packing-x{size:g}.csv")
        command += ["--set", f"sample.packing={packing}"]
    for key, value in scaled_keys(size).items():
        command += ["--set", f"{key}={value:.6f}"]
    load = load_1min()
    began = time.monotonic()
    code, rss_kb = run_watched(command, str(out) + ".log")
    process_s = time.monotonic() - began
    if code != 0:
        raise Failed(f"x{size:g} on {threads} threads exited {code}: see {out}.log")
    timing = json.loads((out / "timing.json").read_text())
    run = json.loads((out / "run.json").read_text())
    row = reading(o, stage, size, threads, timing, run, rss_kb,
                  process_s, load)
    if not o.keep:
        shutil.rmtree(out)
        if stage == "dense":
            packing.unlink()
    return row


def share_on_all(governor):
    timed = sum(governor[f"wall_s_on_{k}"] for k in ("all_threads", "one_thread", "fewer_threads"))
    return governor["wall_s_on_all_threads"] / timed if timed > 0 else 1.0


def reading(o, stage, size, threads, timing, run, rss_kb, process_s, load):
    spheres, grains = run["spheres"], run["grains"]
    settle_steps, flow_steps = run["settling"]["steps"], run["flow"]["steps"]
    steps = timing["steps"]
    wall = timing["wall_seconds"]
    stepped = wall["settling"] + wall["flow"]
    per = 1e9 / spheres
    governor = timing["thread_governor"]
    row = {
        "stage": stage, "size": size, "threads": threads, "grains": grains, "spheres": spheres,
        "settling_steps": settle_steps, "flow_steps": flow_steps, "setup_s": wall["setup"],
        "settling_s": wall["settling"], "flow_s": wall["flow"],
        "ns_settling": per * wall["settling"] / settle_steps if settle_steps else float("nan"),
        "ns_flow": per * wall["flow"] / flow_steps, "ns_step": per * stepped / steps,
        "neighbour_builds": timing["neighbour_builds"],
        "builds_per_1000_steps": 1000 * timing["neighbour_builds"] / steps,
        "peak_rss_kb": rss_kb, "rss_b_per_sphere": rss_kb * 1024 / spheres,
        "rss_b_per_grain": rss_kb * 1024 / grains, "process_s": process_s,
        # of the governor's timed windows, the share on all threads: 1 for a 1-thread run,
        # below 1 where the run gave way to a busy core and stepped on fewer.
        "share_all_threads": share_on_all(governor) if threads > 1 else 1.0,
        "load_1min": load,
    }
    for s in STAGES:
        row[f"ns_{s}"] = per * timing["engine_stage_seconds"].get(s, 0.0) / steps
    return row


def best_of(o, stage, size, threads):
    rows = []
    for r in range(o.repeat):
        note(f"{stage}: x{size:g} on {threads} threads, run {r + 1} of {o.repeat}")
        rows.append(run_once(o, stage, size, threads, r))
        note(f"  {rows[-1]['spheres']} spheres, {rows[-1]['ns_step']:.1f} ns a sphere-step, "
             f"setup {rows[-1]['setup_s']:.2f} s, "
             f"peak rss {rows[-1]['peak_rss_kb'] / 1024:.0f} MiB")
    return min(rows, key=lambda row: row["settling_s"] + row["flow_s"])


# ---- tables, csv, figure ------------------------------------------------------------------------

def rss_growth(row, first):
    """bytes of peak rss per sphere added since the first row."""
    added = row["spheres"] - first["spheres"]
    return (row["peak_rss_kb"] - first["peak_rss_kb"]) * 1024 / added if added else None


def print_growth(rows):
    first = rows[0]
    print(f"{'size':>5} {'spheres':>8} {'setup s':>8} {'ns/sph-step':>11} {'settle':>7} "
          f"{'flow':>7} {'vs 1x':>6} {'neigh':>6} {'contact':>7} {'gather':>6} {'integr':>6} "
          f"{'builds/1k':>9} {'rss MiB':>8} {'B/sphere':>8} {'B/added':>8} {'all thr':>7}")
    for r in rows:
        growth = rss_growth(r, first)
        print(f"{r['size']:>4g}x {r['spheres']:>8} {r['setup_s']:>8.2f} {r['ns_step']:>11.1f} "
              f"{r['ns_settling']:>7.1f} {r['ns_flow']:>7.1f} "
              f"{r['ns_step'] / first['ns_step']:>6.2f} {r['ns_neighbours']:>6.1f} "
              f"{r['ns_contacts']:>7.1f} {r['ns_gather']:>6.1f} {r['ns_integrate']:>6.1f} "
              f"{r['builds_per_1000_steps']:>9.2f} {r['peak_rss_kb'] / 1024:>8.0f} "
              f"{r['rss_b_per_sphere']:>8.0f} {'-' if growth is None else f'{growth:.0f}':>8} "
              f"{r['share_all_threads']:>7.2f}")


def print_strong(rows):
    one = next((r for r in rows if r["threads"] == 1), rows[0])
    print(f"{'threads':>7} {'spheres':>8} {'stepping s':>10} {'ns/sph-step':>11} {'speed-up':>8} "
          f"{'efficiency':>10} {'all thr':>7}")
    for r in rows:
        stepped = r["settling_s"] + r["flow_s"]
        speedup = (one["settling_s"] + one["flow_s"]) / stepped
        print(f"{r['threads']:>7} {r['spheres']:>8} {stepped:>10.2f} {r['ns_step']:>11.1f} "
              f"{speedup:>8.2f} {speedup * one['threads'] / r['threads']:>10.2f} "
              f"{r['share_all_threads']:>7.2f}")


def text_of(value):
    return f"{value:.6g}" if isinstance(value, float) else str(value)


def append_rows(csv, rows):
    csv = ROOT / csv
    when = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    lines = [] if csv.is_file() and csv.stat().st_size > 0 else [",".join(FIELDS)]
    fixed = {"date": when, "commit": commit(), "machine": machine()}
    for r in rows:
        full = {**fixed, **r}
        lines.append(",".join(text_of(full[f]) for f in FIELDS))
    with open(csv, "a") as out:
        out.write("\n".join(lines) + "\n")
    note(f"appended {len(rows)} rows to {csv}")


def figure(path, rows, setup_label="placing the sample"):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    (cost, stages), (memory, setup) = axes
    counts = sorted({r["threads"] for r in rows})
    by = {t: [r for r in rows if r["threads"] == t] for t in counts}
    spheres = {t: [r["spheres"] for r in by[t]] for t in counts}
    for t in counts:
        line, = cost.plot(spheres[t], [r["ns_step"] for r in by[t]], "o-",
                          label=f"{t} thread{'s' if t > 1 else ''}: settling + flow")
        if any(r["settling_steps"] for r in by[t]):
            cost.plot(spheres[t], [r["ns_settling"] for r in by[t]], "s--",
                      color=line.get_color(), label="  settling")
        cost.plot(spheres[t], [r["ns_flow"] for r in by[t]], "^:", color=line.get_color(),
                  label="  flow")
    cost.set_title("ns a sphere-step")
    first = counts[0]
    for stage in ("integrate", "neighbours", "gather", "contacts", "sort", "sensors"):
        stages.plot(spheres[first], [r[f"ns_{stage}"] for r in by[first]], "o-", label=stage)
    stages.set_title(f"the engine's stages, {first} thread{'s' if first > 1 else ''} "
                     "(ns a sphere-step)")
    rows_1 = by[first]
    memory.plot(spheres[first], [r["rss_b_per_sphere"] for r in rows_1], "ko-",
                label="peak rss / spheres")
    added = [(r["spheres"], rss_growth(r, rows_1[0])) for r in rows_1[1:]]
    memory.plot([a for a, _ in added], [g for _, g in added], "s--",
                label="rss added / sphere added (against the smallest)")
    memory.axhline(1024, color="grey", lw=0.8, ls=":", label="1 kB")
    memory.set_title("bytes a sphere")
    setup.plot(spheres[first], [1e6 * r["setup_s"] / r["spheres"] for r in rows_1], "ko-",
               label=f"{setup_label}: us a sphere")
    setup.plot(spheres[first], [r["builds_per_1000_steps"] for r in rows_1], "s--",
               label="neighbour builds a 1000 steps")
    setup.set_title(f"{setup_label.split(':')[0]} and rebuilds")
    for ax in axes.flat:
        ax.set_xscale("log")
        ax.set_ylim(bottom=0)
        ax.set_xlabel("spheres")
        ax.legend(fontsize=7)
    fig.suptitle("L44-H15-a40 scaled k times (sample length and flume width x sqrt(k)), k = "
                 + ", ".join(f"{r['size']:g}" for r in by[first]), fontsize=10)
    fig.tight_layout()
    path = ROOT / path
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    note(f"figure: {path}")


def main(argv):
    sys.stdout.reconfigure(line_buffering=True)
    os.chdir(ROOT)
    o = parse_options(argv)
    print(f"{os.uname().nodename}, {os.cpu_count()} cores; load at the start: "
          f"{Path('/proc/loadavg').read_text().split()[:3]}; settle {o.settle} s, flow {o.flow} s")
    kept = []
    if "growth" in o.stages:
        rows = []
        for threads in o.threads:
            rows += [best_of(o, "growth", k, threads) for k in o.sizes]
        for threads in o.threads:
            print(f"growth on {threads} thread{'s' if threads > 1 else ''}:")
            print_growth([r for r in rows if r["threads"] == threads])
        kept += rows
        if o.figure:
            figure(o.figure, rows)
    if "dense" in o.stages:
        rows = []
        for threads in o.dense_threads:
            rows += [best_of(o, "dense", k, threads) for k in o.sizes]
        for threads in o.dense_threads:
            print(f"dense (flow from the tiled settled sample) on {threads} thread"
                  f"{'s' if threads > 1 else ''}:")
            print_growth([r for r in rows if r["threads"] == threads])
        kept += rows
        if o.figure:
            figure(o.figure.replace(".png", "-dense.png"), rows, "reading the packing")
    if "strong" in o.stages:
        rows = [best_of(o, "strong", o.strong_size, t) for t in o.strong_threads]
        print_strong(rows)
        kept += rows
    if o.append:
        append_rows(o.csv, kept)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except Failed as failure:
        note(str(failure))
        sys.exit(1)
