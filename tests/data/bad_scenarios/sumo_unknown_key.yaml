# expect: sumo.route: unknown key
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
sumo:
  route: flows.rou.xml
