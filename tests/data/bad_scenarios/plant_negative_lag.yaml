# expect: ego.plant.steer_time_constant_s: must be >= 0
name: x
net: n.net.xml
duration_s: 10
ego: {lane: 1, plant: {steer_time_constant_s: -0.1}}
