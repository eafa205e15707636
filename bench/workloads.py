#!/usr/bin/python3
"""whole-workload benchmark: talus against yade and lammps on one settled box of spheres, and
talus' own flume run of the paper's test; prints a table and appends to bench/results.csv.
  bench/workloads.py                        # 10,000 spheres, 2000 steps, 1 and 2 threads
  bench/workloads.py --spheres 2000 --steps 200 --stages box --no-append   # a quick check
run it on an otherwise idle machine: every number is a wall time.

stage "box" (bench/box_workload.cpp, bench/box.yade.py, bench/box.lammps): talus settles
N spheres of 10-20 mm in a closed 1.0 x 0.3 x 0.6 m box once (build/bench/box-settled-N.txt,
kept for later runs: --resettle), then each code reads that file and times the same steps
with the same dt from rest; ns per sphere-step = wall s * 1e9 / (spheres * steps). the law
and how each code maps it are stated in the three files.
stage "flow": `talus run scenarios/L44-H15-a40.toml` with settling cut to 0.05 s and a short
flow (--flow-time); its timing.json's ns_per_sphere_step covers settling + flow together, and
the grains (dyads) are the scenario's, not the box's.
stage "full" (not in the default stages; tools/bench-workloads.sh runs it): the full paper test,
`talus run scenarios/L44-H15-a40.toml --set sample.mass_basis=eq6` as tools/run-paper-test.sh
runs it (settling + 4 s of flow), on each thread count, --full-runs times (1 then 2 threads in
each run, so that a pair sees the same hour of the vm); wall s is timing.json's total.
stage "scaling": talus alone on the settled box copied 1x1, 2x2 and 4x4 times side by side in
one box that holds them (10k, 40k and 160k spheres for the default box), on 1 thread; prints
ns per sphere-step and peak RSS of each, and the RSS growth per added sphere.

options:
  --spheres N          box spheres (10000)
  --steps N            timed steps of every code (2000)
  --threads "1 2"      thread counts, for every code. lammps: debian's build has no OPENMP
                       package, so N > 1 runs N mpi ranks (code "lammps-mpi")
  --codes "talus yade lammps"
  --stages "box flow scaling"
  --scaling-steps N    stage scaling: timed steps at each size (500)
  --repeat N           runs of every figure; the table, the targets and the csv take the
                       run of median wall time (3: this VM drifts by up to 25 % run to run)
  --flow-time S        stage flow: run.flow_time in s (0.2)
  --flow-settle S      stage flow: settling.max_time in s (0.05)
  --full-runs N        stage full: runs on each thread count (1); the speed-up target is
                       read on every run's pair
  --build-dir DIR      cmake build folder (build)
  --no-build           use the binaries in DIR as they are
  --no-install         skip yade or lammps when missing, instead of apt-get install
  --resettle           settle the box again even if its file exists
  --no-append          print the table, leave the csv alone
  --csv FILE           the csv the rows go to (bench/results.csv)
  --jobs N             build jobs (all cores)
bench/results.csv: date,commit,machine,workload,code,threads,spheres,steps,dt_s,wall_s,
ns_per_sphere_step (commit gets "-dirty" when tracked files differ from it).
after the tables it prints issue 36's targets against this run's figures, met or not: the full
test (this run's stage full, else the last tools/run-paper-test.sh in results/) <= 90 s on 2
threads, 2 threads >= 1.8x 1 thread on every pair of full runs, the box >= 2x lammps on 1
thread and >= 1.5x on 2; and issue 13's scaling ones (linear in N is read as: the cost per
sphere-step at the largest size within 20 % of the smallest).
exit codes: 0 done, 1 a build failed or no figure came out, 2 a bad option.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import time
from collections import namedtuple
from fractions import Fraction
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CSV_HEADER = ("date,commit,machine,workload,code,threads,spheres,steps,dt_s,wall_s,"
              "ns_per_sphere_step")

# one figure: every field the text it is printed as ("-" for no end kinetic energy).
Row = namedtuple("Row", "workload code threads spheres steps dt wall ns ke")
# one size of the scaling stage.
Size = namedtuple("Size", "spheres ns rss_kb")


class Failed(Exception):
    """the run cannot go on: the message (if any) is printed, the exit code is 1."""


def note(text):
    print(f"workloads: {text}", file=sys.stderr, flush=True)


def cores():
    return subprocess.run(["nproc"], capture_output=True, text=True).stdout.strip()


# ---- options --------------------------------------------------------------------------------

class Parser(argparse.ArgumentParser):
    def error(self, message):
        print(f"workloads: {message} (see --help)", file=sys.stderr)
        sys.exit(2)


def parse_options(argv):
    p = Parser(add_help=False, allow_abbrev=False)
    p.add_argument("-h", "--help", action="store_true")
    p.add_argument("--spheres", default="10000")
    p.add_argument("--steps", default="2000")
    p.add_argument("--threads", default="1 2")
    p.add_argument("--codes", default="talus yade lammps")
    p.add_argument("--stages", default="box flow scaling")
    p.add_argument("--scaling-steps", default="500")
    p.add_argument("--repeat", default="3")
    p.add_argument("--flow-time", default="0.2")
    p.add_argument("--flow-settle", default="0.05")
    p.add_argument("--full-runs", default="1")
    p.add_argument("--build-dir", default="build")
    p.add_argument("--no-build", dest="build", action="store_false")
    p.add_argument("--no-install", dest="install", action="store_false")
    p.add_argument("--resettle", action="store_true")
    p.add_argument("--no-append", dest="append", action="store_false")
    p.add_argument("--csv", default="bench/results.csv")
    p.add_argument("--jobs", default=None)
    o, unknown = p.parse_known_args(argv)
    if o.help:
        print(__doc__, end="")
        sys.exit(0)
    if unknown:
        p.error(f"unknown option {unknown[0]}")
    if not re.fullmatch(r"[0-9]+", o.repeat) or int(o.repeat) == 0:
        print(f"workloads: --repeat {o.repeat}: expected a whole number >= 1",
              file=sys.stderr)
        sys.exit(2)
    o.repeat_text, o.repeat = o.repeat, int(o.repeat)
    if not re.fullmatch(r"[0-9]+", o.full_runs) or int(o.full_runs) == 0:
        print(f"workloads: --full-runs {o.full_runs}: expected a whole number >= 1",
              file=sys.stderr)
        sys.exit(2)
    o.full_runs = int(o.full_runs)
    o.threads, o.codes, o.stages = o.threads.split(), o.codes.split(), o.stages.split()
    o.jobs = o.jobs or cores()
    o.build_dir = Path(o.build_dir)
    return o


# ---- numbers as the shell tools printed them --------------------------------------------------

def fixed(x, decimals=2):
    return f"{x:.{decimals}f}"


def as_number(text):
    """awk's `+0`: the number a field reads as, 0 when it is none."""
    try:
        return float(text)
    except ValueError:
        return 0.0


