#!/usr/bin/env bash
# The PF planner on SUMO's own example scenarios (tools/game of sumo-tools: nets and demand no one on this
# project wrote), the ego in the place of one of their cars (--ego-id), seeds 1-5. A benchmark, not a test.
# The games' traffic lights hold a phase for 10000 s until the player switches it; here those phases last
# 31 s instead (a copy of the example in a temporary directory, with an additional file of its programs), so
# that SUMO's own cars and the ego get a green. Prints one line per case: arrived runs, collisions at the
# ego's fault, all collisions, road departures, mean speed and the time to arrive.
# Usage: scripts/sumo_examples.sh [PFDRIVE_BINARY] [SEEDS...]   (defaults: build/pfdrive, 1 2 3 4 5)
# CASES=REGEX runs the cases whose name matches it only (e.g. CASES=ramp).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="$(realpath "${1:-$here/build/pfdrive}")"
shift || true
seeds=("$@")
[[ ${#seeds[@]} -gt 0 ]] || seeds=(1 2 3 4 5)
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cp -r "$SUMO_HOME/tools/game" "$work/game"
cd "$work/game"
mkdir -p runs

# <config>_auto.sumocfg: the lights that SUMO runs (the last program loaded for each), long phases at 31 s.
timed_lights() {
  python3 - "$1" <<'PY'
import os, sys, xml.etree.ElementTree as ET
cfg = sys.argv[1]
tree = ET.parse(cfg)
root = tree.getroot()
net = root.find('.//net-file').get('value')
add = root.find('.//additional-files')
adds = add.get('value').split(',') if add is not None else []
programs = {}
for f in [net] + adds:
    try:
        for tl in ET.parse(f).getroot().iter('tlLogic'):
            programs[tl.get('id')] = tl
    except (ET.ParseError, FileNotFoundError):
        pass
out = ET.Element('additional')
for tid, tl in programs.items():
    p = ET.SubElement(out, 'tlLogic', id=tid, type='static', programID='timed', offset='0')
    for ph in tl.iter('phase'):
        d = float(ph.get('duration'))
        ET.SubElement(p, 'phase', duration=str(31 if d >= 1000 else d), state=ph.get('state'))
name = os.path.splitext(os.path.basename(cfg))[0]
ET.ElementTree(out).write(name + '_timed.tls.xml')
kept = [a for a in adds if 'tls' not in a and 'tll' not in a]
if add is None:
    add = ET.SubElement(root.find('input'), 'additional-files')
add.set('value', ','.join(kept + [name + '_timed.tls.xml']))
tree.write(name + '_auto.sumocfg')
PY
}
for c in highway corridor cross square grid6 ramp; do timed_lights "$c.sumocfg"; done

# name | configuration | the car the ego takes over
cases=(
  "highway (main road)|highway.sumocfg|highway.5"
  "highway (on-ramp, metered)|highway_auto.sumocfg|ramp.5"
  "ramp (main road)|ramp.sumocfg|highway1.10"
  "ramp (on-ramp)|ramp.sumocfg|onramp.2"
  "ramp (off-ramp)|ramp.sumocfg|offramp.2"
  "cross (left)|cross_auto.sumocfg|1_left.1"
  "cross (right)|cross_auto.sumocfg|1_right.1"
  "cross (straight on)|cross_auto.sumocfg|1_horizontal.1"
  "square|square_auto.sumocfg|horiz.3"
  "grid6|grid6_auto.sumocfg|leftRight.2"
  "corridor|corridor_auto.sumocfg|S10_0"
)
selected=()
for c in "${cases[@]}"; do [[ "${c%%|*}" =~ ${CASES:-.} ]] && selected+=("$c"); done
cases=("${selected[@]}")
for i in "${!cases[@]}"; do
  IFS='|' read -r _ cfg ego <<<"${cases[$i]}"
  for s in "${seeds[@]}"; do echo "$i $cfg $ego $s"; done
done | xargs -P "$(nproc)" -L 1 bash -c \
  '"'"$bin"'" run --sumocfg "$1" --ego-id "$2" --seed "$3" --duration 400 -q --out "runs/$0_$3" >/dev/null 2>&1 || true'

printf '%-28s %8s %14s %10s %11s %16s %14s\n' case arrived "at ego's fault" collisions departures "mean speed [m/s]" "arrives at [s]"
for i in "${!cases[@]}"; do
  IFS='|' read -r name _ _ <<<"${cases[$i]}"
  python3 - "$name" runs/"${i}"_* <<'PY'
import json, sys
name, dirs = sys.argv[1], sys.argv[2:]
ms = []
for d in dirs:
    try:
        ms.append(json.load(open(d + '/metrics.json')))
    except (OSError, ValueError):
        pass
arrived = [m for m in ms if m['status'] == 'arrived']
span = lambda xs: f"{min(xs):.1f}-{max(xs):.1f}" if xs else "-"
print(f"{name:28s} {len(arrived):4d}/{len(dirs):<3d} {sum(m['collisions_ego_at_fault'] for m in ms):14d} "
      f"{sum(m['collisions'] for m in ms):10d} {sum(m['road_departures'] for m in ms):11d} "
      f"{span([m['mean_speed_mps'] for m in ms]):>16s} {span([m['sim_time_s'] for m in arrived]):>14s}")
PY
done
