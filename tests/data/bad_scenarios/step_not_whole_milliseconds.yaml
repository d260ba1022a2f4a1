# expect: step_s: must be a whole number of milliseconds (SUMO steps by 1 ms), got 0.0125
name: t
net: c.net.xml
duration_s: 60
step_s: 0.0125
ego: {lane: 1}
