# The paper's Fig. 3 (Sec. V-A) as a short scene: the ego follows an OV in the inner (preferred) lane that
# drives within 1 m/s of the ego's nominal speed (following it costs less than passing it), and that OV
# suddenly brakes to standstill at t = 20 s. test_paper_sequences.cpp asserts the sequence: change lane
# after the stop with the OV still ahead, pass it while it stands, return to the inner lane.
# (In scenarios/overtaking_standstill.yaml the OVs drive 3 m/s slower, and the ego passes them before.)
name: fig3_standstill
net: ../../../sumo_nets/circuit2.net.xml
route: [bottom, east, top, west]
preferred_lane: 1
duration_s: 35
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
    nmpc:
      solve_period_s: 0.05
      w_steer: 10

ovs:
  - id: ov_a
    lane: 1
    s_m: 50
    speed_mps: 13.5
    events:
      - {t_s: 20, action: stop, decel_mps2: 3.0}
      - {t_s: 32, action: resume}

expectations:
  no_collision: true
  no_road_departure: true
  min_mean_speed_mps: 3
