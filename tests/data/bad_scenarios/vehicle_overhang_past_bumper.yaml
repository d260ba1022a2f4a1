# expect: ego.vehicle.rear_overhang_m: rear_overhang_m + wheelbase_m must be <= length_m
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  vehicle: {length_m: 4.5, wheelbase_m: 2.7, rear_overhang_m: 2}
