# Cut-ins: two OVs faster than the ego overtake it in the outer lane and change into its lane (the inner
# one) a few metres ahead of it, then brake (to standstill, or to 9 m/s); the ego must open the gap again
# or go round.
name: cut_in
net: ../sumo_nets/circuit2.net.xml
route: [bottom, east, top, west]
preferred_lane: 1
duration_s: 120
step_s: 0.025
seed: 1

ego:
  lane: 1
  s_m: 0
  speed_mps: 13
  plant:
    steer_time_constant_s: 0.1
    speed_time_constant_s: 0.3
    steer_offset_deg: 0.3
    noise: {position_m: 0.02, heading_deg: 0.1, speed_mps: 0.02, steer_deg: 0.05}
  driver:
    name: pf

ovs:
  # Starts 18 m behind the ego in the outer lane, faster; asked at t = 6 s to change into the ego's lane,
  # which SUMO does as soon as its safe-gap rule lets it (about 15 m ahead of the ego), then it brakes
  # to standstill and drives off again.
  - id: cutter_a
    lane: 0
    s_m: 770
    speed_mps: 17
    events:
      - {t_s: 6, action: change_lane, lane: 1, duration_s: 12}
      - {t_s: 18, action: stop, decel_mps2: 3.0}
      - {t_s: 26, action: resume}
      - {t_s: 26, action: set_speed, speed_mps: 12}
  # Starts 108 m behind the ego in the outer lane, faster still; asked from t = 35 s to change into the
  # inner lane, which it does once it is just ahead of the ego (about t = 40 s), then slows down to 9 m/s.
  - id: cutter_b
    lane: 0
    s_m: 680
    speed_mps: 17
    events:
      - {t_s: 35, action: change_lane, lane: 1, duration_s: 25}
      - {t_s: 50, action: set_speed, speed_mps: 9}
      - {t_s: 75, action: set_speed, speed_mps: 15}

expectations:
  no_collision: true
  no_road_departure: true
  min_gap_m: 0.5
  min_mean_speed_mps: 9
