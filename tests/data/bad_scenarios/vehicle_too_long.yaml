# expect: ego.vehicle.length_m: must be <= 20
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  vehicle: {length_m: 25}
