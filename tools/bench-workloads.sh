#!/usr/bin/env bash
# whole-workload benchmark: talus against yade and lammps on one settled box of spheres, and
# talus' own flume run of the paper's test; prints a table and appends to bench/results.csv.
#   tools/bench-workloads.sh                        # 10,000 spheres, 2000 steps, 1 and 2 threads
#   tools/bench-workloads.sh --spheres 2000 --steps 200 --stages box --no-append   # a quick check
# run it on an otherwise idle machine: every number is a wall time.
#
# stage "box" (bench/box_workload.cpp, bench/box.yade.py, bench/box.lammps): talus settles
# N spheres of 10-20 mm in a closed 1.0 x 0.3 x 0.6 m box once (build/bench/box-settled-N.txt,
# kept for later runs: --resettle), then each code reads that file and times the same steps
# with the same dt from rest; ns per sphere-step = wall s * 1e9 / (spheres * steps). the law
# and how each code maps it are stated in the three files.
# stage "flow": `talus run scenarios/L44-H15-a40.toml` with settling cut to 0.05 s and a short
# flow (--flow-time); its timing.json's ns_per_sphere_step covers settling + flow together, and
# the grains (dyads) are the scenario's, not the box's.
# stage "scaling": talus alone on the settled box copied 1x1, 2x2 and 4x4 times side by side in
# one box that holds them (10k, 40k and 160k spheres for the default box), on 1 thread; prints
# ns per sphere-step and peak RSS of each, and the RSS growth per added sphere.
#
# options:
#   --spheres N          box spheres (10000)
#   --steps N            timed steps of every code (2000)
#   --threads "1 2"      thread counts, for every code. lammps: debian's build has no OPENMP
#                        package, so N > 1 runs N mpi ranks (code "lammps-mpi")
#   --codes "talus yade lammps"
#   --stages "box flow scaling"
#   --scaling-steps N    stage scaling: timed steps at each size (500)
#   --repeat N           runs of every figure; the table, the targets and the csv take the
#                        run of median wall time (3: this VM drifts by up to 25 % run to run)
#   --flow-time S        stage flow: run.flow_time in s (0.2)
#   --flow-settle S      stage flow: settling.max_time in s (0.05)
#   --build-dir DIR      cmake build folder (build)
#   --no-build           use the binaries in DIR as they are
#   --no-install         skip yade or lammps when missing, instead of apt-get install
#   --resettle           settle the box again even if its file exists
#   --no-append          print the table, leave bench/results.csv alone
#   --jobs N             build jobs (all cores)
# bench/results.csv: date,commit,machine,workload,code,threads,spheres,steps,dt_s,wall_s,
# ns_per_sphere_step (commit gets "-dirty" when tracked files differ from it).
# after the tables it prints issue 13's targets against this run's figures, met or not (linear
# in N is read as: the cost per sphere-step at the largest size within 20 % of the smallest).
set -euo pipefail
cd "$(dirname "$0")/.."

spheres=10000
steps=2000
threads="1 2"
codes="talus yade lammps"
stages="box flow scaling"
scaling_steps=500
repeat=3
flow_time=0.2
flow_settle=0.05
build=build
do_build=1
do_install=1
resettle=0
append=1
jobs="$(nproc)"

usage() { sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; }
while [ $# -gt 0 ]; do
  case "$1" in
    --spheres) spheres="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --codes) codes="$2"; shift 2 ;;
    --stages) stages="$2"; shift 2 ;;
    --scaling-steps) scaling_steps="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --flow-time) flow_time="$2"; shift 2 ;;
    --flow-settle) flow_settle="$2"; shift 2 ;;
    --build-dir) build="$2"; shift 2 ;;
    --no-build) do_build=0; shift ;;
    --no-install) do_install=0; shift ;;
    --resettle) resettle=1; shift ;;
    --no-append) append=0; shift ;;
    --jobs) jobs="$2"; shift 2 ;;
    -h|--help) usage; exit 0 ;;
    *) echo "bench-workloads: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done

case "$repeat" in
  '' | *[!0-9]* | 0) echo "bench-workloads: --repeat $repeat: expected a whole number >= 1" >&2; exit 2 ;;
