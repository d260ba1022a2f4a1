# expect: ego.plant.lag_s: unknown key
name: x
net: n.net.xml
duration_s: 10
ego: {lane: 1, plant: {lag_s: 0.1}}
