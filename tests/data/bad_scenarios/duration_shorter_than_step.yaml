# expect: duration_s: must be >= step_s (0.5)
name: t
net: c.net.xml
duration_s: 0.25
step_s: 0.5
ego: {lane: 1}
