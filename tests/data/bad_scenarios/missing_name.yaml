# expect: name: required key is missing
net: c.net.xml
duration_s: 60
ego: {lane: 1}
