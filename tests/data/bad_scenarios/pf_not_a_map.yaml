# expect: ego.driver.pf: expected a map, got "paper"
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: paper
