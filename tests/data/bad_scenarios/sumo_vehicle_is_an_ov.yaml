# expect: sumo.vehicles[0].id: is ovs[0].id, which pfdrive inserts itself
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
ovs:
  - {id: a, lane: 0, s_m: 50}
sumo:
  routes: flows.rou.xml
  vehicles:
    - id: a
      events: [{t_s: 1, action: resume}]
