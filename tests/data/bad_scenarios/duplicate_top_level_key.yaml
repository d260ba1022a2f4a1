# expect: duration_s: duplicate key
name: t
net: c.net.xml
duration_s: 60
duration_s: 90
ego: {lane: 1}
