# expect: duration_s: must be > 0
name: t
net: c.net.xml
duration_s: 0
ego: {lane: 1}
