# expect: ovs[0].events[1].t_s: events must be sorted by t_s
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    lane: 0
    s_m: 10
    events:
      - {t_s: 30, action: stop, decel_mps2: 3}
      - {t_s: 20, action: resume}
