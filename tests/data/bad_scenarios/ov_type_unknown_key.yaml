# expect: ovs[0].type.colour: unknown key
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    type: {colour: red}
    lane: 0
    s_m: 10
