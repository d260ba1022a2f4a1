# expect: step_s: must be > 0
name: t
net: c.net.xml
duration_s: 60
step_s: -0.025
ego: {lane: 1}
