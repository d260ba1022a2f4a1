# expect: ego.speed_mps: must be <= vehicle.max_speed_mps (20)
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1, speed_mps: 1e300}
