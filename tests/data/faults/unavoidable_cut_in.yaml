# A cut-in the ego cannot avoid (safety-sweep episode 891 of seed 1): ov4 changes into the ego's lane at
# t = 15.53 s 0.65 s of TTC ahead of it (test_faults.cpp: the contact is logged as not the ego's fault).
name: unavoidable_cut_in
net: ../../../sumo_nets/circuit2.net.xml
route: [bottom, east, top, west]
preferred_lane: 1
duration_s: 45.00
seed: 1
ego:
  lane: 1
  s_m: 0
  speed_mps: 8.61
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
    s_m: 577.14
    speed_mps: 12.19
    events:
      - {t_s: 5.27, action: set_speed, speed_mps: 11.06}
      - {t_s: 7.22, action: set_speed, speed_mps: 11.02}
      - {t_s: 15.59, action: set_speed, speed_mps: 12.78}
  - id: ov1
    type: {max_speed_mps: 15.00}
    lane: 0
    s_m: 142.84
    speed_mps: 11.71
    events:
      - {t_s: 27.30, action: stop, decel_mps2: 4.95}
      - {t_s: 35.51, action: resume}
  - id: ov2
    type: {max_speed_mps: 15.00}
    lane: 0
    s_m: 251.76
    speed_mps: 8.31
    events:
      - {t_s: 17.02, action: change_lane, lane: 1}
      - {t_s: 22.74, action: stop, decel_mps2: 5.02}
      - {t_s: 30.71, action: resume}
  - id: ov3
    type: {max_speed_mps: 15.00}
    lane: 1
    s_m: 421.24
    speed_mps: 5.91
    events:
      - {t_s: 14.97, action: change_lane, lane: 0}
      - {t_s: 22.01, action: stop, decel_mps2: 5.49}
      - {t_s: 36.54, action: resume}
  - id: ov4
    type: {max_speed_mps: 15.00}
    lane: 1
    s_m: 136.64
    speed_mps: 4.59
    events:
      - {t_s: 14.89, action: change_lane, lane: 0}
      - {t_s: 28.21, action: stop, decel_mps2: 5.36}
      - {t_s: 42.44, action: resume}
  - id: ov5
    type: {max_speed_mps: 15.00}
    lane: 0
    s_m: 49.10
    speed_mps: 8.63
    events:
      - {t_s: 8.76, action: set_speed, speed_mps: 6.31}
      - {t_s: 22.14, action: set_speed, speed_mps: 8.50}
  - id: ov6
    type: {max_speed_mps: 15.00}
    lane: 0
    s_m: 345.72
    speed_mps: 7.11
    events:
      - {t_s: 15.62, action: change_lane, lane: 1}
      - {t_s: 31.22, action: change_lane, lane: 0}
expectations:
  no_road_departure: true
