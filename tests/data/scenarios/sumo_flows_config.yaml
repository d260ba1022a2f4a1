# The traffic of sumo_flows.yaml, from a .sumocfg that names its route file (and a step pfdrive replaces).
name: sumo_flows_config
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
  config: ../demand/circuit2_flows.sumocfg
expectations:
  no_collision: true
  no_road_departure: true
