#!/usr/bin/env bash
# the project's generated documents, end to end:
#   tools/reproduce.sh TARGET [--run] [--full] [--seeds-only] [RESULTS]
#   paper         the paper's three tests and spheres against clumps (docs/paper-comparison.md)
#   calibration   the grid over the paper's unstated parameters (docs/calibration.md)
#   ensemble      the 8 seeds of L44-H15-a40 (docs/paper-comparison.md)
#   campaign      the campaign's reduced corner, --full the whole (docs/paper-comparison.md)
#   verification  talus against yade (docs/verification.md: tools/verification.sh, its flags)
#   convergence   the time-step study (docs/convergence.md), --seeds-only without its one-packing
#                 series
#   structures    L44-H15-a40 against a rigid plate and a wire net in front of the end wall, and
#                 the net's mass scaling (docs/structures.md)
# --run first makes (or continues) the runs that RESULTS (default results/) lacks, one core each,
# two at a time; without it the tables are written from what is there. whether a run is made
# again is talus' own decision (`talus run --reuse`, a sweep's own check), never the script's.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:-}
[ $# -gt 0 ] && shift
case "$target" in
  verification) exec tools/verification.sh "$@" ;;
  paper | calibration | ensemble | campaign | convergence | structures) ;;
  *)
    echo "usage: tools/reproduce.sh {paper|calibration|ensemble|campaign|verification|convergence|structures} [--run] [--full] [--seeds-only] [RESULTS]" >&2
    exit 2
    ;;
esac
run=0 full=0 seeds_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --run) run=1 ;;
    --full) full=1 ;;
    --seeds-only) seeds_only=1 ;;
    *) break ;;
  esac
  shift
done
results=${1:-results}
export TALUS_PYTHON=${TALUS_PYTHON:-/usr/bin/python3}
talus=build/talus
[ -x "$talus" ] || tools/build.sh
mkdir -p "$results"

paper() {
  # every paper table reads the sample as the paper states it (eq. 6: the grains weigh V_t
  # gamma_t); the scenarios' default, "grading", weighs 1.11 x that.
  local common=(--threads 1 --reuse --set sample.mass_basis=eq6)
  local lanes=${TALUS_LANES:-2}
  make_run() {  # folder, then the scenario and its flags
    local folder=$1
    shift
    if [ "$run" = 0 ]; then
      [ -f "$folder/summary.json" ] || echo "reproduce: $folder missing (make it with --run)"
      return
    fi
    while [ "$(jobs -rp | wc -l)" -ge "$lanes" ]; do wait -n || true; done
    "$talus" run "$@" --out "$folder" "${common[@]}" >"$folder.log" 2>&1 &
  }
  make_run "$results/L44-H15-a40" scenarios/L44-H15-a40.toml
  make_run "$results/L34-H15-a45" scenarios/L34-H15-a45.toml
  # the force is steady after 1.5 s of flow on L44-H15-a40 (smoothed F_total 643.9 N/m over
  # 1.5-2.0 s, 642.8 over 3.5-4.0 s): 2.5 s of flow leave a 1 s plateau for the residual.
  make_run "$results/L44-H20-a40" scenarios/L44-H20-a40.toml --set run.flow_time=2.5
  make_run "$results/L44-H15-a40-spheres" scenarios/L44-H15-a40.toml --set grain.shape=sphere
  wait
  # a run made before the scenario carried report.smoothing_lambda gets the paper scenarios'
  # value on the command line, so that every table smooths alike.
  local lambda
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
  local main="$results/L44-H15-a40"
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
  echo "reproduce: docs/paper-comparison.md and $results/paper-tables.md written"
}

