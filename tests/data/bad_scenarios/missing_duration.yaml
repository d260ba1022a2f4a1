# expect: duration_s: required key is missing
name: t
net: c.net.xml
ego: {lane: 1}
