# open_road.yaml's road given by its ends: SUMO's router finds the edges between (in, curve, out).
name: open_from_to
net: ../../../sumo_nets/open2.net.xml
from: in
to: out
preferred_lane: 0
duration_s: 120
seed: 1
ego:
  lane: 0
  s_m: 10
  speed_mps: 12
  driver:
    name: lanekeep
expectations:
  no_collision: true
  no_road_departure: true
