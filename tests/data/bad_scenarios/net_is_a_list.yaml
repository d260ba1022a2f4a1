# expect: net: expected a string, got a list
name: t
net: [a, b]
duration_s: 60
ego: {lane: 1}
