name: lane_missing
net: ../../../sumo_nets/circuit2.net.xml
duration_s: 10
ego: {lane: 1}
ovs:
  - {id: x, lane: 2, s_m: 100}
