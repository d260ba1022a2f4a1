# expect: seed: must be >= 0
name: t
net: c.net.xml
duration_s: 60
seed: -3
ego: {lane: 1}
