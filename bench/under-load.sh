#!/usr/bin/env bash
# runs beside other runs, on the 2-core machine: the paper's test cut short (settling 0.05 s,
# flow --flow-time s) run alone on 1 and on 2 threads, then twice at once with 2 threads each,
# then on 1 and on 2 threads beside a process that keeps one core busy. checks that every run
# wrote the bytes of the run alone, prints each wall time against its target and appends the
# rows to bench/results.csv (workloads under-load-*).
#   bench/under-load.sh [--flow-time S (0.1)] [--no-append]
# targets (issue "trust, second round"): two at once, neither over 2.5x its time alone; beside
# a busy core, 2 threads no slower than 1 thread beside it ("speed by design"; against 1 thread
# alone as well, the stricter reading).
set -euo pipefail
cd "$(dirname "$0")/.."
flow_time=0.1
append=1
while [ $# -gt 0 ]; do
  case "$1" in
    --flow-time) flow_time="$2"; shift 2 ;;
    --no-append) append=0; shift ;;
    *) echo "under-load: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x build/talus ] || tools/build.sh
work=build/under-load
rm -rf "$work"
mkdir -p "$work"
run() {  # name threads: one run into $work/name, its wall time (s) into $work/name.s
  local start end
  start=$(date +%s.%N)
  build/talus run scenarios/L44-H15-a40.toml --out "$work/$1" --threads "$2" --force \
    --set run.flow_time="$flow_time" settling.max_time=0.05 > "$work/$1.log" 2>&1
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f\n", b - a }' > "$work/$1.s"
}
same() {  # name: its records against the run alone's
  for f in wall_forces.csv energy.csv flow_window.csv run.json; do
    cmp -s "$work/$1/$f" "$work/alone-2/$f" || { echo "under-load: $1/$f differs from alone" >&2; return 1; }
  done
}
run alone-1 1
run alone-2 2
run twin-a 2 & a=$!
run twin-b 2 & b=$!
wait $a $b
# a busy core: a shell loop that never sleeps.
( while :; do :; done ) & spinner=$!
trap 'kill $spinner 2>/dev/null' EXIT
run busy-1 1
run busy-2 2
kill $spinner
for name in alone-1 twin-a twin-b busy-1 busy-2; do same "$name"; done
t() { cat "$work/$1.s"; }
printf '%-12s %8s %-14s %s\n' run "wall s" "x reference" target
row() {  # name reference target-ratio
  local s ratio verdict
  s=$(t "$1")
  ratio=$(awk -v s="$s" -v r="$(t "$2")" 'BEGIN { printf "%.2f", s / r }')
  verdict=$(awk -v x="$ratio" -v limit="$3" 'BEGIN { print (x <= limit ? "met" : "missed") }')
  printf '%-12s %8.1f %5.2f %-8s <= %s %s\n' "$1" "$s" "$ratio" "$2" "$3" "$verdict"
}
printf '%-12s %8.1f\n' alone-1 "$(t alone-1)" alone-2 "$(t alone-2)" busy-1 "$(t busy-1)"
row twin-a alone-2 2.5
row twin-b alone-2 2.5
row busy-2 busy-1 1.0
row busy-2 alone-1 1.0
echo "every run wrote the bytes of the run alone"
if [ "$append" = 1 ]; then
  commit=$(git rev-parse --short HEAD)$(git diff --quiet HEAD -- src app || echo -dirty)
  now=$(date -u +%Y-%m-%dT%H:%M:%SZ)
  machine="vm $(awk -F': ' '/^model name/{n=$2} /^cpu family/{f=$2} /^model\t/{m=$2}
    END{print n " fam " f " model " m}' /proc/cpuinfo)"
  for name in alone-1 alone-2 twin-a twin-b busy-1 busy-2; do
    case "$name" in *-1) threads=1 ;; *) threads=2 ;; esac
    spheres=$(grep -o '"spheres": [0-9]*' "$work/$name/run.json" | head -1 | awk '{print $2}')
    echo "$now,$commit,$machine,under-load-$name,talus,$threads,$spheres,,,$(t "$name")," \
      >> bench/results.csv
  done
fi
