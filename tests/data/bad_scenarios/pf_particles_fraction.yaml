# expect: ego.driver.pf.particles: expected an integer, got 50.5
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {particles: 50.5}
