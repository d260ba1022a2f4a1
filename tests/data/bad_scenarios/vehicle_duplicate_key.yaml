# expect: ego.vehicle.length_m: duplicate key
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  vehicle:
    length_m: 4.5
    width_m: 1.8
    length_m: 5
