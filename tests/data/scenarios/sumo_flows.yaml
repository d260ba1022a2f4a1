# The ego in SUMO's own traffic: a route file with a flow of slow cars and trucks (a vTypeDistribution),
# driven by SUMO's models, the first of which stops for a while; the ego sees them only within 60 m.
name: sumo_flows
net: ../../../sumo_nets/circuit2.net.xml
preferred_lane: 1
duration_s: 60
seed: 2
ego:
  lane: 1
  s_m: 0
  speed_mps: 12
  sensing_range_m: 60
  driver:
    name: pf
sumo:
  routes: ../demand/circuit2_flows.rou.xml
  # Events for a vehicle of the flow, by SUMO's id: the first one stops for a while.
  vehicles:
    - id: slow.0
      events:
        - {t_s: 10, action: stop, decel_mps2: 3.0}
        - {t_s: 20, action: resume}
expectations:
  no_collision: true
  no_road_departure: true
