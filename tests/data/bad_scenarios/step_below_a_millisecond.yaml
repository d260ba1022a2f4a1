# expect: step_s: must be >= 0.001
name: t
net: c.net.xml
duration_s: 60
step_s: 1e-7
ego: {lane: 1}
