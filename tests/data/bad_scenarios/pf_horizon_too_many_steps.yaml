# expect: ego.driver.pf.horizon_s: horizon_s / step_s must be <= 100 steps, got 60 / 0.01 = 6000
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {horizon_s: 60, step_s: 0.01}
