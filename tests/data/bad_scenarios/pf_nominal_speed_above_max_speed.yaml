# expect: ego.driver.pf.nominal_speed_mps: must be <= ego.vehicle.max_speed_mps (10)
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  vehicle: {max_speed_mps: 10}
  driver:
    pf: {nominal_speed_mps: 12}
