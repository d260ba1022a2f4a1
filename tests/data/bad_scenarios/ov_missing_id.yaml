# expect: ovs[0].id: required key is missing
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - {lane: 0, s_m: 10}
