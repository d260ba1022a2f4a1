# expect: ego.lane: required key is missing
name: t
net: c.net.xml
duration_s: 60
ego: {s_m: 10}