calibration() {
  # the spread in z is pooled over the grid's seeds: at 2 seeds a point, a point's own two
  # runs that agree by chance give a z of hundreds (docs/calibration.md).
  local folder="$results/calibration-L44-H15-a40"
  local calibrate=("$talus" calibrate scenarios/calibration-L44-H15-a40.toml --out "$folder"
                   --targets data/paper-values.json --spread pooled --threads 1)
  if [ "$run" = 1 ]; then
    "${calibrate[@]}" --jobs 2
  else
    "${calibrate[@]}" --tables-only >/dev/null
  fi
  for figure in misfit metrics; do
    cp "$folder/figures/calibration-$figure.png" "docs/images/L44-H15-a40-calibration-$figure.png"
  done
  # beside the best: today's defaults, phi_grain 30 degrees (above every wall's angle, so
  # "min" gives each wall its own, as "own" does), epsilon 0.3, body damping mass.
  local defaults="contact.restitution=0.3,contact.damping_mass='body',grain.friction_deg=30"
  "$TALUS_PYTHON" tools/calibration_tables.py "$folder" --readme docs/calibration.md \
    --out "$folder/tables.md" --against "$defaults" --against-name "today's defaults"
  # the second pass: phi_grain a degree apart around the grid's best, 4 seeds a point, beside
  # the grid's best point (phi_grain 22 degrees).
  local fine="$results/calibration-L44-H15-a40-fine"
  local refine=("$talus" calibrate scenarios/calibration-L44-H15-a40-fine.toml --out "$fine"
                --targets data/paper-values.json --spread pooled --threads 1)
  if [ "$run" = 1 ]; then "${refine[@]}" --jobs 2; fi
  if [ -f "$fine/sweep.json" ]; then
    "${refine[@]}" --tables-only >/dev/null
    "$TALUS_PYTHON" tools/calibration_tables.py "$fine" --readme docs/calibration.md \
      --block calibration-fine --against "grain.friction_deg=22" --against-name "the grid's best"
  fi
  # the best point so far against the defaults on the two tests the calibration did not see.
  local test
  for test in L34-H15-a45 L44-H20-a40; do
    local check="$results/validation-$test"
    local validate=("$talus" calibrate "scenarios/validation-$test.toml" --out "$check"
                    --targets data/paper-values.json --spread pooled --threads 1)
    if [ "$run" = 1 ]; then "${validate[@]}" --jobs 2; fi
    [ -f "$check/sweep.json" ] || continue
    "${validate[@]}" --tables-only >/dev/null
    "$TALUS_PYTHON" tools/calibration_tables.py "$check" --readme docs/calibration.md \
      --block "validation-$test" --against "grain.friction_deg=30" --against-name "today's defaults"
  done
  echo "reproduce: docs/calibration.md written"
}

ensemble() {
  local folder="$results/L44-H15-a40-ensemble"
  local make=("$talus" ensemble scenarios/L44-H15-a40.toml --seeds 8 --out "$folder" --jobs 2
              --threads 1)
  if [ "$run" = 1 ]; then "${make[@]}"; fi
  if [ -f "$folder/sweep.json" ]; then
    # every case analysed by this build (a case finished by an older one lacks what it
    # added), then the tables again: the finished cases are skipped.
    for case in $(find "$folder/cases" -name summary.json | sort); do
      "$talus" report "$(dirname "$case")" >/dev/null
    done
    "${make[@]}" >/dev/null
  fi
  if [ -f "$folder/figures/ensemble.png" ]; then
    cp "$folder/figures/ensemble.png" docs/images/L44-H15-a40-ensemble.png
  fi
  "$TALUS_PYTHON" tools/ensemble_tables.py "$folder" --readme docs/paper-comparison.md \
    --out "$folder/tables.md"
  echo "reproduce: docs/paper-comparison.md and $folder/tables.md written"
}

campaign() {
  # the whole campaign (112 points) is days on a 2-core machine, hours on a cluster under
  # mpirun; the reduced corner is 8 points of 2 s of flow.
  local sweep=campaign-reduced
  [ "$full" = 1 ] && sweep=campaign
  local folder="$results/$sweep"
  if [ "$run" = 1 ]; then
    "$talus" sweep "scenarios/$sweep.toml" --out "$folder" --jobs 2 --threads 1
  fi
  "$TALUS_PYTHON" tools/campaign_tables.py "$folder" --readme docs/paper-comparison.md \
    --out "$folder/tables.md" --figure docs/images/campaign-design-coefficients.png
  echo "reproduce: docs/paper-comparison.md and $folder/tables.md written"
}

