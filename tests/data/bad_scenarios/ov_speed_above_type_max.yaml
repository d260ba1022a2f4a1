# expect: ovs[0].speed_mps: must be <= type.max_speed_mps (10)
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    type: {max_speed_mps: 10}
    lane: 0
    s_m: 10
    speed_mps: 12
