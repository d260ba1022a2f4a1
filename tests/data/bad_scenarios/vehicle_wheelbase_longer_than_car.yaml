# expect: ego.vehicle.wheelbase_m: must be < length_m
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  vehicle: {length_m: 2.5}
