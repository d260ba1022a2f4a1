# The red-light run of test_junctions.cpp with the junction rules off: nothing holds the ego at B1.
name: grid3_no_rules
net: grid3.net.xml
route: [A1B1, B1C1]
preferred_lane: 0
duration_s: 200
seed: 1
sumo:
  config: grid3.sumocfg
ego:
  lane: 0
  s_m: 2.75
  speed_mps: 0
  depart_s: 20
  vehicle: {max_steer_deg: 35, max_steer_rate_deg_s: 25}
  right_of_way: {enabled: false}
  driver:
    name: pf
expectations:
  no_road_departure: true
  arrive: true
