# expect: ovs[0].events[0].s_m: required
name: t
net: c.net.xml
duration_s: 10
ego: {lane: 1}
ovs:
  - {id: a, lane: 0, s_m: 50, events: [{t_s: 2, action: teleport, lane: 1}]}
