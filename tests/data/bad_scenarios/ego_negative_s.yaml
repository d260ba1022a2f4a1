# expect: ego.s_m: must be >= 0
name: t
net: c.net.xml
duration_s: 60
ego: {lane: 1, s_m: -5}
