# The ego takes over a car of SUMO's demand on the open road: cars.3 of the flow in open2_flows.rou.xml,
# where and when SUMO departs it (at 21 s, 9 m/s, in a lane the flow chose). The car ahead of it, cars.2,
# stops for a while: the ego passes it.
name: takeover
net: ../../../sumo_nets/open2.net.xml
duration_s: 120
seed: 1
ego:
  sumo_id: cars.3
  driver:
    name: pf
sumo:
  routes: [../demand/open2_flows.rou.xml]
  vehicles:
    - id: cars.2
      events:
        - {t_s: 2, action: stop, decel_mps2: 3}
        - {t_s: 30, action: resume}
expectations:
  no_collision: true
  no_road_departure: true
  arrive: true
