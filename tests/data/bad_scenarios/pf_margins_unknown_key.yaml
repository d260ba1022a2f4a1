# expect: ego.driver.pf.margins.ov_m: unknown key
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {margins: {ov_m: 0.3}}
