# expect: route: expected a list, got "bottom"
name: t
net: c.net.xml
duration_s: 60
route: bottom
ego: {lane: 1}
