#include "app/runner.hpp"

#include <exception>
#include <string>

#include <spdlog/spdlog.h>

#include "app/closed_loop.hpp"
#include "common/errors.hpp"

namespace pfdrive::app {

const planner::PlannerInfo& plannerOption(std::string_view option, const std::string& name) {
  const planner::PlannerInfo* p = planner::findPlanner(name);
  if (!p) {
    throw InputError(std::string(option) + ": unknown planner \"" + name +
                     "\" (available: " + planner::joinedNames(planner::kPlanners) + ")");
  }
  return *p;
}

planner::Budget::Kind budgetOption(const std::string& name) {
  const planner::BudgetModeInfo* mode = planner::findBudgetMode(name);
  if (!mode) {
    throw InputError("--budget: must be " + planner::joinedNames(planner::kBudgetModes, " or ") + ", got \"" + name +
                     "\"");
  }
  return mode->kind;
}

RunResult runScenario(const RunOptions& options) {
  // Before anything can fail: a bad scenario must not leave an earlier run's success in --out.
  if (options.out_dir) clearRunOutputs(*options.out_dir);
  ClosedLoop loop(options);
  std::string status;
  try {
    status = loop.run();
  } catch (const std::exception& e) {
    // SUMO failed or lost the ego (or something else went wrong mid-run): keep what was measured.
    spdlog::error("{}", e.what());
    const bool simulator = dynamic_cast<const SimulatorError*>(&e) != nullptr;
    return loop.finish(std::string(simulator ? "simulator_error: " : "error: ") + e.what());
  }
  return loop.finish(status);
}

}  // namespace pfdrive::app
