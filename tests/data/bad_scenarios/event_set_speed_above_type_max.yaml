# expect: ovs[0].events[0].speed_mps: must be <= type.max_speed_mps (20)
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    lane: 0
    s_m: 10
    events:
      - {t_s: 5, action: set_speed, speed_mps: 25}
