# The ego follows an OV in the inner lane; the OV brakes to standstill at t = 10 s and resumes at 30 s.
name: stop_behind
net: ../../../sumo_nets/circuit2.net.xml
preferred_lane: 1
duration_s: 40
seed: 3
ego:
  lane: 1
  s_m: 0
  speed_mps: 10
  driver:
    lanekeep: {desired_speed_mps: 12}
ovs:
  - id: leader
    lane: 1
    s_m: 50
    speed_mps: 10
    events:
      - {t_s: 10, action: stop, decel_mps2: 3.0}
      - {t_s: 30, action: resume}
expectations:
  no_collision: true
  no_road_departure: true
