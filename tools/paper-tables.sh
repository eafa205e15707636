#!/usr/bin/env bash
# the comparison with the paper in docs/paper-comparison.md, end to end:
#   tools/paper-tables.sh [--run] [RESULTS]
#   --run   first make every run that RESULTS (default results/) lacks; one core each, two at
#           a time (TALUS_LANES), about 10 min per full test on the 2-core machine (the commands
#           below are the record of how each folder was made; each run's log is FOLDER.log).
# then reports every run with its scenario's smoothing, overlays spheres on clumps (the
# paper's figure 2) and writes the tables into docs/paper-comparison.md and RESULTS/paper-tables.md.
set -euo pipefail
cd "$(dirname "$0")/.."
run=0
if [ "${1:-}" = "--run" ]; then run=1; shift; fi
results=${1:-results}
export TALUS_PYTHON=${TALUS_PYTHON:-/usr/bin/python3}
talus=build/talus
[ -x "$talus" ] || tools/build.sh

# every paper table reads the sample as the paper states it (eq. 6: the grains weigh V_t gamma_t,
# sample.mass_basis = "eq6"); the scenarios' default, "grading", weighs 1.11 x that.
paper=(--threads 1 --force --set sample.mass_basis=eq6)
lanes=${TALUS_LANES:-2}  # runs at once, one core each
# the defaults the runs are made at, as this build states them (`talus keys`).
default_of() { "$talus" keys | sed -n "s/^$1 = \"*\([^\" ]*\)\"* *#.*/\1/p" | head -1; }
dashpot=$(default_of dashpot)
dt_factor=$(default_of dt_factor)
make_run() {  # folder, then the talus command that makes it (in the background)
  local folder=$1
  shift
  # a folder is reused only when made with this weight and this build's time step and dashpot
  # (a run before the step's study, at c_dt 0.1 with the continuous dashpot, is made again).
  if [ -f "$folder/summary.json" ] && grep -q '"mass_basis": *"eq6"' "$folder/run.json" &&
    grep -q "\"dashpot\": *\"$dashpot\"" "$folder/run.json" &&
    grep -q "\"dt_factor\": *$dt_factor\b" "$folder/run.json"; then
    return
  fi
  if [ "$run" = 0 ]; then echo "paper-tables: $folder missing (make it with --run)"; return; fi
  while [ "$(jobs -rp | wc -l)" -ge "$lanes" ]; do wait -n || true; done
  "$talus" "$@" >"$folder.log" 2>&1 &
}
mkdir -p "$results"
make_run "$results/L44-H15-a40" run scenarios/L44-H15-a40.toml --out "$results/L44-H15-a40" \
  "${paper[@]}"
make_run "$results/L34-H15-a45" run scenarios/L34-H15-a45.toml --out "$results/L34-H15-a45" \
  "${paper[@]}"
# the force is steady after 1.5 s of flow on L44-H15-a40 (smoothed F_total 643.9 N/m over
# 1.5-2.0 s, 642.8 over 3.5-4.0 s): 2.5 s of flow leave a 1 s plateau for the residual.
make_run "$results/L44-H20-a40" run scenarios/L44-H20-a40.toml --out "$results/L44-H20-a40" \
  "${paper[@]}" --set run.flow_time=2.5
make_run "$results/L44-H15-a40-spheres" run scenarios/L44-H15-a40.toml \
  --out "$results/L44-H15-a40-spheres" "${paper[@]}" --set grain.shape=sphere
wait
# the calibration of epsilon is tools/calibration-tables.sh (3 seeds a value): one seed a value
# cannot tell the values apart.

# a run made before the scenario carried report.smoothing_lambda gets the paper scenarios'
# value on the command line, so that every table smooths alike.
lambda=$(sed -n 's/^smoothing_lambda *= *\([0-9.e+-]*\).*/\1/p' scenarios/L44-H15-a40.toml)
report() {  # folder [talus report flags]
  local folder=$1
  shift
  [ -f "$folder/run.json" ] || return 0
  if grep -q '"smoothing_lambda"' "$folder/run.json"; then
    "$talus" report "$folder" "$@" >/dev/null
  else
    "$talus" report "$folder" --lambda "$lambda" "$@" >/dev/null
  fi
}
for test in L34-H15-a45 L44-H20-a40 L44-H15-a40-spheres; do report "$results/$test"; done
# the pictures of the readme and docs/paper-comparison.md: the calibration test alone, then
# spheres against clumps.
main="$results/L44-H15-a40"
report "$main"
if [ -f "$main/figures/segment_forces.png" ]; then
  cp "$main/figures/segment_forces.png" docs/images/L44-H15-a40-segment-forces.png
  cp "$main/figures/total_force_moment.png" docs/images/L44-H15-a40-total-force-moment.png
fi
if [ -f "$results/L44-H15-a40-spheres/run.json" ]; then
  report "$main" --compare "$results/L44-H15-a40-spheres"
  cp "$main/figures/energy_ratio.png" docs/images/L44-H15-a40-spheres-vs-clumps-energy.png
fi
"$TALUS_PYTHON" tools/paper_tables.py "$results" --readme docs/paper-comparison.md \
  --out "$results/paper-tables.md"
echo "paper-tables: docs/paper-comparison.md and $results/paper-tables.md written"
