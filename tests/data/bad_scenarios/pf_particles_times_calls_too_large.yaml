# expect: ego.driver.pf.particles: particles x budget.calls must be <= 1000000, got 10000 x 10000 = 100000000
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {particles: 10000, budget: {calls: 10000}}
