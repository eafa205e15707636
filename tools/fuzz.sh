#!/usr/bin/env bash
# the fuzz targets (fuzz/) for a bounded time each: tools/fuzz.sh [SECONDS, default 30]
# builds them with clang into build-fuzz/, seeds the scenario reader with scenarios/ (and
# overrides) and the checkpoint reader with a small run's checkpoint, and runs each for
# SECONDS. a finding fails the script and is copied into tests/fuzz/regressions/<target>/,
# where the regression test replays it once it is fixed: commit it with the fix.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
tools/setup.sh
[ -x build/talus ] || tools/build.sh
CXX=clang++ cmake -S fuzz -B build-fuzz -DCMAKE_BUILD_TYPE=Debug > build-fuzz.log 2>&1 ||
  { cat build-fuzz.log; exit 1; }
cmake --build build-fuzz -j "$(nproc)" >> build-fuzz.log 2>&1 || { tail -50 build-fuzz.log; exit 1; }
rm -f build-fuzz.log

corpus=build-fuzz/corpus
rm -rf "$corpus"
mkdir -p "$corpus/scenario" "$corpus/checkpoint"
cp scenarios/*.toml "$corpus/scenario/"
{ echo "#set flume.slope_deg=35"; echo "#set run.flow_time=0.5"; cat scenarios/L44-H15-a40.toml; } \
  > "$corpus/scenario/with-overrides.toml"
# a checkpoint of 104 grains: a run stopped by a signal after its first one.
tiny=build-fuzz/tiny
rm -rf "$tiny"
mkdir -p "$tiny"
printf '[flume]\nlength = 0.06\n[sample]\nlength = 0.03\nheight = 0.04\n[settling]\nmax_time = 10\n[run]\nflow_time = 10\n' \
  > "$tiny/tiny.toml"
build/talus run "$tiny/tiny.toml" --out "$tiny/run" --threads 1 --checkpoint-every 0.001 \
  > "$tiny/log" 2>&1 &
pid=$!
for _ in $(seq 600); do [ -f "$tiny/run/checkpoint.bin" ] && break; sleep 0.1; done
kill -TERM "$pid" 2>/dev/null || true
wait "$pid" || true
[ -f "$tiny/run/checkpoint.bin" ] || { echo "fuzz: no seed checkpoint"; cat "$tiny/log"; exit 1; }
{ printf '\000'; cat "$tiny/run/checkpoint.bin"; } > "$corpus/checkpoint/file"
{ printf '\001'; tail -c +21 "$tiny/run/checkpoint.bin"; } > "$corpus/checkpoint/payload"

status=0
for target in scenario checkpoint; do
  findings=build-fuzz/findings/$target
  rm -rf "$findings"
  mkdir -p "$findings"
  echo "fuzz: $target for $seconds s"
  if ! build-fuzz/${target}_fuzz -max_total_time="$seconds" -max_len=80000 -timeout=10 \
         -rss_limit_mb=4096 -print_final_stats=1 -artifact_prefix="$findings/" \
         "$corpus/$target" > "build-fuzz/$target.log" 2>&1; then
    status=1
    mkdir -p "tests/fuzz/regressions/$target"
    cp "$findings"/* "tests/fuzz/regressions/$target/" 2>/dev/null || true
    tail -40 "build-fuzz/$target.log"
    echo "fuzz: $target found an input that breaks it: tests/fuzz/regressions/$target/"
  else
    grep -E "^stat::number_of_executed_units|^Done" "build-fuzz/$target.log" | tail -1
  fi
done
exit $status
