#!/usr/bin/env bash
# the main job: set up, build, and run the paper's calibration test L44-H15-a40 at full scale
# into results/L44-H15-a40 (a rerun replaces its own earlier results). extra arguments go to
# `talus run`, e.g. --threads 1.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
# plotting needs matplotlib: debian's interpreter has it (the default python3 here may not).
export TALUS_PYTHON="${TALUS_PYTHON:-/usr/bin/python3}"
# the sample weighed as the paper states it (eq. 6), as the paper tables are (docs/paper-comparison.md).
exec build/talus run scenarios/L44-H15-a40.toml --out results/L44-H15-a40 --force \
  --set sample.mass_basis=eq6 "$@"
