# expect: ovs[0].lane: expected an integer, got 0.5
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - {id: a, lane: 0.5, s_m: 10}