def long_double_fixed(text, decimals):
    """bash's printf %.Nf: the text read as an x87 long double (64-bit mantissa), then rounded.
    a double rounds some ties the other way (2.0825 -> 2.082, not 2.083)."""
    exact = Fraction(text.strip())
    sign = "-" if exact < 0 else ""
    exact = abs(exact)
    if exact:
        e = exact.numerator.bit_length() - exact.denominator.bit_length()
        if Fraction(2) ** e > exact:
            e -= 1
        scale = Fraction(2) ** (63 - e)
        exact = round(exact * scale) / scale  # ties to even, as strtold
    scaled = round(exact * 10**decimals)  # the exact value rounded, ties to even, as printf
    digits = str(scaled).rjust(decimals + 1, "0")
    return sign + (digits[:-decimals] + "." + digits[-decimals:] if decimals else digits)


def ns_per_sphere_step(wall, spheres, steps):
    return fixed(as_number(wall) * 1e9 / (as_number(spheres) * as_number(steps)))


def ratio(a, b):
    """a / b to 2 places, or "" when either is missing (or b is 0)."""
    if not a or not b or as_number(b) == 0:
        return ""
    return fixed(as_number(a) / as_number(b))


# ---- build and the other codes ----------------------------------------------------------------

def run_logged(command, log, env=None, mode="w"):
    """runs command with stdout and stderr to log; whether it exited 0."""
    with open(log, mode) as out:
        return subprocess.run(command, stdout=out, stderr=subprocess.STDOUT,
                              env=env).returncode == 0


def with_threads(threads):
    return dict(os.environ, OMP_NUM_THREADS=str(threads))


