# expect: preferred_lane: must be >= 0
name: t
net: c.net.xml
duration_s: 60
preferred_lane: -1
ego: {lane: 1}
