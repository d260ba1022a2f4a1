#!/usr/bin/env bash
# Regenerates every NAME.net.xml in this folder from its plain-XML sources NAME.nod.xml + NAME.edg.xml
# (+ NAME.con.xml, its lane connections, where there is one).
# The circuits and open2 have no internal links: SUMO 1.15 aborts in MSLCM_LC2013 on rings with the default
# sub-metre internal lanes. The motorways (merge, lane_drop) keep SUMO's default internal links.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="${1:-$here}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
with_internal_links=" merge lane_drop "
for nod in "$here"/*.nod.xml; do
  name="$(basename "$nod" .nod.xml)"
  args=(--node-files "$nod" --edge-files "$here/$name.edg.xml")
  if [[ -f "$here/$name.con.xml" ]]; then
    args+=(--connection-files "$here/$name.con.xml")
  fi
  if [[ "$with_internal_links" != *" $name "* ]]; then
    args+=(--no-internal-links true --junctions.corner-detail 0 --junctions.limit-turn-speed -1)
  fi
  netconvert "${args[@]}" --output-file "$out/$name.net.xml" \
    --no-turnarounds true --offset.disable-normalization true --no-warnings true \
    --output.street-names false --xml-validation never
done
