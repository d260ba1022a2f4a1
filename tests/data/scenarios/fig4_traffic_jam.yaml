# The paper's Fig. 4 (Sec. V-B) as a short scene: the ego closes on a slow OV in the inner (preferred)
# lane while a second OV runs beside that one in the outer lane, so the outer lane offers nothing until
# that OV speeds up at t = 40 s. test_paper_sequences.cpp asserts the sequence: slow down behind the inner
# OV, change lane once the outer one has sped up, pass the inner OV, return to the inner lane.
name: fig4_traffic_jam
net: ../../../sumo_nets/circuit2.net.xml
route: [bottom, east, top, west]
preferred_lane: 1
duration_s: 70
step_s: 0.025
seed: 1

ego:
  lane: 1
  s_m: 0
  speed_mps: 10
  vehicle:
    length_m: 4.5
    width_m: 1.8
    wheelbase_m: 2.7
    rear_overhang_m: 0.9
    max_steer_deg: 15
    max_steer_rate_deg_s: 10.5
    max_accel_mps2: 3.6
    max_decel_mps2: 3.6
    max_speed_mps: 20
  # The real vehicle is not the planner's model (paper, Sec. V-B): actuator lags, a steering offset and
  # measurement noise.
  plant:
    steer_time_constant_s: 0.1
    speed_time_constant_s: 0.3
    steer_offset_deg: 0.3
    noise: {position_m: 0.02, heading_deg: 0.1, speed_mps: 0.02, steer_deg: 0.05}
  driver:
    name: pf
    # The NMPC solves every other control period; in between it applies its last solution's input (held
    # 0.1 s in its own model anyway). Its steering follows the plan's more closely than the default weight
    # asks (w_steer 10 per rad^2 against 1 per m^2 of position): on the traffic jam's seeds 1-5 that
    # lowered the steering error by ~6 % and left the lateral error as it was.
    nmpc:
      solve_period_s: 0.05
      w_steer: 10
    lanekeep:
      desired_speed_mps: 14
      time_headway_s: 1.5
      min_gap_m: 2.0
      comfort_decel_mps2: 2.0

ovs:
  - id: ov_inner
    lane: 1
    s_m: 45
    speed_mps: 6
  - id: ov_outer
    lane: 0
    s_m: 40
    speed_mps: 6
    events:
      - {t_s: 40, action: set_speed, speed_mps: 10}

expectations:
  no_collision: true
  no_road_departure: true
