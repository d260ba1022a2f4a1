# expect: ego.vehicle.max_steer_deg: must be < 90
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  vehicle: {max_steer_deg: 90}
