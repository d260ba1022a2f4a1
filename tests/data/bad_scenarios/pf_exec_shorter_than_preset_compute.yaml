# expect: ego.driver.pf.exec_s: must be >= compute_s (0.1, the full_scale preset's value)
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {exec_s: 0.05}
