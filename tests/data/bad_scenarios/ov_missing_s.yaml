# expect: ovs[0].s_m: required key is missing
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - {id: a, lane: 0}
