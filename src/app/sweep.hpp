#pragma once
// pfdrive sweep: the safety sweep. Generates randomized episodes on the circuit from a seed
// (scenario/generator.hpp), runs every planner on each with the bench machinery (one process per run,
// jobs, resume, shards), and reports per planner: episodes, collisions and whether the ego was at fault,
// road departures, fallbacks, minimum TTC (sweep.md, sweep.csv).
#include <cstdint>

#include "app/bench.hpp"

namespace pfdrive::app {

struct SweepOptions {
  int episodes = 20;
  std::uint64_t seed = 1;    // of the episode generator, and of every run
  double duration_s = 60.0;  // of every episode
  bool generate_only = false;
  // How the episodes are run (planners, jobs, out_dir, controller, shard, quiet, self, junit): the bench's
  // options, whose scenarios and seeds the sweep sets (its episodes, `seed`). No summary.md: the sweep
  // writes sweep.md. No fcd.xml unless asked (`--fcd`): each episode's YAML reruns it bit for bit.
  BenchOptions bench = [] {
    BenchOptions b;
    b.planners = {"pf"};
    b.out_dir = "sweep";
    b.write_summary = false;
    b.fcd = false;
    b.junit_suite = "pfdrive sweep";
    return b;
  }();
};

// Writes out_dir/episodes/ep_NNNN.yaml (and the net they use), runs them, writes the reports.
// Returns the bench's exit code (benchExitCode): 0 every run met its expectations, 1 one missed, 3 one
// crashed or could not run; 0 with generate_only.
int runSweep(const SweepOptions& o);

}  // namespace pfdrive::app
