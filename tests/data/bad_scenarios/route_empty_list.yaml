# expect: route: must not be empty
name: t
net: c.net.xml
route: []
duration_s: 60
ego: {lane: 1}
