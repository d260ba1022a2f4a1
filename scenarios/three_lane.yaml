# Three lanes, the middle one preferred. Twice a slow OV blocks the middle lane with a second slow OV
# beside it: first on the right (the ego must overtake on the left: CLL, then CLR back), then on the
# left (the ego must overtake on the right: CLR, then CLL back).
name: three_lane
net: ../sumo_nets/circuit3.net.xml
route: [bottom, east, top, west]
preferred_lane: 1          # the middle lane
duration_s: 150
step_s: 0.025
seed: 1

ego:
  lane: 1
  s_m: 0
  speed_mps: 12
  plant:
    steer_time_constant_s: 0.1
    speed_time_constant_s: 0.3
    steer_offset_deg: 0.3
    noise: {position_m: 0.02, heading_deg: 0.1, speed_mps: 0.02, steer_deg: 0.05}
  driver:
    name: pf

ovs:
  # First block: middle and right lane, slow; the left lane is free.
  - id: mid_a
    lane: 1
    s_m: 60
    speed_mps: 7
  - id: right_a
    lane: 0
    s_m: 55
    speed_mps: 7
  # Second block, half a lap ahead: middle and left lane, slow; the right lane is free.
  - id: mid_b
    lane: 1
    s_m: 420
    speed_mps: 8
  - id: left_b
    lane: 2
    s_m: 415
    speed_mps: 8

expectations:
  no_collision: true
  no_road_departure: true
  min_lane_changes: 4
  min_mean_speed_mps: 10
