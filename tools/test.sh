#!/usr/bin/env bash
# the tests with all their set-up: install what is missing, build, run every test.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
# the step's vector loops are still vector loops (a silently scalar law cost 25 % of a step).
tools/check-vectorised.sh
# plotting needs matplotlib: debian's interpreter has it (the default python3 here may not).
export TALUS_PYTHON="${TALUS_PYTHON:-/usr/bin/python3}"
# one test at a time: each uses all cores through openmp, and two at once would fight.
ctest --test-dir build --output-on-failure
# the fuzz targets of the scenario and checkpoint readers, 30 s each (tools/fuzz.sh).
tools/fuzz.sh 30
