# expect: preferred_lane: expected an integer, got the string "1"
name: t
net: c.net.xml
duration_s: 60
preferred_lane: '1'
ego: {lane: 1}
