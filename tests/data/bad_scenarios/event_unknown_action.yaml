# expect: ovs[0].events[0].action: must be one of: set_speed, stop, resume, change_lane
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    lane: 0
    s_m: 10
    events:
      - {t_s: 5, action: brake, decel_mps2: 3}
