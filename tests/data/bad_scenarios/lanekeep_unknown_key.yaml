# expect: ego.driver.lanekeep.desired_speed: unknown key
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    lanekeep: {desired_speed: 15}
