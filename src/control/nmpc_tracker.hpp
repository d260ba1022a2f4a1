#pragma once
// NMPC tracker of the planner's trajectory (paper Sec. IV: an NMPC tracks the plan with the plan's
// steering angle and speed as feed-forward). Every control period (25 ms) `track` solves, with Ipopt,
//
//   min over x_0..x_N, u_0..u_{N-1}   sum_j  w_position |p_j - p_ref(t_j)|^2 + w_heading (psi_j - psi_ref)^2
//                                          + w_speed (v_j - v_ref)^2 + w_steer (delta_j - delta_ref)^2
//                                          + w_accel (a_j - a_ref)^2 + w_steer_rate (ddot_j - ddot_ref)^2
//   s.t. x_0 = measured,  x_{j+1} = model::step(x_j, u_j, step_s),  input box (2),  |delta| <= max_steer,
//        0 <= v <= max_speed
//
// with t_j = t + j step_s and the references from plan.stateAt(t_j) / plan.inputAt(t_j), and returns u_0
// (with solve_period_s > control_period_s it solves only that often on an unchanged plan and applies the
// last solution's input at the time in between).
// The solve is warm-started from the previous solution shifted to the new time, primal and dual; a cold
// solve starts from the plan itself. When Ipopt fails, or (real-time mode) runs out of CPU time, the
// tracker applies the previous solution's input at the new time (or, without one, the plan's
// feed-forward input) and counts a failure. Ipopt is included only in the .cpp.
#include <memory>
#include <vector>

#include "control/nmpc_params.hpp"
#include "control/tracker.hpp"
#include "model/vehicle_model.hpp"
#include "planner/planner.hpp"

namespace pfdrive::control {

enum class TrackStatus {
  kSolved,              // Ipopt converged; u is the NMPC's first input
  kHeld,                // no solve this period (solve_period_s): the last solution's input at this time
  kFallbackShifted,     // Ipopt failed: the previous solution's input at this time
  kFallbackFeedforward  // Ipopt failed and no usable previous solution: the plan's input at this time
};
const char* trackStatusName(TrackStatus s);

struct TrackResult {
  model::Input u = model::Input::Zero();  // to apply now; always finite and within limits (model::clampInput)
  TrackStatus status = TrackStatus::kFallbackFeedforward;
  bool warm_started = false;              // the solve started from the shifted previous solution
  int iterations = 0;                     // Ipopt iterations of this call
  double solve_ms = 0.0;                  // wall-clock time of this call
  std::vector<model::State> predicted_x;  // x_0..x_N at t + j step_s (empty on a fallback)
  std::vector<model::Input> predicted_u;  // u_0..u_{N-1}
};

class NmpcTracker final : public Tracker {
 public:
  // Throws std::invalid_argument on bad parameters, std::runtime_error if Ipopt cannot be set up.
  NmpcTracker(const NmpcParams& params, const model::VehicleParams& vehicle);
  ~NmpcTracker();
  NmpcTracker(const NmpcTracker&) = delete;
  NmpcTracker& operator=(const NmpcTracker&) = delete;
  NmpcTracker(NmpcTracker&&) noexcept;
  NmpcTracker& operator=(NmpcTracker&&) noexcept;

  // One control period at time t_s [s] (the plan's clock) from the measured ego state, with everything
  // the solve found.
  TrackResult solve(double t_s, const model::State& measured, const planner::Trajectory& plan);
  // Tracker: solve(), as the plan follower needs it.
  std::string name() const override { return std::string(controllerName(ControllerKind::kNmpc)); }
  TrackOutput track(double t_s, const model::State& measured, const planner::Trajectory& plan) override;
  // Forgets the warm start (the next solve is cold, and no shifted fallback is available).
  void reset();
  // Number of solve() calls that fell back.
  long failures() const;
  // Test hook: the next `calls` solves run Ipopt with max_iter 0, so Ipopt really fails and the fallback
  // path is taken exactly as on a genuine failure.
  void forceFailures(int calls);
  // Test hook: every Ipopt iteration of the next `calls` solves also burns `cpu_s` of CPU time (a slow
  // machine, a loaded core). Without cpu_cap this changes nothing but the solve time.
  void slowSolves(int calls, double cpu_s);
  const NmpcParams& params() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pfdrive::control
