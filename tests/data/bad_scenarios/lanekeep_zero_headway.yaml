# expect: ego.driver.lanekeep.time_headway_s: must be > 0
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    lanekeep: {time_headway_s: 0}
