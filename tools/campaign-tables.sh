#!/usr/bin/env bash
# the campaign table and figure of docs/paper-comparison.md:
#   tools/campaign-tables.sh [--run] [--full] [RESULTS]
#   --run    first make (or continue) the sweep: two cases at a time, one thread each.
#   --full   the whole campaign (scenarios/campaign.toml, 112 points: days on this 2-core
#            machine, hours on a cluster under mpirun); default the reduced corner
#            (scenarios/campaign-reduced.toml, 8 points, 2 s of flow).
set -euo pipefail
cd "$(dirname "$0")/.."
run=0 sweep=campaign-reduced
while [ $# -gt 0 ]; do
  case "$1" in
    --run) run=1 ;;
    --full) sweep=campaign ;;
    *) break ;;
  esac
  shift
done
results=${1:-results}
export TALUS_PYTHON=${TALUS_PYTHON:-/usr/bin/python3}
talus=build/talus
[ -x "$talus" ] || tools/build.sh
folder="$results/$sweep"
if [ "$run" = 1 ]; then
  "$talus" sweep "scenarios/$sweep.toml" --out "$folder" --jobs 2 --threads 1
fi
"$TALUS_PYTHON" tools/campaign_tables.py "$folder" --readme docs/paper-comparison.md \
  --out "$folder/tables.md" --figure docs/images/campaign-design-coefficients.png
echo "campaign-tables: docs/paper-comparison.md and $folder/tables.md written"
