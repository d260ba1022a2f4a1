# Fault injection (tests/integration/test_faults.cpp).
name: fault_nmpc_slow
net: ../../../sumo_nets/circuit2.net.xml
route: [bottom, east, top, west]
preferred_lane: 1
duration_s: 8
seed: 1
ego:
  lane: 1
  s_m: 0
  speed_mps: 11
  driver: {name: pf}
ovs:
  - id: ov_a
    lane: 1
    s_m: 70
    speed_mps: 11
  - id: ov_b
    lane: 0
    s_m: 300
    speed_mps: 10
expectations:
  no_collision: true
  no_road_departure: true
faults:
  - {t_s: 3, kind: nmpc_slow, duration_s: 1}
