#pragma once
// Fault injection into a run (the scenario's `faults:`; README, "Faults"): a planner that says nothing,
// an NMPC whose solves fail or run slowly, inside the time windows the scenario names. The kinds that end
// the run (remove_ego, sumo_error) act on the SUMO bridge in the loop itself.
#include <memory>
#include <utility>
#include <vector>

#include "control/nmpc_tracker.hpp"
#include "planner/planner.hpp"
#include "scenario/scenario.hpp"

namespace pfdrive::app {

// [start, end) of a fault that lasts [s].
using TimeWindows = std::vector<std::pair<double, double>>;

// The windows [t_s, t_s + duration_s) of the scenario's faults of one kind.
TimeWindows faultWindows(const scenario::Scenario& s, scenario::FaultKind kind);
bool inWindow(const TimeWindows& windows, double t_s);

// planner_silent: returns nothing while a plan would start inside one of the windows.
class SilencedPlanner final : public planner::Planner {
 public:
  SilencedPlanner(std::unique_ptr<planner::Planner> inner, TimeWindows silent)
      : inner_(std::move(inner)), silent_(std::move(silent)) {}
  std::string name() const override { return inner_->name(); }
  planner::PlanResult plan(const planner::PlanningProblem& problem) override;
  void clear() override { inner_->clear(); }

 private:
  std::unique_ptr<planner::Planner> inner_;
  TimeWindows silent_;
};

// nmpc_fail and nmpc_slow: the NMPC, with its solves inside `failing` made to fail (Ipopt stopped before
// its first iteration) and those inside `slow` made to burn twice the CPU cap per Ipopt iteration.
class FaultyNmpc final : public control::Tracker {
 public:
  FaultyNmpc(std::unique_ptr<control::NmpcTracker> nmpc, TimeWindows failing, TimeWindows slow)
      : nmpc_(std::move(nmpc)), failing_(std::move(failing)), slow_(std::move(slow)) {}
  std::string name() const override { return nmpc_->name(); }
  control::TrackOutput track(double t_s, const model::State& measured, const planner::Trajectory& plan) override;

 private:
  std::unique_ptr<control::NmpcTracker> nmpc_;
  TimeWindows failing_;
  TimeWindows slow_;
};

// The tracker a run uses: "nmpc" (wrapped in FaultyNmpc when the scenario injects NMPC faults) or
// "feedforward".
std::unique_ptr<control::Tracker> makeTracker(const std::string& controller, const scenario::Scenario& s);

}  // namespace pfdrive::app
