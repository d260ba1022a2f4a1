# Dense traffic on the two-lane circuit: fifteen OVs driven by SUMO's own car-following (with driver
# imperfection) and lane-change models: a slow stream in the outer lane, a faster one in the inner lane,
# two OVs faster than the ego coming from behind; some change speed during the run.
name: dense_traffic
net: ../sumo_nets/circuit2.net.xml
route: [bottom, east, top, west]
preferred_lane: 1
duration_s: 180
step_s: 0.025
seed: 1

ego:
  lane: 1
  s_m: 0
  speed_mps: 10
  plant:
    steer_time_constant_s: 0.1
    speed_time_constant_s: 0.3
    steer_offset_deg: 0.3
    noise: {position_m: 0.02, heading_deg: 0.1, speed_mps: 0.02, steer_deg: 0.05}
  driver:
    name: pf

ovs:
  - {id: r0, lane: 0, s_m: 30, speed_mps: 10, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}}
  - {id: r1, lane: 0, s_m: 125, speed_mps: 9, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}, events: [{t_s: 60, action: set_speed, speed_mps: 12}]}
  - {id: r2, lane: 0, s_m: 220, speed_mps: 11, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}}
  - {id: r3, lane: 0, s_m: 315, speed_mps: 10, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}, events: [{t_s: 90, action: set_speed, speed_mps: 7}, {t_s: 130, action: set_speed, speed_mps: 11}]}
  - {id: r4, lane: 0, s_m: 410, speed_mps: 9, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}}
  - {id: r5, lane: 0, s_m: 505, speed_mps: 11, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}}
  - {id: r6, lane: 0, s_m: 600, speed_mps: 10, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}, events: [{t_s: 45, action: set_speed, speed_mps: 13}]}
  - {id: r7, lane: 0, s_m: 695, speed_mps: 9, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}}
  - {id: l0, lane: 1, s_m: 60, speed_mps: 12, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}, events: [{t_s: 70, action: set_speed, speed_mps: 9}, {t_s: 120, action: set_speed, speed_mps: 12}]}
  - {id: l1, lane: 1, s_m: 200, speed_mps: 11, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}}
  - {id: l2, lane: 1, s_m: 340, speed_mps: 12, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}, events: [{t_s: 100, action: set_speed, speed_mps: 10}]}
  - {id: l3, lane: 1, s_m: 480, speed_mps: 11, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}}
  - {id: l4, lane: 1, s_m: 620, speed_mps: 12, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}}
  - {id: f0, lane: 1, s_m: 740, speed_mps: 16, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}}
  - {id: f1, lane: 0, s_m: 760, speed_mps: 15, type: {sigma: 0.5, sumo_lane_changes: true, max_speed_mps: 17}}

expectations:
  no_collision: true
  no_road_departure: true
  min_gap_m: 0.3
  min_mean_speed_mps: 8