esac
has() { case " $1 " in *" $2 "*) return 0 ;; esac; return 1; }
note() { echo "bench-workloads: $*" >&2; }
max_threads=1
for t in $threads; do [ "$t" -gt "$max_threads" ] && max_threads="$t"; done

out="$build/bench"
logs="$out/logs"
mkdir -p "$logs"

# ---- build -------------------------------------------------------------------------------
if [ "$do_build" = 1 ]; then
  targets=(box_workload)
  has "$stages" flow && targets+=(talus)
  if [ ! -f "$build/CMakeCache.txt" ]; then
    tools/setup.sh
    cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release > "$logs/cmake.log" 2>&1 ||
      { cat "$logs/cmake.log"; exit 1; }
  fi
  note "building ${targets[*]} in $build"
  cmake --build "$build" --target "${targets[@]}" -j "$jobs" > "$logs/build.log" 2>&1 ||
    { tail -40 "$logs/build.log"; exit 1; }
fi
box_workload="$build/bench/box_workload"

# ---- the other codes: debian packages, installed when missing (as tools/setup.sh does) ----
ensure_package() {  # package, binary
  command -v "$2" > /dev/null 2>&1 && return 0
  if ! dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; then
    if [ "$do_install" = 0 ]; then
      note "$1 is not installed (--no-install): skipped"
      return 1
    fi
    note "installing $1"
    local sudo_cmd=""
    [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
    if ! { $sudo_cmd apt-get update -qq &&
           DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq \
             --no-install-recommends "$1"; } > "$logs/apt-$1.log" 2>&1; then
      note "could not install $1 (see $logs/apt-$1.log): skipped"
      return 1
    fi
  fi
  command -v "$2" > /dev/null 2>&1 || { note "$1 gives no $2 binary: skipped"; return 1; }
}
run_codes=""
for code in $codes; do
  case "$code" in
    talus) run_codes+=" talus" ;;
    yade) has "$stages" box && ensure_package yade yade && run_codes+=" yade" ;;
    lammps) has "$stages" box && ensure_package lammps lmp && run_codes+=" lammps" ;;
    *) note "unknown code $code: skipped" ;;
  esac
done

# ---- results: one row per run ------------------------------------------------------------
rows=()  # "workload code threads spheres steps dt_s wall_s ns ke"
add_row() {  # workload code threads spheres steps dt wall ns|"" ke|""
  local ns="${8:-}" ke="${9:-}"
  [ -n "$ns" ] || ns="$(awk -v w="$7" -v n="$4" -v s="$5" 'BEGIN{printf "%.2f", w * 1e9 / (n * s)}')"
  rows+=("$1 $2 $3 $4 $5 $6 $7 $ns ${ke:--}")
}
bench_field() {  # BENCH line, key
  sed -n 's/.*[ ]'"$2"'=\([^ ]*\).*/\1/p' <<< "$1"
}
add_bench_row() {  # workload code "BENCH ..." line that talus' box_workload and yade print
  add_row "$1" "$2" "$(bench_field "$3" threads)" "$(bench_field "$3" spheres)" \
    "$(bench_field "$3" steps)" "$(bench_field "$3" dt_s)" "$(bench_field "$3" wall_s)" "" \
    "$(bench_field "$3" ke_j)"
}

# ---- the settled box, once -----------------------------------------------------------------
settled="$out/box-settled-$spheres.txt"
ensure_settled() {
  if [ "$resettle" = 1 ] || [ ! -s "$settled" ]; then
    note "settling $spheres spheres (once; log $logs/settle-$spheres.log)"
    OMP_NUM_THREADS="$max_threads" "$box_workload" settle --spheres "$spheres" --out "$settled" \
      --threads "$max_threads" 2> "$logs/settle-$spheres.log" ||
      { tail -20 "$logs/settle-$spheres.log"; exit 1; }
    tail -2 "$logs/settle-$spheres.log" >&2
    resettle=0  # once per invocation, whichever stage asks first
  else
    note "reusing $settled (--resettle to settle again)"
  fi
}

