#!/usr/bin/env bash
# Regenerates the junction test net and its demand with SUMO's own tools, as a SUMO user makes them: a 3x3
# grid of 150 m blocks, two lanes each way, a traffic light at B1 and priority junctions elsewhere (SUMO's
# internal junction lanes kept); random trips, one every 2.5 s for 600 s, seed 7.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
cd "$here"
netgenerate --grid --grid.number 3 --grid.length 150 --default.lanenumber 2 --default.speed 13.89 \
  --tls.set B1 --no-turnarounds true --output-file grid3.net.xml --no-warnings true
python3 "$SUMO_HOME/tools/randomTrips.py" -n grid3.net.xml -o grid3.trips.xml -p 2.5 -e 600 \
  --seed 7 --fringe-factor 5
# A minor street (row 2, 150 m blocks) across a major one (column B) whose junctions are 30 m apart, so that
# the major street's lanes between them are 9 m: the foes on it come from the edges before.
netgenerate --grid --grid.x-number 3 --grid.y-number 5 --grid.x-length 150 --grid.y-length 30 \
  --default.lanenumber 2 --default.speed 13.89 --no-turnarounds true --output-file cross_short.net.xml \
  --no-warnings true
# netgenerate's default of one lane each way: a 4x4 grid of 200 m blocks, priority junctions, a trip every 3 s.
netgenerate --grid --grid.number 4 --grid.length 200 --default.lanenumber 1 --default.speed 13.89 \
  --no-turnarounds true --output-file grid4x1.net.xml --no-warnings true
python3 "$SUMO_HOME/tools/randomTrips.py" -n grid4x1.net.xml -o grid4x1.trips.xml -p 3 -e 600 \
  --seed 11 --fringe-factor 5
