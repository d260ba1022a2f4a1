# A street whose SUMO lanes 0 and 1 are a sidewalk and a bus lane (tests/data/nets/street): the ego's road
# is SUMO's lanes 2 and 3, its lanes 0 and 1. The ego overtakes a slow OV on its lane 0 (SUMO's lane 2).
name: street_bus_lane
net: ../nets/street.net.xml
route: [street]
preferred_lane: 0
duration_s: 80
seed: 1
ego:
  lane: 0
  s_m: 10
  speed_mps: 10
  driver:
    name: pf
ovs:
  - id: slow
    lane: 0
    s_m: 70
    speed_mps: 5
expectations:
  no_collision: true
  no_road_departure: true
