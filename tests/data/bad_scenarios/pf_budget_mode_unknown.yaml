# expect: ego.driver.pf.budget.mode: must be one of: deterministic, realtime (got "fast")
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {budget: {mode: fast}}
