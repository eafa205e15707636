#!/usr/bin/env bash
# what a wire net costs a step of the paper's test: L44-H15-a40 (11,416 spheres) flowing from
# one settled sample for --flow-time s, without a net and with a hexagonal net of about 10^4
# wires across the flume 20 cm upstream of the end wall (a 5 mm mesh of 2.5 mm twists, 30 cm
# high: some 7,000 node spheres), on the same threads. prints each run's time a step, its
# stages' and the net's share: the link stage's alone, and its nodes' in the other stages.
#   bench/net_cost.sh [--flow-time S (0.05)] [--threads N (2)]
# target (the net barrier's issue): a net of 10^4 wires adds under 10 % to a step.
set -euo pipefail
cd "$(dirname "$0")/.."
flow_time=0.05
threads=2
while [ $# -gt 0 ]; do
  case "$1" in
    --flow-time) flow_time="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    *) echo "net_cost: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x build/talus ] || tools/build.sh
work=build/net-cost
mkdir -p "$work"
# one settled sample for both (made once, kept): the flow starts from the same grains.
if [ ! -f "$work/settled/settled_grains.csv" ]; then
  build/talus run scenarios/L44-H15-a40.toml --out "$work/settled" --threads "$threads" --force \
    --set run.flow_time=0.003 > "$work/settled.log" 2>&1
fi
packing=(--set "sample.packing=$work/settled/settled_grains.csv" --set "run.flow_time=$flow_time")
build/talus run scenarios/L44-H15-a40.toml --out "$work/plain" --threads "$threads" --force \
  "${packing[@]}" > "$work/plain.log" 2>&1
fine=(--set "flume.nets[0].mesh_opening=0.005" --set "flume.nets[0].twist_length=0.0025"
      --set "flume.nets[0].rise=0.0025" --set "flume.nets[0].node_diameter=0.002"
      --set "flume.nets[0].height=0.30")
build/talus run scenarios/L44-H15-a40-net.toml --out "$work/net" --threads "$threads" --force \
  "${packing[@]}" "${fine[@]}" > "$work/net.log" 2>&1
"${TALUS_PYTHON:-/usr/bin/python3}" - "$work" <<'PY'
import json, sys
work = sys.argv[1]
def read(name):
    t = json.load(open(f"{work}/{name}/timing.json"))
    r = json.load(open(f"{work}/{name}/run.json"))
    stages = t["engine_stage_seconds"]
    stepping = sum(stages.values())
    return t, r, stages, stepping / t["steps"]
tp, rp, sp, plain = read("plain")
tn, rn, sn, net = read("net")
wires = rn["net"]["wires"]
print(f"threads {tp['threads']}, {tp['steps']} and {tn['steps']} steps")
print(f"without a net: {1e6 * plain:.1f} us a step, {rp['spheres']} spheres")
print(f"with a net of {wires} wires on {rn['net']['nodes']} nodes: {1e6 * net:.1f} us a step "
      f"(+{100 * (net / plain - 1):.1f} %), {rn['spheres']} spheres")
links = sn["links"] / tn["steps"]
print(f"  the link stage: {1e6 * links:.1f} us a step ({100 * links / plain:.1f} % of the plain "
      f"step, {1e9 * links / wires:.2f} ns a wire)")
for stage in ("integrate", "neighbours", "contacts", "gather", "sensors"):
    a, b = sp[stage] / tp["steps"], sn[stage] / tn["steps"]
    print(f"  {stage:10s} {1e6 * a:8.1f} -> {1e6 * b:8.1f} us a step")
print(f"target: under 10 %: {'met' if net / plain < 1.10 else 'not met'}")
PY
