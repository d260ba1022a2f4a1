#pragma once
// Randomized traffic for the safety sweep (`pfdrive sweep`): from a seed, episodes on the circuit with a
// random number of OVs, start gaps, speeds, braking to standstill, speed changes and cut-ins, every value
// drawn within the documented physical bounds below. An episode is scenario YAML, loaded by the same
// strict loader as a hand-written file, so what runs is exactly what is written down.
#include <cstdint>
#include <string>
#include <vector>

namespace pfdrive::scenario {

// The bounds of the randomized variants (README, "Safety sweep").
struct EpisodeBounds {
  int min_ovs = 2;
  int max_ovs = 8;
  double min_start_gap_m = 15.0;   // arc length between two vehicles starting in the same lane ...
  double start_headway_s = 1.5;    // ... plus this much time at the speed of the one behind
  double ego_free_ahead_m = 30.0;  // no OV starts closer than this ahead of the ego in its lane
  double min_speed_mps = 4.0;      // OV start and cruise speeds
  double max_speed_mps = 13.0;
  double ov_max_speed_mps = 15.0;    // the OVs' vType limit
  double min_stop_decel_mps2 = 2.0;  // braking to standstill: comfortable ...
  double max_stop_decel_mps2 = 6.0;  // ... to hard (a car's emergency braking is about 8-9 m/s^2)
  double min_stop_hold_s = 3.0;      // how long an OV stands before it resumes
  double max_stop_hold_s = 15.0;
  int max_events_per_ov = 3;        // stops, speed changes and cut-ins
  double first_event_s = 5.0;       // no event before this time, none in the last 5 s
  double cut_in_probability = 0.3;  // of an event being a lane change into the other lane
};

struct EpisodeSpec {
  std::uint64_t sweep_seed = 1;
  int index = 0;  // episode number within the sweep
  double duration_s = 60.0;
  double circuit_length_m = 0.0;  // of the net's reference line
  int lanes = 2;
  int preferred_lane = 1;
  std::string net;                 // as written into the YAML (relative to the episode file)
  std::vector<std::string> route;  // the circuit's edges in driving order
  std::string planner = "pf";      // ego.driver.name
};

// The YAML of one episode; the same spec gives the same bytes.
std::string generateEpisode(const EpisodeSpec& spec, const EpisodeBounds& bounds = {});

}  // namespace pfdrive::scenario
