# expect: ego.driver.pf.step_s: must be > 0
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {step_s: -0.3}
