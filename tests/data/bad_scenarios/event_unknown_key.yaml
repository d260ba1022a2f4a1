# expect: ovs[0].events[0].when: unknown key
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    lane: 0
    s_m: 10
    events:
      - {when: 5, action: resume}
