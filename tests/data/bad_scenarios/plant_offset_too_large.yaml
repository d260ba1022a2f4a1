# expect: ego.plant.steer_offset_deg: must be <= 5
name: x
net: n.net.xml
duration_s: 10
ego: {lane: 1, plant: {steer_offset_deg: 12}}
