#include "app/fault_injection.hpp"

#include <algorithm>
#include <stdexcept>

namespace pfdrive::app {

namespace {
constexpr double kTimeEps = 1e-9;
}  // namespace

TimeWindows faultWindows(const scenario::Scenario& s, scenario::FaultKind kind) {
  TimeWindows out;
  for (const scenario::Fault& f : s.faults) {
    if (f.kind == kind) out.emplace_back(f.t_s, f.t_s + f.duration_s);
  }
  return out;
}

bool inWindow(const TimeWindows& windows, double t_s) {
  return std::any_of(windows.begin(), windows.end(),
                     [t_s](const auto& w) { return t_s + kTimeEps >= w.first && t_s < w.second - kTimeEps; });
}

planner::PlanResult SilencedPlanner::plan(const planner::PlanningProblem& problem) {
  if (inWindow(silent_, problem.t0_s)) return {};
  return inner_->plan(problem);
}

control::TrackOutput FaultyNmpc::track(double t_s, const model::State& measured, const planner::Trajectory& plan) {
  if (inWindow(failing_, t_s)) nmpc_->forceFailures(1);
  if (inWindow(slow_, t_s)) nmpc_->slowSolves(1, 2.0 * nmpc_->params().max_cpu_s);
  return nmpc_->track(t_s, measured, plan);
}

std::unique_ptr<control::Tracker> makeTracker(const std::string& controller, const scenario::Scenario& s) {
  const control::ControllerInfo* info = control::findController(controller);
  if (info == nullptr) throw std::invalid_argument("makeTracker: no controller \"" + controller + "\"");
  if (info->kind == control::ControllerKind::kFeedforward) return std::make_unique<control::FeedforwardTracker>();
  control::NmpcParams np = s.ego.driver.nmpc;
  np.control_period_s = s.step_s;
  // Only a real-time run caps a solve's CPU time; a deterministic one is bounded by iterations alone.
  np.cpu_cap = s.ego.driver.pf.budget.kind == planner::Budget::Kind::kRealTime;
  auto nmpc = std::make_unique<control::NmpcTracker>(np, s.ego.vehicle);
  TimeWindows failing = faultWindows(s, scenario::FaultKind::kNmpcFail);
  TimeWindows slow = faultWindows(s, scenario::FaultKind::kNmpcSlow);
  if (failing.empty() && slow.empty()) return nmpc;
  return std::make_unique<FaultyNmpc>(std::move(nmpc), std::move(failing), std::move(slow));
}

}  // namespace pfdrive::app
