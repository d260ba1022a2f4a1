#pragma once
// pfdrive sweep: the safety sweep. Generates randomized episodes on the circuit from a seed
// (scenario/generator.hpp), runs every planner on each with the bench machinery (one process per run,
// jobs, resume, shards), and reports per planner: episodes, collisions and whether the ego was at fault,
// road departures, fallbacks, minimum TTC (sweep.md, sweep.csv).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace pfdrive::app {

struct SweepOptions {
  int episodes = 20;
  std::uint64_t seed = 1;
  std::vector<std::string> planners = {"pf"};
  double duration_s = 60.0;  // of every episode
  int jobs = 1;
  std::optional<std::string> controller;
  int shard_index = 0;
  int shard_count = 1;
  bool generate_only = false;
  bool quiet = false;
  std::filesystem::path out_dir = "sweep";
  std::filesystem::path self;  // the pfdrive binary
  std::optional<std::filesystem::path> junit;  // JUnit XML: one test case per episode and planner
};

// Writes out_dir/episodes/ep_NNNN.yaml (and the net they use), runs them, writes the reports.
// Returns the bench's exit code (benchExitCode): 0 every run met its expectations, 1 one missed, 3 one
// crashed or could not run; 0 with generate_only.
int runSweep(const SweepOptions& o);

}  // namespace pfdrive::app
