# expect: route[2]: duplicate edge "east"
name: t
net: c.net.xml
duration_s: 60
route: [bottom, east, east, west]
ego: {lane: 1}
