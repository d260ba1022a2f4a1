# An OV placed on the lane drop's right lane (road lane 0) at s = 700 m, where that lane has ended.
name: ov_lane_ended
net: ../../../sumo_nets/lane_drop.net.xml
route: [three, two]
duration_s: 10
ego:
  lane: 1
  s_m: 20
ovs:
  - id: lost
    lane: 0
    s_m: 700
