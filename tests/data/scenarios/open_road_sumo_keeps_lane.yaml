# open_road.yaml with SUMO's models driving the ego and its lane-change model told not to change lanes for
# speed: it follows the slow OV to the end of the road.
name: open_road_sumo_keeps_lane
net: ../../../sumo_nets/open2.net.xml
route: [in, curve, out]
preferred_lane: 0
duration_s: 150
seed: 1
ego:
  lane: 0
  s_m: 10
  speed_mps: 12
  driver:
    name: sumo
    sumo: {lc_speed_gain: 0, lc_keep_right: 0, sigma: 0}
ovs:
  - id: slow
    lane: 0
    s_m: 80
    speed_mps: 8
expectations:
  no_collision: true
  no_road_departure: true
