# expect: ovs[0].events[1].t_s: after the end of the scenario
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    lane: 0
    s_m: 10
    events:
      - {t_s: 5, action: stop, decel_mps2: 3}
      - {t_s: 61, action: resume}