def tail(path, lines):
    text = Path(path).read_text(errors="replace").splitlines()
    for line in text[-lines:]:
        print(line, flush=True)


def build(o, logs):
    targets = ["box_workload"] + (["talus"] if {"flow", "full"} & set(o.stages) else [])
    if not (o.build_dir / "CMakeCache.txt").is_file():
        rc = subprocess.run(["tools/setup.sh"]).returncode
        if rc != 0:
            sys.exit(rc)
        if not run_logged(["cmake", "-S", ".", "-B", str(o.build_dir),
                           "-DCMAKE_BUILD_TYPE=Release"], logs / "cmake.log"):
            print((logs / "cmake.log").read_text(errors="replace"), end="")
            raise Failed()
    note(f"building {' '.join(targets)} in {o.build_dir}")
    if not run_logged(["cmake", "--build", str(o.build_dir), "--target", *targets, "-j", o.jobs],
                      logs / "build.log"):
        tail(logs / "build.log", 40)
        raise Failed()


def package_installed(package):
    status = subprocess.run(["dpkg-query", "-W", "-f=${Status}", package],
                            capture_output=True, text=True).stdout
    return "install ok installed" in status


def ensure_package(o, logs, package, binary):
    """debian packages, installed when missing (as tools/setup.sh does); whether binary runs."""
    if shutil.which(binary):
        return True
    if not package_installed(package):
        if not o.install:
            note(f"{package} is not installed (--no-install): skipped")
            return False
        note(f"installing {package}")
        sudo = ["sudo"] if os.getuid() != 0 else []
        log = logs / f"apt-{package}.log"
        env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
        ok = run_logged([*sudo, "apt-get", "update", "-qq"], log, env) and run_logged(
            [*sudo, "apt-get", "install", "-y", "-qq", "--no-install-recommends", package],
            log, env, mode="a")
        if not ok:
            note(f"could not install {package} (see {log}): skipped")
            return False
    if not shutil.which(binary):
        note(f"{package} gives no {binary} binary: skipped")
        return False
    return True


def codes_to_run(o, logs):
    codes = []
    for code in o.codes:
        if code == "talus":
            codes.append("talus")
        elif code in ("yade", "lammps"):
            binary = "yade" if code == "yade" else "lmp"
            if "box" in o.stages and ensure_package(o, logs, code, binary):
                codes.append(code)
        else:
            note(f"unknown code {code}: skipped")
    return codes


# ---- the settled box, once --------------------------------------------------------------------

class Box:
    def __init__(self, o, out, logs):
        self.o, self.logs = o, logs
        self.workload = o.build_dir / "bench" / "box_workload"
        self.settled = out / f"box-settled-{o.spheres}.txt"
        self.resettle = o.resettle

    def ensure_settled(self):
        o, log = self.o, self.logs / f"settle-{self.o.spheres}.log"
        if not self.resettle and self.settled.is_file() and self.settled.stat().st_size > 0:
            note(f"reusing {self.settled} (--resettle to settle again)")
            return
        note(f"settling {o.spheres} spheres (once; log {log})")
        most = str(max([1] + [int(t) for t in o.threads]))
        with open(log, "w") as err:
            rc = subprocess.run([str(self.workload), "settle", "--spheres", o.spheres, "--out",
                                 str(self.settled), "--threads", most], stderr=err,
                                env=with_threads(most)).returncode
        if rc != 0:
            tail(log, 20)
            raise Failed()
        lines = log.read_text(errors="replace").splitlines()[-2:]
        for line in lines:
            print(line, file=sys.stderr, flush=True)
        self.resettle = False  # once per invocation, whichever stage asks first

    def header(self, name):
        """the fields after `# name` in the settled file."""
        for line in self.settled.read_text().splitlines():
            if line.startswith(f"# {name} "):
                return line.split()[2:]
        return []

    def law(self):
        """the law's constants for lammps, from talus' own functions: dt, lmp_kn, ..."""
        law = subprocess.run([str(self.workload), "law", "--in", str(self.settled)],
                             stdout=subprocess.PIPE, text=True)
        if law.returncode != 0:
            sys.exit(law.returncode)
        text = law.stdout.rstrip("\n")
        if any(not re.fullmatch(r"[a-z_]+=[-+0-9.e]+", line) for line in text.split("\n")):
            note(f"unexpected law output: {text}")
            raise Failed()
        return dict(line.split("=", 1) for line in text.split("\n"))


