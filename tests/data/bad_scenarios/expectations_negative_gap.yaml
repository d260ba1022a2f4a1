# expect: expectations.min_gap_m: must be >= 0
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
expectations: {min_gap_m: -0.5}
