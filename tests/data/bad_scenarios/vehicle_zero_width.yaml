# expect: ego.vehicle.width_m: must be > 0
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  vehicle: {width_m: 0}
