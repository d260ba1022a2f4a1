# The sumo driver asked for a vType that the scenario's SUMO demand does not define.
name: sumo_driver_unknown_type
net: ../../../sumo_nets/open2.net.xml
route: [in, curve, out]
duration_s: 10
ego:
  lane: 0
  driver:
    name: sumo
    sumo: {type: no_such_type}
