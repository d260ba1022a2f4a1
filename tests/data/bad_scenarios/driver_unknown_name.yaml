# expect: ego.driver.name: must be one of: lanekeep, pf, rrt, sst, rrtstar
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver: {name: mpc}