# ---- timings out of the codes' logs -----------------------------------------------------------

def bench_line(log):
    """the BENCH line talus' box_workload and yade print, or None."""
    for line in Path(log).read_text(errors="replace").splitlines():
        if line.startswith("BENCH "):
            return line
    return None


def bench_field(line, key):
    found = re.findall(rf" {key}=([^ ]*)", line)
    return found[-1] if found else ""


def bench_row(workload, code, line):
    field = lambda key: bench_field(line, key)  # noqa: E731
    n, s, wall = field("spheres"), field("steps"), field("wall_s")
    return Row(workload, code, field("threads"), n, s, field("dt_s"), wall,
               ns_per_sphere_step(wall, n, s), field("ke_j") or "-")


def lammps_timing(log, steps):
    """from lammps' log: wall s, procs, steps and atoms of "Loop time of W on P procs for S
    steps with N atoms", and thermo's last row's kinetic energy ("" when none)."""
    lines = Path(log).read_text(errors="replace").splitlines()
    loop = next((line.split() for line in lines if line.startswith("Loop time of")), None)
    if loop is None:
        return None
    ke = ""
    for line in lines:
        f = line.split()
        if len(f) == 3 and same_number(f[0], steps):
            ke = f"{as_number(f[2]):.4e}"
    return loop[3], loop[5], loop[8], loop[11], ke


def same_number(a, b):
    try:
        return float(a) == float(b)
    except ValueError:
        return a == b


def flow_timing(folder):
    """threads, spheres, steps, dt, wall s (settling + flow) and ns of a talus run's folder."""
    run = json.loads((folder / "run.json").read_text())
    timing = json.loads((folder / "timing.json").read_text())
    wall = timing["wall_seconds"]["settling"] + timing["wall_seconds"]["flow"]
    return (str(timing["threads"]), str(run["spheres"]), str(timing["steps"]), str(run["dt_s"]),
            str(wall), timing["ns_per_sphere_step"])


# ---- the stages ---------------------------------------------------------------------------------

def time_talus_box(o, box, threads):
    log = box.logs / f"box-talus-t{threads}.log"
    note(f"talus box, {threads} threads")
    if not run_logged([str(box.workload), "time", "--in", str(box.settled), "--steps", o.steps,
                       "--threads", threads], log, with_threads(threads)):
        note(f"talus failed, see {log}")
        return None
    line = bench_line(log)
    if line is None:
        note(f"talus gave no BENCH line, see {log}")
        raise Failed()
    return bench_row("box", "talus", line)


def time_yade_box(o, box, threads):
    log = box.logs / f"box-yade-t{threads}.log"
    note(f"yade box, {threads} threads")
    # -n: no gui, -x: exit when the script ends.
    ok = run_logged(["yade", "-j", threads, "-n", "-x", "bench/box.yade.py", str(box.settled),
                     o.steps], log, with_threads(threads))
    line = bench_line(log) if ok else None
    if line is None:
        note(f"yade failed, see {log}")
        return None
    return bench_row("box", "yade", line)


def write_lammps_data(box, data):
    """atom_style sphere: id type diameter density x y z. the box is 2 cm larger than the walls
    on every side (boundary f f f would drop a sphere that pokes out)."""
    rho = (box.header("density") or [""])[0]
    bx, by, bz = (as_number(v) for v in box.header("box"))
    margin = 0.02
    atoms = []
    for line in box.settled.read_text().splitlines():
        f = line.split()
        if line.startswith("#") or len(f) != 4:
            continue
        atoms.append(f"{len(atoms) + 1} 1 {2 * as_number(f[3]):.9e} {rho} {f[0]} {f[1]} {f[2]}")
    text = ["LAMMPS data file: talus box workload", "", f"{len(atoms)} atoms", "1 atom types", "",
            f"{-margin:g} {bx + margin:g} xlo xhi", f"{-margin:g} {by + margin:g} ylo yhi",
            f"{-margin:g} {bz + margin:g} zlo zhi", "", "Atoms # sphere", "", *atoms]
    data.write_text("\n".join(text) + "\n")


