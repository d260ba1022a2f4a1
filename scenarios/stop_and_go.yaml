# A stop-and-go wave: a platoon in each lane ahead of the ego; the front OV of each brakes to standstill,
# the ones behind it follow one after another, and they drive off again in the same order. The ego
# must stop behind the wave and go again with it, twice.
name: stop_and_go
net: ../sumo_nets/circuit2.net.xml
route: [bottom, east, top, west]
preferred_lane: 1
duration_s: 150
step_s: 0.025
seed: 1

ego:
  lane: 1
  s_m: 0
  speed_mps: 10
  plant:
    steer_time_constant_s: 0.1
    speed_time_constant_s: 0.3
    steer_offset_deg: 0.3
    noise: {position_m: 0.02, heading_deg: 0.1, speed_mps: 0.02, steer_deg: 0.05}
  driver:
    name: pf

ovs:
  # Inner lane platoon, front first.
  - id: in3
    lane: 1
    s_m: 110
    speed_mps: 10
    events:
      - {t_s: 20, action: stop, decel_mps2: 3.0}
      - {t_s: 32, action: resume}
      - {t_s: 80, action: stop, decel_mps2: 3.0}
      - {t_s: 92, action: resume}
  - id: in2
    lane: 1
    s_m: 85
    speed_mps: 10
    events:
      - {t_s: 21, action: stop, decel_mps2: 3.0}
      - {t_s: 34, action: resume}
      - {t_s: 81, action: stop, decel_mps2: 3.0}
      - {t_s: 94, action: resume}
  - id: in1
    lane: 1
    s_m: 60
    speed_mps: 10
    events:
      - {t_s: 22, action: stop, decel_mps2: 3.0}
      - {t_s: 36, action: resume}
      - {t_s: 82, action: stop, decel_mps2: 3.0}
      - {t_s: 96, action: resume}
  - id: in0
    lane: 1
    s_m: 35
    speed_mps: 10
    events:
      - {t_s: 23, action: stop, decel_mps2: 3.0}
      - {t_s: 38, action: resume}
      - {t_s: 83, action: stop, decel_mps2: 3.0}
      - {t_s: 98, action: resume}
  # Outer lane platoon, staggered so that the outer lane is no way round the wave.
  - id: out2
    lane: 0
    s_m: 100
    speed_mps: 10
    events:
      - {t_s: 20.5, action: stop, decel_mps2: 3.0}
      - {t_s: 33, action: resume}
      - {t_s: 80.5, action: stop, decel_mps2: 3.0}
      - {t_s: 93, action: resume}
  - id: out1
    lane: 0
    s_m: 73
    speed_mps: 10
    events:
      - {t_s: 21.5, action: stop, decel_mps2: 3.0}
      - {t_s: 35, action: resume}
      - {t_s: 81.5, action: stop, decel_mps2: 3.0}
      - {t_s: 95, action: resume}
  - id: out0
    lane: 0
    s_m: 46
    speed_mps: 10
    events:
      - {t_s: 22.5, action: stop, decel_mps2: 3.0}
      - {t_s: 37, action: resume}
      - {t_s: 82.5, action: stop, decel_mps2: 3.0}
      - {t_s: 97, action: resume}

expectations:
  no_collision: true
  no_road_departure: true
  min_gap_m: 0.5
  min_mean_speed_mps: 5
