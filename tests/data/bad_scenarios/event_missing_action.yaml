# expect: ovs[0].events[0].action: required key is missing
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    lane: 0
    s_m: 10
    events:
      - {t_s: 5, speed_mps: 3}
