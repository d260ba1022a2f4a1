#!/usr/bin/env bash
# Regenerates every NAME.net.xml in this folder from its plain-XML sources NAME.nod.xml + NAME.edg.xml.
# No internal links: SUMO 1.15 aborts in MSLCM_LC2013 on rings with the default sub-metre internal lanes.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
out="${1:-$here}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
for nod in "$here"/*.nod.xml; do
  name="$(basename "$nod" .nod.xml)"
  netconvert --node-files "$nod" --edge-files "$here/$name.edg.xml" \
    --output-file "$out/$name.net.xml" \
    --no-internal-links true --no-turnarounds true --offset.disable-normalization true \
    --junctions.corner-detail 0 --junctions.limit-turn-speed -1 --no-warnings true \
    --output.street-names false --xml-validation never
done
