# A cut-in the ego cannot avoid (safety-sweep episode 682 of seed 1): ov6, asked at t = 14.81 s to change
# into lane 0, does so at 15.2 s right in front of the ego, 0.29 s of TTC ahead (test_faults.cpp: the
# contact is logged as not the ego's fault).
name: unavoidable_cut_in
net: ../../../sumo_nets/circuit2.net.xml
route: [bottom, east, top, west]
preferred_lane: 1
duration_s: 45.00
seed: 1
ego:
  lane: 1
  s_m: 0
  speed_mps: 11.36
  plant:
    steer_time_constant_s: 0.1
    speed_time_constant_s: 0.3
    steer_offset_deg: 0.3
    noise: {position_m: 0.02, heading_deg: 0.1, speed_mps: 0.02, steer_deg: 0.05}
  driver: {name: pf}
ovs:
  - id: ov0
    type: {max_speed_mps: 15.00}
    lane: 0
    s_m: 544.67
    speed_mps: 11.83
    events:
      - {t_s: 21.65, action: stop, decel_mps2: 5.62}
      - {t_s: 34.59, action: resume}
  - id: ov1
    type: {max_speed_mps: 15.00}
    lane: 0
    s_m: 382.57
    speed_mps: 11.73
  - id: ov2
    type: {max_speed_mps: 15.00}
    lane: 0
    s_m: 304.75
    speed_mps: 10.91
  - id: ov3
    type: {max_speed_mps: 15.00}
    lane: 1
    s_m: 533.24
    speed_mps: 12.89
    events:
      - {t_s: 15.62, action: change_lane, lane: 0}
      - {t_s: 38.77, action: set_speed, speed_mps: 6.84}
  - id: ov4
    type: {max_speed_mps: 15.00}
    lane: 1
    s_m: 241.47
    speed_mps: 8.21
    events:
      - {t_s: 23.61, action: change_lane, lane: 0}
      - {t_s: 38.81, action: stop, decel_mps2: 4.28}
  - id: ov5
    type: {max_speed_mps: 15.00}
    lane: 0
    s_m: 607.51
    speed_mps: 11.34
    events:
      - {t_s: 21.77, action: stop, decel_mps2: 5.23}
      - {t_s: 32.84, action: resume}
  - id: ov6
    type: {max_speed_mps: 15.00}
    lane: 1
    s_m: 45.93
    speed_mps: 10.34
    events:
      - {t_s: 14.81, action: change_lane, lane: 0}
      - {t_s: 18.50, action: change_lane, lane: 1}
      - {t_s: 30.09, action: change_lane, lane: 0}
  - id: ov7
    type: {max_speed_mps: 15.00}
    lane: 1
    s_m: 452.93
    speed_mps: 5.48
    events:
      - {t_s: 29.34, action: set_speed, speed_mps: 11.02}
      - {t_s: 33.00, action: stop, decel_mps2: 5.19}
expectations:
  no_road_departure: true
