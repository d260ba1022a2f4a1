#include "model/vehicle_model.hpp"

#include <algorithm>

namespace pfdrive::model {

namespace {
double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }
}  // namespace

double steerLimit(double v, const VehicleLimits& limits, double wheelbase_m) {
  const double v_sq = v * v;
  if (v_sq <= 1e-9) return limits.max_steer_rad;
  return std::min(limits.max_steer_rad, std::atan(limits.max_lat_accel_mps2 * wheelbase_m / v_sq));
}

Input clampInput(const State& x, const Input& u, double dt, const VehicleParams& p) {
  const VehicleLimits& limits = p.limits;
  double a_lo = -limits.max_decel_mps2;
  double a_hi = limits.max_accel_mps2;
  double rate_lo = -limits.max_steer_rate_rad_s;
  double rate_hi = limits.max_steer_rate_rad_s;
  if (dt > 0.0) {
    // Keep vx in [0, max_speed] and delta in [-max_steer, max_steer] at the end of the step. A state
    // already outside a limit is steered back as fast as the box allows: the raised lower bounds are
    // capped at the box's upper limits (else v < 0 or delta < -max would demand more than the box).
    a_lo = std::min(std::max(a_lo, -x[kVx] / dt), a_hi);
    a_hi = std::max(a_lo, std::min(a_hi, (limits.max_speed_mps - x[kVx]) / dt));
    // The steering limit at the speed the step ends with at the most (the tighter one).
    const double a_req = std::clamp(finiteOr(u[kAccel], 0.0), a_lo, a_hi);
    const double max_steer = steerLimit(std::max(x[kVx], x[kVx] + a_req * dt), p);
    rate_lo = std::min(std::max(rate_lo, (-max_steer - x[kDelta]) / dt), rate_hi);
    rate_hi = std::max(rate_lo, std::min(rate_hi, (max_steer - x[kDelta]) / dt));
    a_lo = std::min(a_lo, a_hi);
    rate_lo = std::min(rate_lo, rate_hi);
  }
  Input out;
  out[kAccel] = std::clamp(finiteOr(u[kAccel], 0.0), a_lo, a_hi);
  out[kSteerRate] = std::clamp(finiteOr(u[kSteerRate], 0.0), rate_lo, rate_hi);
  return out;
}

bool isAdmissible(const State& x, const VehicleParams& p) {
  constexpr double kTol = 1e-9;
  // The lateral limit with a margin: a state reached while slowing may sit just above it.
  constexpr double kLatTol = 1.05;
  return x.allFinite() && x[kVx] >= -kTol && x[kVx] <= p.limits.max_speed_mps + kTol &&
         std::abs(x[kDelta]) <= p.limits.max_steer_rad + kTol &&
         std::abs(x[kDelta]) <= kLatTol * steerLimit(x[kVx], p) + kTol;
}

}  // namespace pfdrive::model
