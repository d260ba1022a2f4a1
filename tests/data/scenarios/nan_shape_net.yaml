# A lane shape with a NaN coordinate (east_0): refused before any vehicle reaches SUMO.
name: nan_shape_net
net: ../nets/nan_shape.net.xml
duration_s: 10
ego: {lane: 1}
ovs:
  - {id: ov_a, lane: 0, s_m: 60, speed_mps: 10}