convergence() {
  # the time-step study: its seeds (scenarios/convergence-seeds.toml), then seed 1's packing at
  # 0.1 flowing at each step (scenarios/convergence-packing.toml). each sweep's tables and every
  # finished case's summary, run and timing json are kept in data/convergence/<sweep> (the
  # record the doc is made from, a few kB a case); a case kept there is put back into RESULTS
  # before its sweep, which counts it as finished: a study split over machines or sessions adds
  # seeds to the ones before.
  local record=data/convergence sweep kept dest copy
  for sweep in seeds packing; do
    local folder="$results/convergence-$sweep"
    local flags=(--out "$folder" --jobs 2 --threads 1)
    if [ "$sweep" = packing ]; then
      [ "$seeds_only" = 0 ] || break
      # the sweep file names the packing under results/; another RESULTS names its own.
      local packing="$results/convergence-seeds/cases/run.dt_factor=0.1/seed1/settled_grains.csv"
      [ "$results" = results ] || flags+=(--set "sample.packing=$packing")
      if [ "$run" = 1 ] && [ ! -f "$packing" ]; then
        echo "reproduce: no $packing (seed 1 made in $results/convergence-seeds makes it): the" \
          "one-packing series is not run"
        break
      fi
    fi
    if [ "$run" = 1 ]; then
      for kept in "$record/$sweep"/cases/*/seed*/; do
        [ -f "$kept/summary.json" ] || continue
        dest="$folder/${kept#"$record/$sweep/"}"
        [ -e "$dest" ] || { mkdir -p "$dest" && cp "$kept"/*.json "$dest"; }
      done
      "$talus" sweep "scenarios/convergence-$sweep.toml" "${flags[@]}"
    fi
    [ -f "$folder/ensemble.json" ] || continue
    mkdir -p "$record/$sweep"
    cp "$folder/ensemble.json" "$record/$sweep/"
    for kept in "$folder"/cases/*/seed*/; do
      [ -f "$kept/summary.json" ] || continue
      copy="$record/$sweep/${kept#"$folder/"}"
      mkdir -p "$copy"
      cp "$kept"/{summary,run,timing}.json "$copy"
    done
  done
  "$TALUS_PYTHON" tools/convergence_tables.py "$record/seeds" --packing "$record/packing" \
    --doc docs/convergence.md --figure docs/images/convergence.png \
    --seeds-figure docs/images/convergence-seeds.png
  echo "reproduce: docs/convergence.md and its figures written"
}

structures() {
  # the rigid end wall is the calibrated 8-seed ensemble kept in data/; the plate and the net
  # stand where the other stops the flow, 20 cm upstream of the wall, 20 cm high; 4 seeds each.
  local plate="$results/L44-H15-a40-plate-ensemble" net="$results/L44-H15-a40-net-ensemble"
  local every=(--seeds 4 --jobs 2 --threads 1)
  local make_plate=("$talus" ensemble scenarios/L44-H15-a40.toml --out "$plate" "${every[@]}"
                    --set "flume.barriers.x=[1.99]" --set "flume.barriers.height=[0.2]")
  local make_net=("$talus" ensemble scenarios/L44-H15-a40-net.toml --out "$net" "${every[@]}")
  # the same net of 2 mm wire (4 times as strong and as stiff, 4 times the mass), 2 seeds.
  local strong="$results/L44-H15-a40-net2mm-ensemble"
  local make_strong=("$talus" ensemble scenarios/L44-H15-a40-net.toml --out "$strong" --seeds 2
                     --jobs 2 --threads 1 --set "flume.nets[0].wire_diameter=0.002"
                     --set "flume.nets[0].border_diameter=0.004")
  # the net's mass scaling on a small sample: its nodes at 10, 30 (the scenario's) and 100 times
  # the wire lumped at them.
  local small=(--set sample.length=0.14 --set sample.height=0.05 --set run.flow_time=1.5)
  local scales=(10 30 100) scale flags=()
  if [ "$run" = 1 ]; then
    "${make_plate[@]}"
    "${make_net[@]}"
    "${make_strong[@]}"
    for scale in "${scales[@]}"; do
      "$talus" ensemble scenarios/L44-H15-a40-net.toml --out "$results/net-mass-scale-$scale" \
        --seeds 3 --jobs 2 --threads 1 "${small[@]}" --set "flume.nets[0].node_mass_scale=$scale"
    done
  fi
  # every case analysed by this build (a case finished by an older one lacks what it added).
  local folder case
  for folder in "$plate" "$net" "$strong" "$results"/net-mass-scale-*; do
    [ -d "$folder/cases" ] || continue
    for case in $(find "$folder/cases" -name summary.json | sort); do
      "$talus" report "$(dirname "$case")" >/dev/null
    done
  done
  for scale in "${scales[@]}"; do
    if [ -d "$results/net-mass-scale-$scale" ]; then
      flags+=(--scale "$scale=$results/net-mass-scale-$scale")
    fi
  done
  "$TALUS_PYTHON" tools/structures_tables.py --wall data/ensemble-L44-H15-a40-calibrated \
    --plate "$plate" --net "$net" --strong-net "$strong" "${flags[@]}" --doc docs/structures.md \
    --open-wall "$results/L44-H15-a40-ensemble" --figure docs/images/L44-H15-a40-structures.png \
    --out "$results/structures-tables.md"
  local first="$net/cases/seed1/figures/net.png"
  if [ -f "$first" ]; then cp "$first" docs/images/L44-H15-a40-net.png; fi
  echo "reproduce: docs/structures.md and $results/structures-tables.md written"
}

"$target"
