#include "model/plant.hpp"

#include <algorithm>
#include <cmath>

namespace pfdrive::model {

namespace {
// Exact response of a first-order lag with time constant tau over dt: y += (target - y) (1 - e^(-dt/tau)).
double lag(double y, double target, double tau, double dt) {
  if (tau <= 0.0) return target;
  return y + (target - y) * (1.0 - std::exp(-dt / tau));
}
}  // namespace

Plant::Plant(const VehicleParams& params, const PlantMismatch& mismatch, const State& start, std::uint64_t seed)
    : p_(params),
      m_(mismatch),
      x_(start),
      delta_cmd_(start[kDelta] - mismatch.steer_offset_rad),
      v_cmd_(start[kVx]),
      rng_(seed) {
  measure();
}

void Plant::step(const Input& u, double dt) {
  if (!m_.any()) {
    // No mismatch: exactly the planner's model.
    x_ = model::step(x_, clampInput(x_, u, dt, p_), dt, p_);
    measured_ = x_;
    return;
  }
  // The command follows the inputs within the limits; the actuators follow the command with a lag.
  State cmd = x_;
  cmd[kDelta] = delta_cmd_;
  cmd[kVx] = v_cmd_;
  const Input uc = clampInput(cmd, u, dt, p_);
  delta_cmd_ += uc[kSteerRate] * dt;
  v_cmd_ += uc[kAccel] * dt;
  // The wheels follow the command plus the actuator's offset with a lag; the state holds the angle the
  // wheels really have (what a steering-angle sensor reads).
  const double delta_next = lag(x_[kDelta], delta_cmd_ + m_.steer_offset_rad, m_.steer_time_constant_s, dt);
  const double v_next = std::max(0.0, lag(x_[kVx], v_cmd_, m_.speed_time_constant_s, dt));
  // The kinematics of the model with the inputs that reach the lagged delta and v at the end of the step.
  Input eff;
  eff[kAccel] = (v_next - x_[kVx]) / dt;
  eff[kSteerRate] = (delta_next - x_[kDelta]) / dt;
  State next = model::step(x_, eff, dt, p_);
  next[kDelta] = delta_next;
  next[kVx] = v_next;
  x_ = next;
  measure();
}

void Plant::measure() {
  measured_ = x_;
  if (!m_.noisy()) return;
  std::normal_distribution<double> n(0.0, 1.0);
  measured_[kPX] += m_.noise_position_m * n(rng_);
  measured_[kPY] += m_.noise_position_m * n(rng_);
  measured_[kPsi] += m_.noise_heading_rad * n(rng_);
  measured_[kVx] = std::max(0.0, measured_[kVx] + m_.noise_speed_mps * n(rng_));
  measured_[kDelta] += m_.noise_steer_rad * n(rng_);
}

}  // namespace pfdrive::model
