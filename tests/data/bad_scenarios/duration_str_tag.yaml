# expect: duration_s: expected a number, got the string "8"
name: t
net: c.net.xml
duration_s: !!str 8
ego: {lane: 1}
