# expect: ovs[0].id: must not be "ego"
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - {id: ego, lane: 0, s_m: 10}
