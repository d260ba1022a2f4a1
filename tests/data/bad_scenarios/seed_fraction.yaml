# expect: seed: expected an integer, got 2.5
name: t
net: c.net.xml
duration_s: 60
seed: 2.5
ego: {lane: 1}
