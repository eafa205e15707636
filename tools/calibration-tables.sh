#!/usr/bin/env bash
# the seeded calibration of epsilon in docs/paper-comparison.md:
#   tools/calibration-tables.sh [--run] [RESULTS]
#   --run   first make (or continue) the sweeps in RESULTS/calibration-seeds (body damping mass,
#           epsilon 0.1 ... 0.9) and RESULTS/calibration-seeds-member (0.3), 3 seeds a value,
#           1.8 s of flow: two cases at a time, one thread each, about 3 min a pair on this
#           2-core machine at the default step (32 min for both sweeps at 7dae5f9; 2.5 h at
#           c_dt 0.1).
#           without --run the table is written from what the folders hold.
set -euo pipefail
cd "$(dirname "$0")/.."
run=0
if [ "${1:-}" = "--run" ]; then run=1; shift; fi
results=${1:-results}
export TALUS_PYTHON=${TALUS_PYTHON:-/usr/bin/python3}
talus=build/talus
[ -x "$talus" ] || tools/build.sh
# at the build's default step (c_dt 0.3, the stepped dashpot since 503fe23); a folder made at
# another step is refused by `talus calibrate` as another plan (--force or a new folder).
common=(--target flow_state.pooled.thickness_m=0.039 --seeds 3 --jobs 2 --threads 1
        --set run.flow_time=1.8 --set settling.max_time=0.5)
body=("$talus" calibrate scenarios/L44-H15-a40.toml --param contact.restitution
      --values 0.1,0.3,0.5,0.7,0.9 --out "$results/calibration-seeds" "${common[@]}")
member=("$talus" calibrate scenarios/L44-H15-a40.toml --param contact.restitution --values 0.3
        --out "$results/calibration-seeds-member" --set contact.damping_mass=member "${common[@]}")
if [ "$run" = 1 ]; then
  "${body[@]}"
  "${member[@]}"
fi
# the tables and figures again by this build: the finished cases are skipped.
if [ -f "$results/calibration-seeds/sweep.json" ]; then "${body[@]}" > /dev/null; fi
if [ -f "$results/calibration-seeds-member/sweep.json" ]; then "${member[@]}" > /dev/null; fi
if [ -f "$results/calibration-seeds/calibration.png" ]; then
  cp "$results/calibration-seeds/calibration.png" docs/images/L44-H15-a40-calibration-seeds.png
fi
"$TALUS_PYTHON" tools/calibration_tables.py "$results/calibration-seeds" \
  --member "$results/calibration-seeds-member" --readme docs/paper-comparison.md \
  --out "$results/calibration-seeds/tables.md"
echo "calibration-tables: docs/paper-comparison.md written"
