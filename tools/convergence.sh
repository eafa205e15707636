#!/usr/bin/env bash
# the time-step convergence study (docs/convergence.md): tools/convergence.sh [--run] [RESULTS]
#   --run   first make the runs RESULTS (default results/convergence) lacks, one core each, two
#           at a time (TALUS_LANES); about 2 h on the 2-core machine.
# L44-H15-a40 (eq. 6 weight, 2.5 s of flow as the paper tables' L44-H20-a40: the residual is
# the mean over 2.0-2.5 s) at run.dt_factor 0.05 ... 0.4, all from one settled packing (seed
# 1's), against the spread of 3 seeds at 0.1; the same 3 seeds at 0.2, 0.3 and 0.4; all with
# the stepped dashpot; then the tables and the figure.
set -euo pipefail
cd "$(dirname "$0")/.."
run=0
if [ "${1:-}" = "--run" ]; then run=1; shift; fi
results=${1:-results/convergence}
export TALUS_PYTHON=${TALUS_PYTHON:-/usr/bin/python3}
talus=build/talus
[ -x "$talus" ] || tools/build.sh
common=(run scenarios/L44-H15-a40.toml --threads 1 --force --set sample.mass_basis=eq6
  --set run.flow_time=2.5 --set contact.dashpot=stepped)
factors=(0.05 0.1 0.2 0.3 0.4)
lanes=${TALUS_LANES:-2}
make_run() {  # folder, then the talus arguments (in the background)
  local folder=$1
  shift
  if [ -f "$folder/summary.json" ] && grep -q '"dashpot": *"stepped"' "$folder/run.json"; then
    return
  fi
  if [ "$run" = 0 ]; then echo "convergence: $folder missing (make it with --run)"; return; fi
  while [ "$(jobs -rp | wc -l)" -ge "$lanes" ]; do wait -n || true; done
  "$talus" "${common[@]}" --out "$folder" "$@" >"$folder.log" 2>&1 &
}
mkdir -p "$results"
make_run "$results/seed-1" --set run.seed=1
make_run "$results/seed-2" --set run.seed=2
packing="$results/seed-1/settled_grains.csv"
# the packing is written when seed 1's settling ends, minutes before its flow does.
while [ "$run" = 1 ] && [ ! -f "$packing" ]; do
  [ "$(jobs -rp | wc -l)" -gt 0 ] || { echo "convergence: no $packing" >&2; exit 1; }
  sleep 10
done
make_run "$results/dt-0.05" --set sample.packing="$packing" --set run.dt_factor=0.05
make_run "$results/seed-3" --set run.seed=3
for f in "${factors[@]:1}"; do
  make_run "$results/dt-$f" --set sample.packing="$packing" --set run.dt_factor="$f"
done
# the same three seeds, settled and flowing, at the larger factors: the means of the seeds set
# against the default's, where one packing's runs differ by the chaos of one realisation.
for f in 0.2 0.3 0.4; do
  for seed in 1 2 3; do
    make_run "$results/dt-$f-seed-$seed" --set run.seed="$seed" --set run.dt_factor="$f"
  done
done
wait
"$TALUS_PYTHON" tools/convergence_tables.py "$results" --doc docs/convergence.md \
  --figure docs/images/convergence.png
echo "convergence: docs/convergence.md and docs/images/convergence.png written"
