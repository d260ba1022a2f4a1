# expect: ovs[1].id: duplicate id "lead"
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - {id: lead, lane: 0, s_m: 10}
  - {id: lead, lane: 0, s_m: 60}
