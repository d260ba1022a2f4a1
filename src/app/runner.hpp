#pragma once
// The closed loop: scenario -> SUMO -> observation -> ego driver -> plant -> SUMO, step after step,
// with trace.csv, fcd.xml and metrics.json written to the run directory.
#include <filesystem>
#include <optional>
#include <string>

#include "eval/metrics.hpp"

namespace pfdrive::app {

struct RunOptions {
  std::optional<std::filesystem::path> scenario;  // empty: the embedded default
  std::optional<std::string> planner;             // overrides ego.driver.name
  std::optional<std::uint64_t> seed;              // overrides seed
  std::optional<double> duration_s;               // overrides duration_s
  std::optional<std::filesystem::path> out_dir;   // default runs/<scenario>-<planner>-seed<N>
  std::optional<std::string> controller;          // "nmpc" or "feedforward": overrides ego.driver.controller
  std::optional<std::string> budget;              // "deterministic" or "realtime": overrides ego.driver.pf.budget.mode
  bool particles = false;  // write particles.csv (the PF planner's particles of every cycle)
  bool quiet = false;
  bool gui = false;           // run in sumo-gui with the live view (plan and particles drawn every cycle)
  double gui_delay_ms = 0.0;  // sumo-gui's delay per simulated second [ms] (1000: about real time)
  std::optional<std::filesystem::path> screenshot;  // with gui: a PNG of the view at the end of the run
};

// Exit codes of `pfdrive run`.
enum ExitCode : int { kExitOk = 0, kExitExpectationMissed = 1, kExitBadInput = 2, kExitSimulatorFailure = 3 };

struct RunResult {
  int exit_code = kExitOk;
  std::filesystem::path out_dir;
  eval::RunMetrics metrics;
};

// Runs one scenario. Throws InputError for bad input found before the loop starts; a failure of the
// simulator during the run ends it with kExitSimulatorFailure after writing what was measured.
RunResult runScenario(const RunOptions& options);

// The planners `--planner` accepts.
const std::vector<std::string>& availablePlanners();

}  // namespace pfdrive::app
