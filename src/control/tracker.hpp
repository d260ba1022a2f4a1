#pragma once
// What turns the active plan into the inputs of one control period: the plan's own inputs
// (feed-forward), or a tracking controller, the NMPC (control/nmpc_tracker.hpp). The plan follower
// (src/driver) holds one. Header only, no Ipopt.
#include <string>

#include "control/controllers.hpp"
#include "model/vehicle_model.hpp"
#include "planner/planner.hpp"

namespace pfdrive::control {

struct TrackOutput {
  model::Input u = model::Input::Zero();
  bool solved = true;  // false when the controller fell back
  double solve_ms = 0.0;
  bool solve_ran = true;  // false when nothing was solved this period (a held solution, the feed-forward)
  bool has_prediction = false;
  double predicted_steer_rad = 0.0;  // the controller's predicted steering angle one of its steps ahead
  double predicted_speed_mps = 0.0;
};

class Tracker {
 public:
  virtual ~Tracker() = default;
  virtual std::string name() const = 0;
  virtual TrackOutput track(double t_s, const model::State& measured, const planner::Trajectory& plan) = 0;
};

// The plan's inputs as they are.
class FeedforwardTracker final : public Tracker {
 public:
  std::string name() const override { return std::string(controllerName(ControllerKind::kFeedforward)); }
  TrackOutput track(double t_s, const model::State&, const planner::Trajectory& plan) override {
    TrackOutput out;
    out.u = plan.inputAt(t_s);
    out.solve_ran = false;  // nothing is solved: no solve time to count
    return out;
  }
};

}  // namespace pfdrive::control
