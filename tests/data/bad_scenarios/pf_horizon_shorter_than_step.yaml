# expect: ego.driver.pf.horizon_s: must be >= step_s (0.5)
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {step_s: 0.5, horizon_s: 0.3}
