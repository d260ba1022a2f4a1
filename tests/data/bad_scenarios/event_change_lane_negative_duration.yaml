# expect: ovs[0].events[0].duration_s: must be > 0
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    lane: 0
    s_m: 10
    events:
      - {t_s: 5, action: change_lane, lane: 1, duration_s: -1}
