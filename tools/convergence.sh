#!/usr/bin/env bash
# the time-step convergence study (docs/convergence.md):
#   tools/convergence.sh [--run] [--seeds N] [--seeds-only] [RESULTS]
#   --run         first make the runs RESULTS (default results/convergence) lacks, one core
#                 each, two at a time (TALUS_LANES); about 2 h on the 2-core machine.
#   --seeds N     seeds 1..N at 0.1 and at the candidate 0.3 (default 3); 0.2 and 0.4 keep 3.
#   --seeds-only  no one-packing series (its block of the doc is left as it stands).
# L44-H15-a40 (eq. 6 weight, 2.5 s of flow as the paper tables' L44-H20-a40: the residual is
# the mean over 2.0-2.5 s) at run.dt_factor 0.05 ... 0.4, all from one settled packing (seed
# 1's), against the spread of the seeds at 0.1; the same seeds at 0.3, the first 3 at 0.2 and
# 0.4; all with the stepped dashpot; then the tables and the figures.
set -euo pipefail
cd "$(dirname "$0")/.."
run=0
seeds=3
packing_series=1
while [ $# -gt 0 ]; do
  case $1 in
  --run) run=1 ;;
  --seeds)
    [[ ${2:-} =~ ^[1-9][0-9]*$ ]] || {
      echo "convergence: --seeds takes a count, not '${2:-}'" >&2
      exit 2
    }
    seeds=$2
    shift ;;
  --seeds-only) packing_series=0 ;;
  -*) echo "convergence: unknown option '$1'" >&2; exit 2 ;;
  *) break ;;
  esac
  shift
done
results=${1:-results/convergence}
export TALUS_PYTHON=${TALUS_PYTHON:-/usr/bin/python3}
talus=build/talus
[ -x "$talus" ] || tools/build.sh
common=(run scenarios/L44-H15-a40.toml --threads 1 --force --set sample.mass_basis=eq6
  --set run.flow_time=2.5 --set contact.dashpot=stepped)
factors=(0.05 0.1 0.2 0.3 0.4)
lanes=${TALUS_LANES:-2}
# each finished run's summary.json, run.json and timing.json are kept in data/convergence (the
# record the doc's tables are made from, a few kB a run): a run there counts as made.
record=data/convergence
made() { [ -f "$1/summary.json" ] && grep -q '"dashpot": *"stepped"' "$1/run.json"; }
make_run() {  # folder, then the talus arguments (in the background)
  local folder=$1
  shift
  if made "$folder" || made "$record/$(basename "$folder")"; then return; fi
  if [ "$run" = 0 ]; then echo "convergence: $folder missing (make it with --run)"; return; fi
  while [ "$(jobs -rp | wc -l)" -ge "$lanes" ]; do wait -n || true; done
  "$talus" "${common[@]}" --out "$folder" "$@" >"$folder.log" 2>&1 &
}
mkdir -p "$results"
# seed by seed, the step before the study (0.1) and the one it chose (0.3, the default since
# 503fe23) side by side: a study stopped early keeps balanced groups (a rerun skips the
# finished runs). every run names its step, so that no default moves a folder's meaning.
for seed in $(seq 1 "$seeds"); do
  make_run "$results/seed-$seed" --set run.seed="$seed" --set run.dt_factor=0.1
  make_run "$results/dt-0.3-seed-$seed" --set run.seed="$seed" --set run.dt_factor=0.3
done
if [ "$packing_series" = 1 ]; then
  packing="$results/seed-1/settled_grains.csv"
  # the packing is written when seed 1's settling ends, minutes before its flow does.
  while [ "$run" = 1 ] && [ ! -f "$packing" ]; do
    [ "$(jobs -rp | wc -l)" -gt 0 ] || {
      echo "convergence: no $packing (seed 1's run in $results makes it)" >&2
      exit 1
    }
    sleep 10
  done
  for f in "${factors[@]}"; do
    make_run "$results/dt-$f" --set sample.packing="$packing" --set run.dt_factor="$f"
  done
  # the first three seeds at the other factors.
  for f in 0.2 0.4; do
    for seed in 1 2 3; do
      make_run "$results/dt-$f-seed-$seed" --set run.seed="$seed" --set run.dt_factor="$f"
    done
  done
fi
wait
for folder in "$results"/*/; do
  folder=${folder%/}
  made "$folder" || continue
  mkdir -p "$record/$(basename "$folder")"
  cp "$folder"/{summary,run,timing}.json "$record/$(basename "$folder")/"
done
"$TALUS_PYTHON" tools/convergence_tables.py "$record" "$results" --doc docs/convergence.md \
  --figure docs/images/convergence.png --seeds-figure docs/images/convergence-seeds.png
echo "convergence: docs/convergence.md and its figures written"
