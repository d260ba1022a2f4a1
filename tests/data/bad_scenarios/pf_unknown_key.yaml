# expect: ego.driver.pf.particle: unknown key
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {particle: 50}
