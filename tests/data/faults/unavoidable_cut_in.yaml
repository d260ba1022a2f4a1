# A cut-in the ego cannot avoid (safety-sweep episode 73 of seed 1): ov4 changes into the ego's lane about
# 10 m ahead while the ego closes at 7.4 m/s (test_faults.cpp: the contact is logged as not the ego's fault).
name: unavoidable_cut_in
net: ../../../sumo_nets/circuit2.net.xml
route: [bottom, east, top, west]
preferred_lane: 1
duration_s: 45.00
seed: 1
ego:
  lane: 1
  s_m: 0
  speed_mps: 10.71
  plant:
    steer_time_constant_s: 0.1
    speed_time_constant_s: 0.3
    steer_offset_deg: 0.3
    noise: {position_m: 0.02, heading_deg: 0.1, speed_mps: 0.02, steer_deg: 0.05}
  driver: {name: pf}
ovs:
  - id: ov0
    type: {max_speed_mps: 15.00}
    lane: 1
    s_m: 695.32
    speed_mps: 10.05
    events:
      - {t_s: 10.90, action: set_speed, speed_mps: 4.26}
      - {t_s: 12.61, action: change_lane, lane: 0}
      - {t_s: 33.01, action: change_lane, lane: 1}
  - id: ov1
    type: {max_speed_mps: 15.00}
    lane: 0
    s_m: 596.54
    speed_mps: 9.10
    events:
      - {t_s: 13.87, action: stop, decel_mps2: 4.99}
      - {t_s: 23.72, action: resume}
  - id: ov2
    type: {max_speed_mps: 15.00}
    lane: 1
    s_m: 79.93
    speed_mps: 5.17
    events:
      - {t_s: 10.42, action: change_lane, lane: 0}
  - id: ov3
    type: {max_speed_mps: 15.00}
    lane: 0
    s_m: 215.33
    speed_mps: 5.70
  - id: ov4
    type: {max_speed_mps: 15.00}
    lane: 1
    s_m: 127.95
    speed_mps: 5.28
    events:
      - {t_s: 10.83, action: set_speed, speed_mps: 6.22}
      - {t_s: 15.12, action: change_lane, lane: 0}
      - {t_s: 27.43, action: change_lane, lane: 1}
  - id: ov5
    type: {max_speed_mps: 15.00}
    lane: 1
    s_m: 356.44
    speed_mps: 12.44
  - id: ov6
    type: {max_speed_mps: 15.00}
    lane: 1
    s_m: 550.04
    speed_mps: 10.81
    events:
      - {t_s: 8.88, action: set_speed, speed_mps: 6.09}
expectations:
  no_road_departure: true
