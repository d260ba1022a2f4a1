# expect: preferred_lane: expected an integer, got 1.5
name: t
net: c.net.xml
duration_s: 60
preferred_lane: 1.5
ego: {lane: 1}
