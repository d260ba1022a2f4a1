# expect: ovs[0].events[0].lane: does not apply to action resume
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    lane: 0
    s_m: 10
    events:
      - {t_s: 5, action: resume, lane: 1}
