# SUMO's demand that cannot be used: exit 2 naming the file and the key, with SUMO's reason when it has one.
name: sumo_unknown_edge
net: ../../../sumo_nets/circuit2.net.xml
duration_s: 5
ego:
  lane: 1
  speed_mps: 10
sumo:
  routes: ../demand/unknown_edge.rou.xml
