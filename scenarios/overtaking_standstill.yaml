# Overtaking with standstill OVs (paper, Sec. V-A): two OVs drive slightly slower than the ego and
# occasionally brake to standstill, at times the ego does not know.
name: overtaking_standstill
net: ../sumo_nets/circuit2.net.xml
route: [bottom, east, top, west]
preferred_lane: 1
duration_s: 300
step_s: 0.025
seed: 1

ego:
  lane: 1
  s_m: 0
  speed_mps: 11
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
      desired_speed_mps: 13

ovs:
  - id: ov_a
    lane: 1
    s_m: 70
    speed_mps: 11
    events:
      - {t_s: 20, action: stop, decel_mps2: 3.0}
      - {t_s: 32, action: resume}
      - {t_s: 60, action: set_speed, speed_mps: 10}
      - {t_s: 110, action: stop, decel_mps2: 2.5}
      - {t_s: 125, action: resume}
      - {t_s: 200, action: stop, decel_mps2: 3.5}
      - {t_s: 212, action: resume}
  - id: ov_b
    lane: 1
    s_m: 420
    speed_mps: 10.5
    events:
      - {t_s: 80, action: stop, decel_mps2: 3.0}
      - {t_s: 95, action: resume}
      - {t_s: 160, action: set_speed, speed_mps: 11.5}
      - {t_s: 240, action: stop, decel_mps2: 3.0}
      - {t_s: 255, action: resume}

expectations:
  no_collision: true
  no_road_departure: true
  min_mean_speed_mps: 3
