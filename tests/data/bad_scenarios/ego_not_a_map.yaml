# expect: ego: expected a map, got a list
name: t
net: c.net.xml
duration_s: 60
ego: [1, 0, 12]
