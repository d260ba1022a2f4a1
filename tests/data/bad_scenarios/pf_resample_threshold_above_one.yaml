# expect: ego.driver.pf.resample_threshold: must be <= 1
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {resample_threshold: 1.5}
