# expect: ovs[0].events[0]: expected a map, got "stop"
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    lane: 0
    s_m: 10
    events: [stop]
