#pragma once
// Runs a planner on the receding-horizon schedule of the paper (Sec. IV-B) and executes its plans.
//
// Every exec_s (Delta-t) of simulated time, at t_c, the follower predicts the ego state at t_c + compute_s
// (delta-t) by running the current plan's inputs through the model, predicts the OVs' obstacle sets from
// what it sees at t_c, and asks the planner for a plan starting at t_c + delta-t. Until then the previous
// plan goes on. A Tracker turns the active plan into the inputs of every control period: the plan's own
// inputs (feed-forward, the default) or a tracking controller (the NMPC).
#include <functional>
#include <map>
#include <memory>
#include <optional>

#include "control/tracker.hpp"
#include "driver/driver.hpp"
#include "planner/common/safety.hpp"
#include "planner/planner.hpp"

namespace pfdrive::driver {

// When and how far ahead the follower plans: the planner's receding horizon (Delta-t, delta-t, T_s of the
// plan and of the obstacle sets, T_f; PfParams is one, for every planner), the loop's step, the margins of
// its own fallback and its monitor.
struct PlanSchedule : planner::RecedingHorizon {
  PlanSchedule() = default;
  PlanSchedule(const planner::RecedingHorizon& horizon, const planner::SafetyMargins& planner_margins,
               double loop_step_s)
      : RecedingHorizon(horizon), sim_step_s(loop_step_s), margins(planner_margins) {}

  double sim_step_s = 0.025;
  // For the follower's own fallback when a planner returns no usable trajectory (the planner's margins).
  planner::SafetyMargins margins;
  // Between cycles, every monitor_period_s the plan being executed is checked against the OVs predicted
  // from what is seen now, over monitor_horizon_s; when its path now meets one (an OV cut in, braked
  // harder than predicted), the next cycle starts at once instead of at the end of Delta-t. 0 = off.
  double monitor_period_s = 0.1;
  double monitor_horizon_s = 2.0;
  double monitor_min_interval_s = 0.3;  // between two early cycles
};

// What the last act() did, for the trace: the plan's reference at t and the tracker's output.
struct StepTracking {
  bool has_plan = false;
  model::State reference = model::State::Zero();
  control::TrackOutput output;
};

// The anytime curve of a run: after the j-th call of a cycle, the mean over cycles of the time spent and of the
// best cost found (over the cycles that had found a plan by then).
struct AnytimeCurve {
  std::vector<double> time_ms_sum;
  std::vector<int> cycles;  // cycles with at least j + 1 calls
  std::vector<double> cost_sum;
  std::vector<int> found;  // of which had a plan after call j
  void add(const std::vector<planner::CostProgress>& progress);
};

struct PlannerStats {
  int cycles = 0;
  int fallbacks = 0;         // cycles whose status was not kOk
  int planner_failures = 0;  // cycles whose planner returned no usable trajectory (the follower fell back)
  int early_cycles = 0;      // cycles started early by the monitor
  int kept_committed = 0;
  int brake_fallbacks = 0;
  long calls = 0;  // Algorithm-2 calls (or planner iterations), summed over cycles
  std::vector<double> plan_time_ms;
  std::vector<double> plan_cost;  // the chosen trajectory's cost C, per cycle
  AnytimeCurve anytime;
  long tracker_failures = 0;
  std::vector<double> track_time_ms;
};

class PlanFollower final : public Driver {
 public:
  using PlanCallback = std::function<void(double t_cycle_s, const planner::PlanResult&)>;

  PlanFollower(const road::Road& road, const model::VehicleParams& vehicle, std::unique_ptr<planner::Planner> planner,
               const PlanSchedule& schedule, const planner::Budget& budget, int preferred_lane,
               double nominal_speed_mps, const prediction::PredictionParams& prediction,
               std::unique_ptr<control::Tracker> tracker = std::make_unique<control::FeedforwardTracker>());
  std::string name() const override { return planner_->name(); }
  model::Input act(const Observation& obs) override;

  void onPlan(PlanCallback cb) { on_plan_ = std::move(cb); }
  const PlannerStats& stats() const { return stats_; }
  // The plan being executed (empty before the first one starts).
  const planner::Trajectory& activePlan() const { return active_; }
  // The plan being executed is the brake fallback (planner::PlanStatus::kFallbackBrake).
  bool brakingInFallback() const { return active_status_ == planner::PlanStatus::kFallbackBrake; }
  const StepTracking& lastStep() const { return last_; }
  std::string trackerName() const { return tracker_->name(); }

 private:
  const road::Road& road_;
  model::VehicleParams vehicle_;
  std::unique_ptr<planner::Planner> planner_;
  PlanSchedule schedule_;
  planner::Budget budget_;
  int preferred_lane_;
  double nominal_speed_;
  prediction::PredictionParams prediction_;
  planner::Trajectory active_;
  std::optional<planner::Trajectory> pending_;
  planner::PlanStatus pending_status_ = planner::PlanStatus::kOk;
  planner::PlanStatus active_status_ = planner::PlanStatus::kOk;
  double next_cycle_s_ = 0.0;
  PlannerStats stats_;
  PlanCallback on_plan_;
  std::unique_ptr<control::Tracker> tracker_;
  StepTracking last_;
  struct SpeedTrack {
    double t_s = 0.0;
    double speed_mps = 0.0;
    double accel_mps2 = 0.0;
  };
  std::map<std::string, SpeedTrack> tracks_;  // per OV: the acceleration estimated from its speeds

  double next_check_s_ = 0.0;
  double next_early_s_ = 0.0;

  void track(const Observation& obs);
  // The OVs as seen now, with the accelerations estimated so far.
  std::vector<prediction::ObstacleState> withAccelerations(const Observation& obs) const;
  // False when the active plan's path meets an OV predicted from this observation.
  bool activePlanStillClear(const Observation& obs) const;

  void cycle(const Observation& obs);
};

}  // namespace pfdrive::driver
