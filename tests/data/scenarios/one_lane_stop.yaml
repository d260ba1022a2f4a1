# One lane, no way round: an OV ahead brakes to standstill and drives off again; the ego stops behind it and
# follows (modes S and SL only).
name: one_lane_stop
net: ../nets/circuit1.net.xml
duration_s: 40
ego:
  lane: 0
  s_m: 0
  speed_mps: 10
  driver: {name: pf}
ovs:
  - id: lead
    lane: 0
    s_m: 60
    speed_mps: 10
    events:
      - {t_s: 8, action: stop, decel_mps2: 4.0}
      - {t_s: 16, action: resume}
expectations: {no_collision: true, no_road_departure: true}
