# expect: ego.sensing_range_m: must be > 0
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  sensing_range_m: 0
