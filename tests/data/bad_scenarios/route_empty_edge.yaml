# expect: route[1]: must not be empty
name: t
net: c.net.xml
duration_s: 60
route: [bottom, '', top]
ego: {lane: 1}