def lammps_has_openmp():
    """threads need the OPENMP package (its /omp styles); its "Installed packages" list says."""
    help_text = subprocess.run(["lmp", "-h"], capture_output=True, text=True).stdout
    listed = False
    for line in help_text.splitlines():
        if line.startswith("Installed packages:"):
            listed = True
        elif listed and line.startswith("List of"):
            break
        elif listed and re.search(r"(?<![A-Za-z0-9_])OPENMP(?![A-Za-z0-9_])", line):
            return True
    return False


def lammps_launch(threads, openmp):
    """the code's name and the command that starts lammps on `threads`, or (None, None)."""
    if threads == "1":
        return "lammps", ["lmp"]
    if openmp:
        return "lammps", ["env", f"OMP_NUM_THREADS={threads}", "lmp", "-sf", "omp", "-pk", "omp",
                          threads]
    if shutil.which("mpirun"):
        launch = ["mpirun", "-np", threads]
        version = subprocess.run(["mpirun", "--version"], capture_output=True, text=True)
        if "Open MPI" in version.stdout + version.stderr:
            # open mpi refuses root without this, and more ranks than cores without the other.
            if os.getuid() == 0:
                launch.append("--allow-run-as-root")
            launch.append("--oversubscribe")
        return "lammps-mpi", launch + ["lmp"]
    note(f"lammps: no OPENMP package and no mpirun: {threads} threads skipped")
    return None, None


def time_lammps_box(o, box, threads, law, openmp, out):
    data = out / f"box-{law['spheres']}.lammps-data"  # the spheres the settled file holds
    if (not data.is_file() or data.stat().st_size == 0
            or data.stat().st_mtime < box.settled.stat().st_mtime):
        write_lammps_data(box, data)
    bx, by, bz = box.header("box")
    variables = {"data": str(data), "steps": o.steps, "dt": law["dt"], "kn": law["lmp_kn"],
                 "kt": law["lmp_kt"], "gamman": law["lmp_gamman"],
                 "kn_wall": law["lmp_kn_wall"], "kt_wall": law["lmp_kt_wall"],
                 "gamman_wall": law["lmp_gamman_wall"], "xmu": law["friction"],
                 "box_x": bx, "box_y": by, "box_z": bz}
    name, launch = lammps_launch(threads, openmp)
    if name is None:
        return None
    log = box.logs / f"box-lammps-t{threads}.log"
    note(f"{name} box, {threads} threads")
    command = launch + ["-echo", "none", "-screen", "none", "-log", str(log), "-in",
                        "bench/box.lammps"]
    for key, value in variables.items():
        command += ["-var", key, value]
    ok = run_logged(command, f"{log}.out", with_threads(1))
    timing = lammps_timing(log, o.steps) if ok and log.is_file() else None
    if timing is None:
        note(f"{name} failed, see {log} and {log}.out")
        return None
    wall, procs, steps, atoms, ke = timing
    if name != "lammps-mpi" and procs != "1":
        note(f"lammps ran on {procs} procs")
    return Row("box", name, threads, atoms, steps, law["dt"], wall,
               ns_per_sphere_step(wall, atoms, steps), ke or "-")


def stage_box(o, box, codes, out):
    box.ensure_settled()
    law = box.law()
    openmp = "lammps" in codes and lammps_has_openmp()
    rows = []
    for _ in range(o.repeat):
        for t in o.threads:
            if "talus" in codes:
                rows.append(time_talus_box(o, box, t))
            if "yade" in codes:
                rows.append(time_yade_box(o, box, t))
            if "lammps" in codes:
                rows.append(time_lammps_box(o, box, t, law, openmp, out))
    return [r for r in rows if r is not None]


def stage_scaling(o, box):
    box.ensure_settled()
    rows, sizes = [], []
    for _ in range(o.repeat):
        for tiles in (1, 2, 4):
            log = box.logs / f"scaling-{tiles}x{tiles}.log"
            note(f"talus box tiled {tiles}x{tiles}, 1 thread, {o.scaling_steps} steps")
            if not run_logged([str(box.workload), "time", "--in", str(box.settled), "--steps",
                               o.scaling_steps, "--tiles", str(tiles), "--threads", "1"],
                              log, with_threads(1)):
                note(f"talus scaling {tiles}x{tiles} failed, see {log}")
                continue
            line = bench_line(log)
            if line is None:
                note(f"talus gave no BENCH line, see {log}")
                raise Failed()
            rows.append(bench_row(f"box-tiled-{tiles}x{tiles}", "talus", line))
            n = bench_field(line, "spheres")
            ns = ns_per_sphere_step(bench_field(line, "wall_s"), n, o.scaling_steps)
            sizes.append(Size(n, ns, bench_field(line, "rss_kb")))
    return rows, sizes


