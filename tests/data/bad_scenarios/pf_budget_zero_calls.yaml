# expect: ego.driver.pf.budget.calls: must be >= 1
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {budget: {calls: 0}}
