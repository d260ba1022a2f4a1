# expect: expectations.max_lane_changes: must be >= min_lane_changes (3)
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
expectations: {min_lane_changes: 3, max_lane_changes: 2}
