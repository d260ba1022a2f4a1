# expect: seed: must be <= 2147483647
name: t
net: c.net.xml
duration_s: 60
seed: 4294967296
ego: {lane: 1}
