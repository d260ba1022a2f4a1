# Eight minutes of OVs with SUMO's own lane changing and driver imperfection on the two-lane circuit:
# the net must survive it (SUMO 1.15 aborts on rings with sub-metre internal lanes).
name: lane_changing_traffic
net: ../../../sumo_nets/circuit2.net.xml
duration_s: 480
seed: 7
ego:
  lane: 1
  s_m: 0
  speed_mps: 8
ovs:
  - {id: a, lane: 0, s_m: 40, speed_mps: 9, type: {sumo_lane_changes: true, sigma: 0.5}, events: [{t_s: 60, action: set_speed, speed_mps: 14}]}
  - {id: b, lane: 1, s_m: 120, speed_mps: 6, type: {sumo_lane_changes: true, sigma: 0.5}, events: [{t_s: 100, action: set_speed, speed_mps: 12}]}
  - {id: c, lane: 0, s_m: 200, speed_mps: 12, type: {sumo_lane_changes: true, sigma: 0.5}}
  - {id: d, lane: 1, s_m: 300, speed_mps: 7, type: {sumo_lane_changes: true, sigma: 0.5}, events: [{t_s: 200, action: set_speed, speed_mps: 15}]}
  - {id: e, lane: 0, s_m: 420, speed_mps: 10, type: {sumo_lane_changes: true, sigma: 0.5}}
  - {id: f, lane: 1, s_m: 560, speed_mps: 13, type: {sumo_lane_changes: true, sigma: 0.5}, events: [{t_s: 150, action: change_lane, lane: 0}]}
expectations:
  no_road_departure: true
