# expect: ego.driver.pf.lateral_accel_fraction: must be <= 1
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {lateral_accel_fraction: 1.5}
