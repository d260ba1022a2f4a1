# expect: ovs[1].events[0].decel_mps2: must be > 0
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - {id: a, lane: 0, s_m: 10}
  - id: b
    lane: 0
    s_m: 60
    events:
      - {t_s: 5, action: stop, decel_mps2: 0}
