#!/usr/bin/env bash
# the loops the step's speed stands on are vectorised: each loop under a comment that holds
# "vectorised (checked)" must be reported by gcc as "loop vectorized" at its own line when its
# source is built as the release build builds it. a loop the compiler silently leaves scalar
# (as the law's loop was from ee1d0da to c34e10c: 25 % of a late step) fails here, not in a
# benchmark months later. every level vectorises them (2 doubles an instruction on the baseline,
# avx2 4, avx-512 8) since -fno-trapping-math (CMakeLists.txt). needs a configured build/
# (tools/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
flags_file=build/CMakeFiles/talus_engine.dir/flags.make
[ -f "$flags_file" ] || { echo "check-vectorised: no $flags_file: run tools/build.sh first" >&2; exit 2; }
includes=$(sed -n 's/^CXX_INCLUDES = //p' "$flags_file")
flags=$(sed -n 's/^CXX_FLAGS = //p' "$flags_file")
# each marked file and the translation unit that builds its loops (a header's: its user). the
# integrator's `omp simd` loops are not marked: gcc reports them at the line of the first
# inlined call's loop, not their own.
declare -A unit=([src/engine/contact_kernels.h]=src/engine/contacts.cpp
                 [src/engine/neighbours.cpp]=src/engine/neighbours.cpp)
failed=0 checked=0
for file in "${!unit[@]}"; do
  # the line of the first `for (` after each marker.
  lines=$(awk '/vectorised \(checked\)/ {want = 1; next} want && /^[ \t]*for \(/ {print NR; want = 0}' "$file")
  [ -n "$lines" ] || continue
  # shellcheck disable=SC2086
  report=$(g++ $includes $flags -fopt-info-vec-optimized -c "${unit[$file]}" -o /dev/null 2>&1)
  for line in $lines; do
    checked=$((checked + 1))
    if grep -qE "(^|/)${file}:${line}:[0-9]+: optimized: loop vectorized" <<<"$report"; then
      echo "vectorised: $file:$line"
    else
      echo "NOT vectorised: $file:$line ($(sed -n "${line}p" "$file" | sed 's/^ *//'))" >&2
      failed=1
    fi
  done
done
[ "$checked" -gt 0 ] || { echo "check-vectorised: no marked loop found" >&2; exit 2; }
exit $failed
