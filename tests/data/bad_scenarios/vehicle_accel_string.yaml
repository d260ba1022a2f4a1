# expect: ego.vehicle.max_accel_mps2: expected a number, got "fast"
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  vehicle: {max_accel_mps2: fast}
