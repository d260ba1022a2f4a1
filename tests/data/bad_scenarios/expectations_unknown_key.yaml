# expect: expectations.max_gap_m: unknown key
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1}
expectations: {max_gap_m: 3}
