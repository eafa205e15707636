#!/usr/bin/env bash
# docs/verification.md, talus against yade, end to end: tools/verification.sh [--run] [--install]
#   the contact-level cases (verification/contact_cases.cpp) run in talus and in yade (seconds);
#   yade's wire-net tensile check run by talus (verification/wire_net_tensile.cpp, ~30 s)
#              against yade's committed record (data/yade-wire-net), with its figure;
#   --run      also makes the flume tests that RESULTS lacks: the sweep of
#              scenarios/verification-yade.toml in talus (~25 core-min), talus again from each
#              case's settled sample (sample.packing: no springs, as yade starts; ~10 core-min),
#              then yade's run of each case from it (verification/yade/flume.py; ~90 core-min
#              for all eight on the 2-core machine, one core each, two at a time);
#   --install  installs yade (debian package) when it is missing; without it a missing yade
#              leaves its columns empty. the default tests never need yade.
#   --sweep NAME  the flume tests of scenarios/NAME.toml (default verification-yade) into
#              RESULTS/NAME and the doc's block NAME (verification-yade: flume-cases), e.g.
#              verification-yade-min, yade's friction rule at the calibrated grain angle.
# then reports every flume run, talus' and yade's alike (`talus report`, the final force over
# the last 0.2 s), and writes the tables into docs/verification.md.
set -euo pipefail
cd "$(dirname "$0")/.."
run=0 install=0 sweep=verification-yade
while [ $# -gt 0 ]; do
  case "$1" in
    --run) run=1 ;;
    --install) install=1 ;;
    --sweep) sweep=${2:?--sweep takes a name}; shift ;;
    *) echo "usage: tools/verification.sh [--run] [--install] [--sweep NAME]" >&2; exit 2 ;;
  esac
  shift
done
[ -f "scenarios/$sweep.toml" ] || { echo "verification: no scenarios/$sweep.toml" >&2; exit 2; }
block=$sweep
[ "$sweep" = verification-yade ] && block=flume-cases
export TALUS_PYTHON=${TALUS_PYTHON:-/usr/bin/python3}
export OMP_NUM_THREADS=1
[ -x build/talus ] && [ -x build/verification/contact_cases ] &&
  [ -x build/verification/wire_net_tensile ] || tools/build.sh
results=results
contacts=$results/verification-contacts
flume=$results/$sweep
mkdir -p "$contacts"

if ! command -v yade >/dev/null && [ "$install" = 1 ]; then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq --no-install-recommends yade
fi
have_yade=0
command -v yade >/dev/null && have_yade=1
[ "$have_yade" = 1 ] || echo "verification: no yade (tools/verification.sh --install): talus only"

build/verification/contact_cases --out "$contacts/talus.json"
yade_contacts=()
if [ "$have_yade" = 1 ]; then
  yade -n -x verification/yade/contact_cases.py "$contacts/talus.json" "$contacts/yade.json" \
    >"$contacts/yade.log" 2>&1 || { tail -20 "$contacts/yade.log"; exit 1; }
  yade_contacts=(--yade-contacts "$contacts/yade.json")
fi

# the wire net: yade's side is the record (verification/yade/wire_net_tensile.py made it).
wire_net=$results/verification-wire-net
build/verification/wire_net_tensile --data data/yade-wire-net --out "$wire_net"
"$TALUS_PYTHON" tools/wire_net_tables.py --talus "$wire_net" --yade data/yade-wire-net \
  --doc docs/verification.md --figure docs/images/wire-net-tensile.png

if [ "$run" = 1 ]; then
  build/talus sweep "scenarios/$sweep.toml" --out "$flume" --jobs 2 --threads 1
  # talus again from each settled sample, as yade starts: no settling, no springs. the keys are
  # the sweep file's [set] table and the case's grid point (its folder name).
  sets=()
  while read -r line; do sets+=(--set "$line"); done < <(
    sed -n '/^\[set\]/,/^\[/{s/ *#.*//;s/ *= */=/p}' "scenarios/$sweep.toml" | grep =)
  for case in $(find "$flume/cases" -name settled_grains.csv | sort); do
    dir=$(dirname "$case")
    point=$(basename "$(dirname "$dir")")
    mine=$flume/talus-packing/${dir#"$flume/cases/"}
    [ -f "$mine/summary.json" ] && continue
    mkdir -p "$(dirname "$mine")"  # for its log beside it
    grid=()
    for kv in ${point//,/ }; do grid+=(--set "$kv"); done
    build/talus run scenarios/L44-H15-a40.toml --out "$mine" --force --threads 1 "${sets[@]}" \
      "${grid[@]}" --set "sample.packing=\"$case\"" >"$mine.log" 2>&1
  done
  if [ "$have_yade" = 1 ]; then
    for case in $(find "$flume/cases" -name settled_grains.csv | sort); do
      dir=$(dirname "$case")
      mine=$flume/yade/${dir#"$flume/cases/"}
      [ -f "$mine/wall_forces.csv" ] && continue
      while [ "$(jobs -rp | wc -l)" -ge 2 ]; do wait -n || true; done
      mkdir -p "$mine"
      yade -n -x verification/yade/flume.py "$dir" "$mine" >"$mine.log" 2>&1 &
    done
    wait
  fi
fi
# talus' finished cases (a summary.json) and yade's (run.json comes last).
for done_file in $(find "$flume/cases" "$flume/talus-packing" -name summary.json 2>/dev/null | sort) \
                 $(find "$flume/yade" -name run.json 2>/dev/null | sort); do
  build/talus report "$(dirname "$done_file")" --residual-window 0.2 >/dev/null
done

"$TALUS_PYTHON" tools/verification_tables.py --contacts "$contacts/talus.json" \
  "${yade_contacts[@]}" --flume "$flume" --flume-block "$block" --doc docs/verification.md
echo "verification: docs/verification.md written"