def stage_flow(o, out, logs):
    rows = []
    for _ in range(o.repeat):
        for t in o.threads:
            folder, log = out / f"flow-t{t}", logs / f"flow-t{t}.log"
            note(f"talus flow (L44-H15-a40, settling <= {o.flow_settle} s, flow {o.flow_time} s), "
                 f"{t} threads")
            # --set takes every value after it: it comes last.
            ok = run_logged([str(o.build_dir / "talus"), "run", "scenarios/L44-H15-a40.toml",
                             "--out", str(folder), "--threads", t, "--force", "--set",
                             f"run.flow_time={o.flow_time}", f"settling.max_time={o.flow_settle}"],
                            log, with_threads(t))
            timing = folder / "timing.json"
            # the report after the run may fail without a plotting python; the timing is first.
            if not ok and not (timing.is_file() and timing.stat().st_size > 0):
                note(f"talus flow failed, see {log}")
                continue
            try:
                threads, n, steps, dt, wall, ns = flow_timing(folder)
            except (OSError, ValueError, KeyError, TypeError):
                note(f"talus flow: cannot read {timing}")
                continue
            rows.append(Row("flow-L44-H15-a40", "talus", threads, n, steps, dt, wall,
                            fixed(float(ns)), "-"))
    return rows


def stage_full(o, out, logs):
    """the full paper test on each thread count, o.full_runs times: (rows, runs), runs a list of
    {threads: wall s} a run, for the speed-up on every pair."""
    rows, runs = [], []
    for r in range(o.full_runs):
        walls = {}
        for t in o.threads:
            folder, log = out / f"full-t{t}", logs / f"full-t{t}-run{r + 1}.log"
            note(f"talus full paper test (L44-H15-a40), {t} threads, run {r + 1} of {o.full_runs}")
            ok = run_logged([str(o.build_dir / "talus"), "run", "scenarios/L44-H15-a40.toml",
                             "--out", str(folder), "--threads", t, "--force", "--set",
                             "sample.mass_basis=eq6"], log, with_threads(t))
            timing = folder / "timing.json"
            if not ok and not (timing.is_file() and timing.stat().st_size > 0):
                note(f"talus full test failed, see {log}")
                continue
            try:
                data = json.loads(timing.read_text())
                run = json.loads((folder / "run.json").read_text())
                wall = str(data["wall_seconds"]["total"])
                spheres, steps = str(run["spheres"]), str(data["steps"])
                rows.append(Row("full-L44-H15-a40", "talus", str(data["threads"]), spheres, steps,
                                str(run["dt_s"]), wall, ns_per_sphere_step(wall, spheres, steps),
                                "-"))
                walls[str(data["threads"])] = wall
            except (OSError, ValueError, KeyError, TypeError):
                note(f"talus full test: cannot read {timing}")
        runs.append(walls)
    return rows, runs


# ---- medians: of each figure's repeats, the run of median wall time ----------------------------

