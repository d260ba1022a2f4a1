# expect: expectations.no_collision: expected a boolean
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
expectations: {no_collision: 1}
