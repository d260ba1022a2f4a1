# expect: ego.vehicle.max_steer_rate_deg_s: must be <= 360
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  vehicle: {max_steer_rate_deg_s: 400}
