# expect: sumo: must name a config, routes or additional files
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
sumo: {}
