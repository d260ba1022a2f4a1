# Through a 30 km/h zone (tests/data/nets/speed_zone) at v_nom 14 m/s: the ego slows down to the zone's limit
# before it and picks up speed after it.
name: speed_zone
net: ../nets/speed_zone.net.xml
route: [before, zone, after]
preferred_lane: 0
duration_s: 90
seed: 1
ego:
  lane: 0
  s_m: 10
  speed_mps: 10
  driver:
    name: pf
expectations:
  no_collision: true
  no_road_departure: true
  arrive: true
