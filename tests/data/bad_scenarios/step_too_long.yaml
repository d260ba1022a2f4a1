# expect: step_s: must be <= 1
name: t
net: c.net.xml
duration_s: 60
step_s: 1.5
ego: {lane: 1}
