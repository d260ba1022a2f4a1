# expect: sumo.routes: must name at least one file
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
sumo:
  routes: []
