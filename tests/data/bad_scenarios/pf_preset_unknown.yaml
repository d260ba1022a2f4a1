# expect: ego.driver.pf.preset: must be one of: full_scale, paper (got "half")
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {preset: half}
