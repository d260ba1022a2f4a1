# Lane drop: three lanes become two after 600 m of sumo_nets/lane_drop, the right one ends; 1 600 veh/h of
# SUMO's traffic (scenarios/lane_drop.rou.xml). The ego starts in the right lane and must change left
# into the traffic before the lane ends, then drive to the end of the road (status arrived).
name: lane_drop
net: ../sumo_nets/lane_drop.net.xml
route: [three, two]
preferred_lane: 0          # the right lane: where it ends, the lane left of it
duration_s: 180
seed: 1
sumo:
  config: lane_drop.sumocfg
ego:
  lane: 0
  s_m: 20
  speed_mps: 14
  depart_s: 60             # the traffic fills the road first
  driver:
    name: pf
    pf:
      nominal_speed_mps: 17   # the traffic's speed
expectations:
  no_collision: true
  no_road_departure: true
  min_distance_m: 1100     # to the end of the road
