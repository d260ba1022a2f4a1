#!/usr/bin/env bash
# The scale benchmark of a run against the vehicles in the network: a straight five-lane motorway of
# N / 100 + 1 edges of 2 km holding N vehicles of SUMO's (one per 100 m of lane, inserted at t = 0 along
# all but the last edge, which none leaves in the run: the traffic around the ego is the same for every
# N), with the ego (PF + NMPC) on
# it, against SUMO stepping the same net and demand alone (the sumo binary, same step; and through libsumo
# with pfdrive's SUMO options, bench/sumo_alone, when it was built beside the binary). Prints, per N, the
# vehicles in the network halfway, and the wall time per simulated second of each.
# Usage: scripts/scale_bench.sh [PFDRIVE_BINARY] [N...]   (defaults: build/pfdrive, 100 500 2000)
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bin="${1:-$here/build/pfdrive}"
shift || true
counts=("$@")
[[ ${#counts[@]} -gt 0 ]] || counts=(100 500 2000)
duration=60
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"

alone="$(dirname "$bin")/bench/pfdrive_sumo_alone"
printf '%8s %14s %18s %22s %26s %18s\n' vehicles "in net at 30s" "sumo alone [s/s]" "sumo + fcd.xml [s/s]" \
  "libsumo + fcd.xml [s/s]" "with ego [s/s]"
for n in "${counts[@]}"; do
  edges=$(( (n + 99) / 100 + 1 ))
  {
    echo '<nodes>'
    for ((k = 0; k <= edges; ++k)); do echo "  <node id=\"n$k\" x=\"$((k * 2000))\" y=\"0\" type=\"priority\"/>"; done
    echo '</nodes>'
  } > "$work/m$n.nod.xml"
  {
    echo '<edges>'
    for ((k = 0; k < edges; ++k)); do
      echo "  <edge id=\"e$k\" from=\"n$k\" to=\"n$((k + 1))\" numLanes=\"5\" width=\"3.5\" speed=\"30\"/>"
    done
    echo '</edges>'
  } > "$work/m$n.edg.xml"
  netconvert -n "$work/m$n.nod.xml" -e "$work/m$n.edg.xml" -o "$work/m$n.net.xml" --no-warnings true \
    --offset.disable-normalization true >/dev/null
  python3 - "$n" "$work/m$n.rou.xml" "$edges" <<'PY'
import random, sys
n, out, count = int(sys.argv[1]), sys.argv[2], int(sys.argv[3])
rng = random.Random(n)
edges = [f"e{k}" for k in range(count)]
with open(out, "w") as f:
    f.write('<routes>\n  <vType id="car" length="4.5" maxSpeed="25" sigma="0.5" speedDev="0.1"/>\n')
    vs = []
    for i in range(n):
        vs.append((i * (count - 1) // n, i))
    for first, i in vs:
        f.write(f'  <vehicle id="v{i}" type="car" depart="0" departPos="random_free" departLane="random" departSpeed="desired">'
                f'<route edges="{" ".join(edges[first:])}"/></vehicle>\n')
    f.write('</routes>\n')
PY
  cat > "$work/m$n.sumocfg" <<CFG
<configuration>
  <input><net-file value="m$n.net.xml"/><route-files value="m$n.rou.xml"/></input>
  <time><step-length value="0.025"/><end value="$duration"/></time>
  <processing><max-depart-delay value="0"/></processing>
</configuration>
CFG
  t0=$(date +%s.%N)
  sumo -c "$work/m$n.sumocfg" --no-step-log true --no-warnings true --summary-output "$work/s$n.xml" >/dev/null
  t1=$(date +%s.%N)
  # The same with the fcd.xml of every vehicle that a run writes.
  sumo -c "$work/m$n.sumocfg" --no-step-log true --no-warnings true --fcd-output "$work/fcd$n.xml" >/dev/null
  t2=$(date +%s.%N)
  # SUMO as pfdrive runs it, through libsumo, with the same fcd.xml and no ego.
  lib=nan
  if [[ -x "$alone" ]]; then
    lib=$("$alone" "$work/m$n.net.xml" "$work/m$n.sumocfg" "$duration" "$work/fcdlib$n.xml") || lib=nan
  fi
  rm -f "$work/fcd$n.xml" "$work/fcdlib$n.xml"
  running=$(python3 -c "
import xml.etree.ElementTree as ET
for s in ET.parse('$work/s$n.xml').getroot():
    if abs(float(s.get('time')) - 30.0) < 1e-6: print(s.get('running'))")
  route=$(for ((k = 0; k < edges; ++k)); do printf 'e%d ' "$k"; done)
  "$bin" run --sumocfg "$work/m$n.sumocfg" --ego-route "${route% }" --duration "$duration" \
    --out "$work/run$n" -q >/dev/null 2>&1 || true
  wall=$(python3 -c "import json; print(json.load(open('$work/run$n/timing.json'))['wall_time_s'])" 2>/dev/null || echo nan)
  rm -f "$work/run$n/fcd.xml"
  python3 -c "print('%8d %14s %18.4f %22.4f %26.4f %18.4f' % ($n, '$running', ($t1 - $t0) / $duration, ($t2 - $t1) / $duration, float('$lib'), float('$wall') / $duration))"
done
