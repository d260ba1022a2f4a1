# expect: ovs[0].type.sigma: must be <= 1
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    type: {sigma: 1.5}
    lane: 0
    s_m: 10
