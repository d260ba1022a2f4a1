# expect: ovs: expected a list, got a map
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
ovs: {id: a, lane: 0, s_m: 10}
