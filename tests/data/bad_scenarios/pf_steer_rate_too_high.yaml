# expect: ego.driver.pf.sigma_steer_rate_deg_s: must be <= 360
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {sigma_steer_rate_deg_s: 400}
