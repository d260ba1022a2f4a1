# An open route (sumo_nets/open2: 300 m straight, a 45-degree curve, 300 m straight, two lanes): the ego
# overtakes a slow OV and the run ends with status arrived when the ego reaches the end of the route.
name: open_road
net: ../../../sumo_nets/open2.net.xml
route: [in, curve, out]
preferred_lane: 0
duration_s: 120
seed: 1
ego:
  lane: 0
  s_m: 10
  speed_mps: 12
  driver:
    name: pf
ovs:
  - id: slow
    lane: 0
    s_m: 80
    speed_mps: 8
expectations:
  no_collision: true
  no_road_departure: true
  min_lane_changes: 2
