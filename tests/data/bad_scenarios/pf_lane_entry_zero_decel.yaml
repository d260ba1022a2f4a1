# expect: ego.driver.pf.lane_entry.ov_decel_mps2: must be > 0
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
  driver:
    pf: {lane_entry: {ov_decel_mps2: 0}}