# ---- stage box ---------------------------------------------------------------------------
if has "$stages" box; then
  ensure_settled
  read -r box_x box_y box_z < <(awk '/^# box /{print $3, $4, $5; exit}' "$settled")
  # the law's constants for lammps, from talus' own functions: dt, lmp_kn, ... (numbers only).
  law="$("$box_workload" law --in "$settled")"
  grep -qvE '^[a-z_]+=[-+0-9.e]+$' <<< "$law" && { note "unexpected law output: $law"; exit 1; }
  eval "$law"

  lmp_openmp=0
  if has "$run_codes" lammps; then
    # threads need the OPENMP package (its /omp styles); its "Installed packages" list says.
    lmp_help="$(lmp -h 2>/dev/null || true)"
    awk '/^Installed packages:/ {p = 1; next} p && /^List of/ {exit} p' <<< "$lmp_help" |
      grep -w OPENMP > /dev/null && lmp_openmp=1
  fi

  for rep in $(seq "$repeat"); do
  for t in $threads; do
    if has "$run_codes" talus; then
      log="$logs/box-talus-t$t.log"
      note "talus box, $t threads"
      if OMP_NUM_THREADS="$t" "$box_workload" time --in "$settled" --steps "$steps" \
           --threads "$t" > "$log" 2>&1; then
        line="$(grep '^BENCH ' "$log")"
        add_bench_row box talus "$line"
      else
        note "talus failed, see $log"
      fi
    fi
    if has "$run_codes" yade; then
      log="$logs/box-yade-t$t.log"
      note "yade box, $t threads"
      # -n: no gui, -x: exit when the script ends.
      if OMP_NUM_THREADS="$t" yade -j "$t" -n -x bench/box.yade.py "$settled" "$steps" \
           > "$log" 2>&1 && line="$(grep '^BENCH ' "$log")"; then
        add_bench_row box yade "$line"
      else
        note "yade failed, see $log"
      fi
    fi
    if has "$run_codes" lammps; then
      data="$out/box-$spheres.lammps-data"
      if [ ! -s "$data" ] || [ "$data" -ot "$settled" ]; then
        # atom_style sphere: id type diameter density x y z. the box is 2 cm larger than the
        # walls on every side (boundary f f f would drop a sphere that pokes out).
        awk -v rho="$(awk '/^# density /{print $3; exit}' "$settled")" \
            -v bx="$box_x" -v by="$box_y" -v bz="$box_z" -v margin=0.02 '
          /^#/ { next }
          NF == 4 { n++; line[n] = sprintf("%d 1 %.9e %s %s %s %s", n, 2 * $4, rho, $1, $2, $3) }
          END {
            print "LAMMPS data file: talus box workload"; print ""
            print n " atoms"; print "1 atom types"; print ""
            printf "%g %g xlo xhi\n%g %g ylo yhi\n%g %g zlo zhi\n\n", -margin, bx + margin,
              -margin, by + margin, -margin, bz + margin
            print "Atoms # sphere"; print ""
            for (i = 1; i <= n; i++) print line[i]
          }' "$settled" > "$data"
      fi
      lmp_vars=(-var data "$data" -var steps "$steps" -var dt "$dt"
                -var kn "$lmp_kn" -var kt "$lmp_kt" -var gamman "$lmp_gamman"
                -var kn_wall "$lmp_kn_wall" -var kt_wall "$lmp_kt_wall"
                -var gamman_wall "$lmp_gamman_wall" -var xmu "$friction"
                -var box_x "$box_x" -var box_y "$box_y" -var box_z "$box_z")
      log="$logs/box-lammps-t$t.log"
      if [ "$t" = 1 ]; then
        name=lammps; launch=(lmp)
      elif [ "$lmp_openmp" = 1 ]; then
        name=lammps; launch=(env OMP_NUM_THREADS="$t" lmp -sf omp -pk omp "$t")
      elif command -v mpirun > /dev/null 2>&1; then
        name=lammps-mpi
        launch=(mpirun -np "$t")
        if mpirun --version 2>&1 | grep "Open MPI" > /dev/null; then
          # open mpi refuses root without this, and more ranks than cores without the other.
          [ "$(id -u)" -eq 0 ] && launch+=(--allow-run-as-root)
          launch+=(--oversubscribe)
        fi
        launch+=(lmp)
      else
        name=""
        note "lammps: no OPENMP package and no mpirun: $t threads skipped"
      fi
      if [ -n "$name" ]; then
        note "$name box, $t threads"
        if OMP_NUM_THREADS=1 "${launch[@]}" -echo none -screen none -log "$log" -in bench/box.lammps \
             "${lmp_vars[@]}" > "$log.out" 2>&1 &&
           loop="$(grep '^Loop time of' "$log")"; then
          # "Loop time of W on P procs for S steps with N atoms"
          read -r w p s n < <(awk '{print $4, $6, $9, $12}' <<< "$loop")
          # thermo's last row: step atoms ke.
          ke="$(awk -v s="$steps" '$1 == s && NF == 3 {printf "%.4e", $3}' "$log")"
          [ "$name" = lammps-mpi ] || [ "$p" = 1 ] || note "lammps ran on $p procs"
          add_row box "$name" "$t" "$n" "$s" "$dt" "$w" "" "$ke"
        else
          note "$name failed, see $log and $log.out"
        fi
      fi
    fi
  done
  done
