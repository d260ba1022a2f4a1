# expect: duration_s: must be <= 86400
name: t
net: c.net.xml
duration_s: 86401
ego: {lane: 1}
