# expect: ego.driver.pf.budget.wall_s: must be finite
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {budget: {mode: realtime, wall_s: .inf}}