fi

# ---- stage scaling: talus on 1x1, 2x2, 4x4 copies of the settled box ------------------------
scaling=()  # "spheres ns rss_kb"
if has "$stages" scaling && has "$run_codes" talus; then
  ensure_settled
  for rep in $(seq "$repeat"); do
  for tiles in 1 2 4; do
    log="$logs/scaling-${tiles}x$tiles.log"
    note "talus box tiled ${tiles}x$tiles, 1 thread, $scaling_steps steps"
    if OMP_NUM_THREADS=1 "$box_workload" time --in "$settled" --steps "$scaling_steps" \
         --tiles "$tiles" --threads 1 > "$log" 2>&1; then
      line="$(grep '^BENCH ' "$log")"
      add_bench_row "box-tiled-${tiles}x$tiles" talus "$line"
      n="$(bench_field "$line" spheres)"
      ns="$(awk -v w="$(bench_field "$line" wall_s)" -v n="$n" -v s="$scaling_steps" \
              'BEGIN{printf "%.2f", w * 1e9 / (n * s)}')"
      scaling+=("$n $ns $(bench_field "$line" rss_kb)")
    else
      note "talus scaling ${tiles}x$tiles failed, see $log"
    fi
  done
  done
fi

# ---- stage flow: talus' own run of the paper's test, shortened ---------------------------
if has "$stages" flow && has "$run_codes" talus; then
  for rep in $(seq "$repeat"); do
  for t in $threads; do
    dir="$out/flow-t$t"
    log="$logs/flow-t$t.log"
    note "talus flow (L44-H15-a40, settling <= $flow_settle s, flow $flow_time s), $t threads"
    # --set takes every value after it: it comes last.
    if OMP_NUM_THREADS="$t" "$build/talus" run scenarios/L44-H15-a40.toml --out "$dir" \
         --threads "$t" --force --set run.flow_time="$flow_time" settling.max_time="$flow_settle" \
         > "$log" 2>&1 || [ -s "$dir/timing.json" ]; then
      # the report after the run may fail without a plotting python; the timing is written first.
      read -r ft fn fs fdt fw fns < <(python3 - "$dir" <<'EOF'
import json, sys
d = sys.argv[1]
run = json.load(open(d + "/run.json"))
tim = json.load(open(d + "/timing.json"))
wall = tim["wall_seconds"]["settling"] + tim["wall_seconds"]["flow"]
print(tim["threads"], run["spheres"], tim["steps"], run["dt_s"], wall, tim["ns_per_sphere_step"])
EOF
      ) && add_row flow-L44-H15-a40 talus "$ft" "$fn" "$fs" "$fdt" "$fw" \
             "$(awk -v x="$fns" 'BEGIN{printf "%.2f", x}')" ||
        note "talus flow: cannot read $dir/timing.json"
    else
      note "talus flow failed, see $log"
    fi
  done
  done
fi

