name: one_lane_net
net: ../nets/circuit1.net.xml
duration_s: 10
preferred_lane: 1
ego: {lane: 0}
