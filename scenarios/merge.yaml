# On-ramp merge: the ego comes down the ramp of a two-lane motorway (sumo_nets/merge) into SUMO's traffic,
# 1 200 veh/h on the main road and 400 veh/h from the ramp (scenarios/merge.rou.xml). The ramp's lane
# becomes a 250 m acceleration lane that ends: the ego must find a gap and merge before its end, then
# drive to the end of the motorway (status arrived).
name: merge
net: ../sumo_nets/merge.net.xml
route: [ramp, merge, out]
preferred_lane: 1          # the main road's right lane
duration_s: 180
seed: 1
sumo:
  config: merge.sumocfg
ego:
  lane: 0
  s_m: 20
  speed_mps: 14
  depart_s: 60             # the traffic fills the motorway first
  driver:
    name: pf
    pf:
      nominal_speed_mps: 19   # above the traffic's (17 m/s): the acceleration lane is for getting ahead of a car to merge
expectations:
  no_collision: true
  no_road_departure: true
  min_distance_m: 1100     # to the end of the road
