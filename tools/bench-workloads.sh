#!/usr/bin/env bash
# the speed targets with today's figures: the settled box against lammps (and yade) on 1 and 2
# threads, and the full paper test on 1 and 2 threads (about 9 min on the 2-core vm), then issue
# 36's targets, met or not. run it on an otherwise idle machine: every figure is a wall time.
#   tools/bench-workloads.sh                   # box + full test, once each thread count
#   tools/bench-workloads.sh --full-runs 5     # "steadily": the speed-up on every run of five
# other options go to bench/workloads.py (--help there); its rows go to bench/results.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
export TALUS_PYTHON="${TALUS_PYTHON:-/usr/bin/python3}"
exec /usr/bin/python3 bench/workloads.py --no-build --stages "box full" "$@"
