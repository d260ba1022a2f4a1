# Fault injection (tests/integration/test_faults.cpp).
name: fault_ov_removed_teleported
net: ../../../sumo_nets/circuit2.net.xml
route: [bottom, east, top, west]
preferred_lane: 1
duration_s: 20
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
    events:
      - {t_s: 4, action: teleport, lane: 0, s_m: 500}
  - id: ov_b
    lane: 0
    s_m: 300
    speed_mps: 10
    events:
      - {t_s: 6, action: remove}
expectations:
  no_collision: true
  no_road_departure: true