# ---- medians: of each figure's repeats, the run of median wall time -------------------------
median_of() {  # key-field-count value-field; rows on stdin, one out per key, in first order
  awk -v keys="$1" -v f="$2" '
    { key = $1; for (i = 2; i <= keys; i++) key = key " " $i
      if (!(key in n)) order[++k] = key
      m = ++n[key]; row[key, m] = $0; value[key, m] = $f }
    END {
      for (o = 1; o <= k; o++) {
        key = order[o]; m = n[key]
        for (a = 1; a <= m; a++) idx[a] = a
        for (a = 2; a <= m; a++) {  # insertion sort of the repeats by value
          v = idx[a]; b = a - 1
          while (b >= 1 && value[key, idx[b]] + 0 > value[key, v] + 0) { idx[b + 1] = idx[b]; b-- }
          idx[b + 1] = v
        }
        print row[key, idx[int((m + 1) / 2)]]
      }
    }'
}
[ ${#rows[@]} -gt 0 ] && mapfile -t rows < <(printf '%s\n' "${rows[@]}" | median_of 3 7)
[ ${#scaling[@]} -gt 0 ] && mapfile -t scaling < <(printf '%s\n' "${scaling[@]}" | median_of 1 2)

# ---- table and csv -----------------------------------------------------------------------
if [ ${#rows[@]} -eq 0 ]; then
  note "no results"
  exit 1
fi
echo
printf "%-18s %-11s %7s %8s %6s %10s %14s %10s %11s\n" workload code threads spheres steps \
  "wall s" "ns/sphere-step" "vs talus 1" "end KE J"
for r in "${rows[@]}"; do
  read -r wl code th n s dt w ns ke <<< "$r"
  # ratio to talus on 1 thread, same workload: > 1 is slower than talus.
  base=""
  for q in "${rows[@]}"; do
    read -r qwl qcode qth _ _ _ _ qns _ <<< "$q"
    [ "$qwl" = "$wl" ] && [ "$qcode" = talus ] && [ "$qth" = 1 ] && base="$qns"
  done
  ratio="-"
  [ -n "$base" ] && ratio="$(awk -v a="$ns" -v b="$base" 'BEGIN{printf "%.2f", a / b}')"
  printf "%-18s %-11s %7s %8s %6s %10.3f %14s %10s %11s\n" "$wl" "$code" "$th" "$n" "$s" "$w" \
    "$ns" "$ratio" "$ke"
done
echo "(each row: the run of median wall time of $repeat)"
has "$stages" flow && echo "(flow: ns/sphere-step and wall s cover settling + flow of talus run)"
has "$stages" box && echo "(end KE: translational kinetic energy after the timed steps, a check that the codes agree)"
if [ ${#scaling[@]} -gt 0 ]; then
  echo
  echo "scaling, talus on 1 thread (box copied side by side; $scaling_steps steps each):"
  printf "%9s %14s %12s %16s %20s\n" spheres ns/sphere-step "vs smallest" "peak RSS KiB" \
    "RSS growth B/sphere"
  read -r n0 ns0 rss0 <<< "${scaling[0]}"
  for r in "${scaling[@]}"; do
    read -r n ns rss <<< "$r"
    growth="-"
    [ "$n" != "$n0" ] && growth="$(awk -v a="$rss" -v b="$rss0" -v n="$n" -v m="$n0" \
                                    'BEGIN{printf "%.0f", (a - b) * 1024 / (n - m)}')"
    printf "%9s %14s %12s %16s %20s\n" "$n" "$ns" \
      "$(awk -v a="$ns" -v b="$ns0" 'BEGIN{printf "%.2f", a / b}')" "$rss" "$growth"
  done
fi
echo "$(uname -n), $(nproc) cores; lammps-mpi: threads = mpi ranks"

# ---- the issue's targets against this run's figures ---------------------------------------
ns_of() {  # workload code threads -> ns, or empty
  for r in "${rows[@]}"; do
    read -r wl code th _ _ _ _ ns _ <<< "$r"
    if [ "$wl" = "$1" ] && [ "$code" = "$2" ] && [ "$th" = "$3" ]; then
      echo "$ns"
      return 0
    fi
  done
  return 0
}
target() {  # text measured-figure verdict-expression (awk, on x)
  [ -n "$2" ] || return 0
  printf "  %-56s %10s  %s\n" "$1" "$2" \
    "$(awk -v x="$2" "BEGIN{print ($3) ? \"met\" : \"not met\"}")"
}
echo
echo "targets of issue 13 (the full test from the last tools/run-paper-test.sh --threads 2;"
echo "with one core busy, 2 threads against 1: bench/under-load.sh):"
f1="$(ns_of flow-L44-H15-a40 talus 1)"; f2="$(ns_of flow-L44-H15-a40 talus 2)"
b1="$(ns_of box talus 1)"; l1="$(ns_of box lammps 1)"; y1="$(ns_of box yade 1)"
b2="$(ns_of box talus 2)"; l2="$(ns_of box lammps-mpi 2)"
ratio() {  # a / b, or empty when either is missing
  if [ -n "$1" ] && [ -n "$2" ]; then awk -v a="$1" -v b="$2" 'BEGIN{printf "%.2f", a / b}'; fi
  return 0
}
full=results/L44-H15-a40
if [ -f "$full/timing.json" ]; then
  # that run's own step and version: it may be older than this build.
  read -r full_threads full_s full_dt full_version < <(/usr/bin/python3 -c "import json, sys
t = json.load(open(sys.argv[1] + '/timing.json')); r = json.load(open(sys.argv[1] + '/run.json'))
print(t['threads'], round(t['wall_seconds']['total']), r['scenario']['run']['dt_factor'],
      r.get('talus_version', '?'))" "$full")
  if [ "$full_threads" = 2 ]; then
    target "full paper test, wall s on 2 threads (<= 180; stretch 120)" "$full_s" "x <= 180"
  else
    # tools/reproduce.sh paper makes this folder on 1 thread too: the target is for 2.
    printf "  %-56s %10s  (the target is for 2 threads: tools/run-paper-test.sh --threads 2)\n" \
      "full paper test, wall s on $full_threads threads" "$full_s"
  fi
  echo "    (that run: C_dt $full_dt, talus $full_version, written $(date -r "$full/timing.json" +%F))"
fi
target "box, LAMMPS / talus per sphere-step at one dt, 1 thread (>= 2)" "$(ratio "$l1" "$b1")" \
  "x >= 2"
target "box, LAMMPS / talus, 2 threads against 2 ranks (>= 2)" "$(ratio "$l2" "$b2")" "x >= 2"
target "flow, speed-up on 2 threads (>= 1.7)" "$(ratio "$f1" "$f2")" "x >= 1.7"
yade_ratio="$(ratio "$y1" "$b1")"
[ -z "$yade_ratio" ] || printf "  %-56s %10s  (no target)\n" "box, YADE / talus, 1 thread" "$yade_ratio"
if [ ${#scaling[@]} -gt 1 ]; then
  read -r n0 ns0 rss0 <<< "${scaling[0]}"
  read -r nl nsl rssl <<< "${scaling[${#scaling[@]}-1]}"
  target "scaling, cost per sphere-step at $nl / at $n0 (<= 1.2)" "$(ratio "$nsl" "$ns0")" "x <= 1.2"
  target "scaling, RSS growth, bytes per sphere (<= 1024)" \
    "$(awk -v a="$rssl" -v b="$rss0" -v n="$nl" -v m="$n0" 'BEGIN{printf "%.0f", (a - b) * 1024 / (n - m)}')" \
    "x <= 1024"
fi

if [ "$append" = 1 ]; then
  csv=bench/results.csv
  [ -s "$csv" ] ||
    echo "date,commit,machine,workload,code,threads,spheres,steps,dt_s,wall_s,ns_per_sphere_step" > "$csv"
  when="$(date -u +%Y-%m-%dT%H:%M:%SZ)"
  if commit="$(git rev-parse --short HEAD 2>/dev/null)"; then
    # read-only: diff-index compares without refreshing the index.
    git diff-index --quiet HEAD -- || commit="$commit-dirty"
  else
    commit=unknown
  fi
  # the family and model tell the vm's cpu generations apart (zen 3: 25/1, zen 4: 25/17,
  # zen 5: 26/2), which the model name alone ("AMD EPYC") does not.
  cpu="$(awk -F': ' '/^model name/{n=$2} /^cpu family/{f=$2} /^model\t/{m=$2}
    END{print n " fam " f " model " m}' /proc/cpuinfo)"
  machine="$(uname -n) $cpu"
  machine="${machine//,/ }"
  for r in "${rows[@]}"; do
    read -r wl code th n s dt w ns _ <<< "$r"
    echo "$when,$commit,$machine,$wl,$code,$th,$n,$s,$dt,$w,$ns" >> "$csv"
  done
  note "appended ${#rows[@]} rows to $csv"
fi
