# expect: ego.driver.pf.comfort.max_jerk_mps3: must be > 0
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {comfort: {max_jerk_mps3: 0}}
