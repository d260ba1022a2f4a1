name: one_lane_net
net: ../nets/circuit1.net.xml
duration_s: 10
ego: {lane: 0}
