#pragma once
// `pfdrive run`: one scenario in closed loop with SUMO (the loop itself: app/closed_loop.hpp), its options,
// exit codes and result; trace.csv, fcd.xml, metrics.json and the rest are written to the run directory.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "eval/metrics.hpp"
#include "planner/registry.hpp"

namespace pfdrive::app {

struct RunOptions {
  std::optional<std::filesystem::path> scenario;  // empty: the embedded default (or sumocfg's)
  // Instead of a scenario: a SUMO configuration, and the ego's route through its net (scenario::sumocfgScenario).
  std::optional<std::filesystem::path> sumocfg;
  std::optional<std::vector<std::string>> ego_route;  // --ego-route's edges, as given (maybe none)
  std::optional<std::string> ego_id;                  // --ego-id: instead of a route, the demand's vehicle to take over
  std::optional<double> ego_speed_mps;                // the ego's v_nom (the lanekeep driver's desired speed) [m/s]
  std::optional<double> ego_depart_s;            // SUMO's time at which the ego enters (the traffic runs before) [s]
  std::optional<std::string> planner;            // overrides ego.driver.name: a planner::kPlanners name
  std::optional<std::uint64_t> seed;             // overrides seed
  std::optional<double> duration_s;              // overrides duration_s
  std::optional<std::filesystem::path> out_dir;  // default runs/<scenario>-<planner>-seed<N>
  std::optional<std::string> controller;         // "nmpc" or "feedforward": overrides ego.driver.controller
  std::optional<std::string> budget;             // a planner::kBudgetModes name: overrides ego.driver.pf.budget.mode
  std::optional<double> budget_calls;            // overrides ego.driver.pf.budget.calls (a whole number)
  std::optional<double> budget_wall_s;           // overrides ego.driver.pf.budget.wall_s [s]
  // The threads of the PF planner's waves of calls (PfParams::calls_per_wave); default 1 in deterministic mode
  // (the bytes are the same on any number), every core in real time.
  std::optional<int> threads;
  bool particles = false;  // write particles.csv (the PF planner's particles of every cycle)
  bool fcd = true;         // SUMO writes fcd.xml (every vehicle, every step)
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

// The planner of the table named `name` on the command line's `option` (--planner, --planners). Throws
// InputError naming the option and the planners there are.
const planner::PlannerInfo& plannerOption(std::string_view option, const std::string& name);
// The budget mode of --budget `name`. Throws InputError naming --budget and the modes there are.
planner::Budget::Kind budgetOption(const std::string& name);

// Runs one scenario in closed loop (app/closed_loop.hpp). Throws InputError for bad input found before the
// loop starts; a failure during the run ends it with kExitSimulatorFailure after writing what was measured
// (trace.csv, metrics.json with status "simulator_error: ...").
RunResult runScenario(const RunOptions& options);

}  // namespace pfdrive::app
