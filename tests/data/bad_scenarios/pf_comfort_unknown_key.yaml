# expect: ego.driver.pf.comfort.max_jerk: unknown key
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {comfort: {max_jerk: 2}}
