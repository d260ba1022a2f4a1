# expect: ego.driver.pf.sigma_speed_mps: must be finite
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {sigma_speed_mps: .nan}
