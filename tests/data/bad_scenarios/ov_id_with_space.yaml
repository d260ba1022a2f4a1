# expect: ovs[0].id: may contain only letters, digits
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs:
  - {id: 'slow car', lane: 0, s_m: 10}
