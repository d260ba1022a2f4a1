# expect: sumo.vehicles[1].id: duplicate id "f.0" (also sumo.vehicles[0].id)
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
sumo:
  routes: flows.rou.xml
  vehicles:
    - {id: f.0, events: [{t_s: 1, action: resume}]}
    - {id: f.0, events: [{t_s: 2, action: resume}]}
