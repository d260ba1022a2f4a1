# expect: ovs[0].type.sumo_lane_changes: expected a boolean (true or false), got "yes"
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - id: a
    type: {sumo_lane_changes: yes}
    lane: 0
    s_m: 10
