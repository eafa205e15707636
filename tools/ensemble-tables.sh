#!/usr/bin/env bash
# the ensemble of L44-H15-a40 in docs/paper-comparison.md, end to end:
#   tools/ensemble-tables.sh [--run] [RESULTS]
#   --run   first make (or continue) the 8-seed ensemble in RESULTS/L44-H15-a40-ensemble (default
#           results/): two cases at a time, one thread each, about 12 min a pair on this 2-core
#           machine. without --run the tables are written from what the folder holds.
# then copies its figure to docs/images and writes the tables into docs/paper-comparison.md.
set -euo pipefail
cd "$(dirname "$0")/.."
run=0
if [ "${1:-}" = "--run" ]; then run=1; shift; fi
results=${1:-results}
export TALUS_PYTHON=${TALUS_PYTHON:-/usr/bin/python3}
talus=build/talus
[ -x "$talus" ] || tools/build.sh
folder="$results/L44-H15-a40-ensemble"
ensemble=("$talus" ensemble scenarios/L44-H15-a40.toml --seeds 8 --out "$folder" --jobs 2
          --threads 1)
if [ "$run" = 1 ]; then "${ensemble[@]}"; fi
if [ -f "$folder/sweep.json" ]; then
  # every case analysed by this build (a case finished by an older one lacks what it added),
  # then the tables again: the finished cases are skipped.
  for case in $(find "$folder/cases" -name summary.json | sort); do
    "$talus" report "$(dirname "$case")" >/dev/null
  done
  "${ensemble[@]}" >/dev/null
fi
if [ -f "$folder/figures/ensemble.png" ]; then
  cp "$folder/figures/ensemble.png" docs/images/L44-H15-a40-ensemble.png
fi
"$TALUS_PYTHON" tools/ensemble_tables.py "$folder" --readme docs/paper-comparison.md \
  --out "$folder/tables.md"
echo "ensemble-tables: docs/paper-comparison.md and $folder/tables.md written"
