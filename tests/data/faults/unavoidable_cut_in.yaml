# A cut-in the ego cannot avoid: at t = 6 s ov_cut, slow, appears in the ego's lane 6 m (centre to centre)
# ahead of it (moved there from the other lane by SUMO), at 13 m/s of closing speed (test_faults.cpp:
# the contact is logged as not the ego's fault).
name: unavoidable_cut_in
net: ../../../sumo_nets/circuit2.net.xml
route: [bottom, east, top, west]
preferred_lane: 0
duration_s: 10
seed: 1
ego:
  lane: 0
  s_m: 0
  speed_mps: 13
  driver: {name: pf}
ovs:
  - id: ov_cut
    lane: 1
    s_m: 400
    speed_mps: 1
    events:
      - {t_s: 6, action: teleport, lane: 0, s_m: 90.2}
expectations:
  no_road_departure: true
