# An ego 3.6 m wide on a circuit of 3.5 m lanes.
name: vehicle_wider_than_lane
net: ../../../sumo_nets/circuit2.net.xml
duration_s: 10
ego:
  lane: 1
  vehicle: {width_m: 3.6}
