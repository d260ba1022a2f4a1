# An OV 3 m ahead of the ego's centre on its lane: the two overlap at t = 0.
name: ego_overlaps_ov
net: ../../../sumo_nets/circuit2.net.xml
duration_s: 10
ego: {lane: 1, s_m: 10}
ovs:
  - {id: ahead, lane: 1, s_m: 13}