def medians(items, key, value):
    """one item a key, in the order the keys first came: the repeat of median value."""
    groups = {}
    for item in items:
        groups.setdefault(key(item), []).append(item)
    picked = []
    for repeats in groups.values():
        ordered = sorted(repeats, key=lambda r: as_number(value(r)))  # stable, as the shell's
        picked.append(ordered[(len(ordered) + 1) // 2 - 1])
    return picked


# ---- the tables and the targets -----------------------------------------------------------------

def print_rows(o, rows):
    print()
    print(f"{'workload':<18} {'code':<11} {'threads':>7} {'spheres':>8} {'steps':>6} "
          f"{'wall s':>10} {'ns/sphere-step':>14} {'vs talus 1':>10} {'end KE J':>11}")
    for r in rows:
        # ratio to talus on 1 thread, same workload: > 1 is slower than talus.
        base = ""
        for q in rows:
            if q.workload == r.workload and q.code == "talus" and q.threads == "1":
                base = q.ns
        ratio_text = fixed(as_number(r.ns) / as_number(base)) if base else "-"
        wall = long_double_fixed(r.wall, 3)
        print(f"{r.workload:<18} {r.code:<11} {r.threads:>7} {r.spheres:>8} {r.steps:>6} "
              f"{wall:>10} {r.ns:>14} {ratio_text:>10} {r.ke:>11}")
    print(f"(each row: the run of median wall time of {o.repeat_text}"
          + (f"; full: of {o.full_runs}" if "full" in o.stages else "") + ")")
    if "flow" in o.stages:
        print("(flow: ns/sphere-step and wall s cover settling + flow of talus run)")
    if "box" in o.stages:
        print("(end KE: translational kinetic energy after the timed steps, a check that the codes "
              "agree)")


def rss_growth(size, smallest):
    """bytes of peak rss per added sphere."""
    added = as_number(size.spheres) - as_number(smallest.spheres)
    return f"{(as_number(size.rss_kb) - as_number(smallest.rss_kb)) * 1024 / added:.0f}"


def print_scaling(o, sizes):
    print()
    print(f"scaling, talus on 1 thread (box copied side by side; {o.scaling_steps} steps each):")
    print(f"{'spheres':>9} {'ns/sphere-step':>14} {'vs smallest':>12} {'peak RSS KiB':>16} "
          f"{'RSS growth B/sphere':>20}")
    first = sizes[0]
    for s in sizes:
        growth = "-" if s.spheres == first.spheres else rss_growth(s, first)
        vs = fixed(as_number(s.ns) / as_number(first.ns))
        print(f"{s.spheres:>9} {s.ns:>14} {vs:>12} {s.rss_kb:>16} {growth:>20}")


def ns_of(rows, workload, code, threads):
    for r in rows:
        if (r.workload, r.code, r.threads) == (workload, code, threads):
            return r.ns
    return ""


def target(text, measured, met):
    if measured:
        verdict = "met" if met(as_number(measured)) else "not met"
        print(f"  {text:<56} {measured:>10}  {verdict}")


def full_test_target(seconds):
    """issue 36's target for the full paper test's wall time on 2 threads (s, text)."""
    target("full paper test, wall s on 2 threads (<= 90; goal 60)", seconds, lambda x: x <= 90)


def print_full_test(full):
    """the last full paper test in results/: its own step and version (it may be older)."""
    timing = json.loads((full / "timing.json").read_text())
    run = json.loads((full / "run.json").read_text())
    threads = str(timing["threads"])
    seconds = str(round(timing["wall_seconds"]["total"]))
    if threads == "2":
        full_test_target(seconds)
    else:
        # tools/reproduce.sh paper makes this folder on 1 thread too: the target is for 2.
        print(f"  {'full paper test, wall s on ' + threads + ' threads':<56} {seconds:>10}  "
              "(the target is for 2 threads: tools/run-paper-test.sh --threads 2)")
    written = time.strftime("%Y-%m-%d", time.localtime((full / "timing.json").stat().st_mtime))
    print(f"    (that run: C_dt {run['scenario']['run']['dt_factor']}, talus "
          f"{run.get('talus_version', '?')}, written {written})")


def print_full_runs(rows, runs):
    """this run's stage full: the median 2-thread wall time and the speed-up of every pair."""
    full2 = [r for r in rows if r.workload == "full-L44-H15-a40" and r.threads == "2"]
    if full2:
        full_test_target(fixed(as_number(full2[0].wall), 1))
    pairs = [ratio(w["1"], w["2"]) for w in runs if "1" in w and "2" in w]
    pairs = [p for p in pairs if p]
    if pairs:
        target(f"full test, 2 threads / 1, the slowest of {len(pairs)} run(s) (>= 1.8)",
               min(pairs, key=as_number), lambda x: x >= 1.8)
        print(f"    (each run: {', '.join(pairs)})")


def print_targets(rows, sizes, runs):
    print()
    print("targets of issue 36 (the full test from this run's stage full, else from the last")
    print("tools/run-paper-test.sh --threads 2 in results/):")
    f1 = ns_of(rows, "flow-L44-H15-a40", "talus", "1")
    f2 = ns_of(rows, "flow-L44-H15-a40", "talus", "2")
    b1, b2 = ns_of(rows, "box", "talus", "1"), ns_of(rows, "box", "talus", "2")
    l1, l2 = ns_of(rows, "box", "lammps", "1"), ns_of(rows, "box", "lammps-mpi", "2")
    y1 = ns_of(rows, "box", "yade", "1")
    full = Path("results/L44-H15-a40")
    if runs:
        print_full_runs(rows, runs)
    elif (full / "timing.json").is_file():
        print_full_test(full)
    target("box, LAMMPS / talus per sphere-step at one dt, 1 thread (>= 2)", ratio(l1, b1),
           lambda x: x >= 2)
    target("box, LAMMPS / talus, 2 threads against 2 ranks (>= 1.5)", ratio(l2, b2),
           lambda x: x >= 1.5)
    flow = ratio(f1, f2)
    if flow:
        print(f"  {'short flow, speed-up on 2 threads':<56} {flow:>10}  (no target)")
    yade = ratio(y1, b1)
    if yade:
        print(f"  {'box, YADE / talus, 1 thread':<56} {yade:>10}  (no target)")
    if len(sizes) > 1:
        first, last = sizes[0], sizes[-1]
        target(f"scaling, cost per sphere-step at {last.spheres} / at {first.spheres} (<= 1.2)",
               ratio(last.ns, first.ns), lambda x: x <= 1.2)
        target("scaling, RSS growth, bytes per sphere (<= 1024)", rss_growth(last, first),
               lambda x: x <= 1024)


# ---- the csv ------------------------------------------------------------------------------------

def commit():
    """the short commit, "-dirty" when tracked files differ from it; "unknown" outside git."""
    head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
    if head.returncode != 0:
        return "unknown"
    # read-only: diff-index compares without refreshing the index.
    clean = subprocess.run(["git", "diff-index", "--quiet", "HEAD", "--"]).returncode == 0
    return head.stdout.strip() + ("" if clean else "-dirty")


def machine():
    """the host and its cpu. the family and model tell the vm's cpu generations apart (zen 3:
    25/1, zen 4: 25/17, zen 5: 26/2), which the model name alone ("AMD EPYC") does not."""
    name = family = model = ""
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        value = line.split(": ")[1] if ": " in line else ""
        if line.startswith("model name"):
            name = value
        elif line.startswith("cpu family"):
            family = value
        elif line.startswith("model\t"):
            model = value
    return f"{os.uname().nodename} {name} fam {family} model {model}".replace(",", " ")


def append_rows(csv, rows):
    csv = Path(csv)
    when = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    lines = [] if csv.is_file() and csv.stat().st_size > 0 else [CSV_HEADER]
    version, host = commit(), machine()
    for r in rows:
        lines.append(f"{when},{version},{host},{r.workload},{r.code},{r.threads},{r.spheres},"
                     f"{r.steps},{r.dt},{r.wall},{r.ns}")
    with open(csv, "a") as out:
        out.write("\n".join(lines) + "\n")
    note(f"appended {len(rows)} rows to {csv}")


# ---- the whole run ------------------------------------------------------------------------------

def main(argv):
    sys.stdout.reconfigure(line_buffering=True)  # in order with the codes' own output
    o = parse_options(argv)
    os.chdir(ROOT)
    out = o.build_dir / "bench"
    logs = out / "logs"
    logs.mkdir(parents=True, exist_ok=True)
    if o.build:
        build(o, logs)
    codes = codes_to_run(o, logs)
    box = Box(o, out, logs)

    rows, sizes = [], []
    if "box" in o.stages:
        rows += stage_box(o, box, codes, out)
    if "scaling" in o.stages and "talus" in codes:
        scaled, sizes = stage_scaling(o, box)
        rows += scaled
    if "flow" in o.stages and "talus" in codes:
        rows += stage_flow(o, out, logs)
    runs = []
    if "full" in o.stages and "talus" in codes:
        full_rows, runs = stage_full(o, out, logs)
        rows += full_rows
    rows = medians(rows, key=lambda r: r[:3], value=lambda r: r.wall)
    sizes = medians(sizes, key=lambda s: s.spheres, value=lambda s: s.ns)

    if not rows:
        note("no results")
        return 1
    print_rows(o, rows)
    if sizes:
        print_scaling(o, sizes)
    print(f"{os.uname().nodename}, {cores()} cores; lammps-mpi: threads = mpi ranks")
    print_targets(rows, sizes, runs)
    if o.append:
        append_rows(o.csv, rows)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except Failed:
        sys.exit(1)
