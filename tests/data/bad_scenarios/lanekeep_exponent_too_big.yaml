# expect: ego.driver.lanekeep.accel_exponent: must be <= 10
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    lanekeep: {accel_exponent: 12}
