#!/usr/bin/env bash
# the calibration over the paper's unstated parameters (docs/calibration.md):
#   tools/calibration-tables.sh [--run] [RESULTS]
#   --run   first make (or continue) the cases of scenarios/calibration-L44-H15-a40.toml in
#           RESULTS/calibration-L44-H15-a40, two at a time, one thread each (about 3 min a case
#           on one core of a 2-core machine; the sweep resumes where it was stopped).
#           without --run the tables are written from the cases finished so far.
# the spread in z is pooled over the grid's seeds: at 2 seeds a point, a point's own two runs
# that agree by chance give a z of hundreds (docs/calibration.md).
set -euo pipefail
cd "$(dirname "$0")/.."
run=0
if [ "${1:-}" = "--run" ]; then run=1; shift; fi
results=${1:-results}
export TALUS_PYTHON=${TALUS_PYTHON:-/usr/bin/python3}
talus=build/talus
[ -x "$talus" ] || tools/build.sh
folder="$results/calibration-L44-H15-a40"
calibrate=("$talus" calibrate scenarios/calibration-L44-H15-a40.toml --out "$folder"
           --targets data/paper-values.json --spread pooled --threads 1)
if [ "$run" = 1 ]; then
  "${calibrate[@]}" --jobs 2
else
  "${calibrate[@]}" --tables-only > /dev/null
fi
for figure in misfit metrics; do
  cp "$folder/figures/calibration-$figure.png" "docs/images/L44-H15-a40-calibration-$figure.png"
done
# beside the best: today's defaults, phi_grain 30 degrees (above every wall's angle, so "min"
# gives each wall its own, as "own" does), epsilon 0.3, body damping mass.
defaults="contact.restitution=0.3,contact.damping_mass='body',grain.friction_deg=30"
"$TALUS_PYTHON" tools/calibration_tables.py "$folder" --readme docs/calibration.md \
  --out "$folder/tables.md" --against "$defaults" --against-name "today's defaults"
echo "calibration-tables: docs/calibration.md written"
