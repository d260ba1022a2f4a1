# expect: ego.driver.pf.compute_s: must be <= exec_s (0.5)
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {exec_s: 0.5, compute_s: 0.6}
