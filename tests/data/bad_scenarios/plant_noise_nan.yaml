# expect: ego.plant.noise.position_m: must be finite
name: x
net: n.net.xml
duration_s: 10
ego: {lane: 1, plant: {noise: {position_m: .nan}}}
