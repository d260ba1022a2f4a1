# An OV clear of the ego at the start, teleported onto it at t = 0.
name: ov_teleported_onto_ego
net: ../../../sumo_nets/circuit2.net.xml
duration_s: 10
ego: {lane: 1, s_m: 20}
ovs:
  - id: jumper
    lane: 0
    s_m: 100
    events:
      - {t_s: 0, action: teleport, lane: 1, s_m: 22}
