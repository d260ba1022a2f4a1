# expect: sumo.vehicles[0].events[1].t_s: events must be sorted by t_s
name: t
net: c.net.xml
duration_s: 60
ego:
  lane: 1
sumo:
  routes: flows.rou.xml
  vehicles:
    - id: f.0
      events:
        - {t_s: 5, action: stop, decel_mps2: 3}
        - {t_s: 2, action: resume}
