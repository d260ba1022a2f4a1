# expect: ego.speed_mps: must be <= vehicle.max_speed_mps (15)
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  speed_mps: 16
  vehicle: {max_speed_mps: 15}
