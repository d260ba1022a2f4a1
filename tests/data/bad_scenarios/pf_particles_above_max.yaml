# expect: ego.driver.pf.particles: must be <= 10000
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {particles: 100000}
