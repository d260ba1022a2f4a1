# expect: ego.driver.pf.lane_entry.enabled
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {lane_entry: {enabled: maybe}}
