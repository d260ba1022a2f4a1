# expect: expectations: expected a map, got a list
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
expectations: [no_collision]
