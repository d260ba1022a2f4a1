#include "model/vehicle_model.hpp"

#include <algorithm>

namespace pfdrive::model {

namespace {
double finiteOr(double v, double fallback) { return std::isfinite(v) ? v : fallback; }
}  // namespace

Input clampInput(const State& x, const Input& u, double dt, const VehicleLimits& limits) {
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
    rate_lo = std::min(std::max(rate_lo, (-limits.max_steer_rad - x[kDelta]) / dt), rate_hi);
    rate_hi = std::max(rate_lo, std::min(rate_hi, (limits.max_steer_rad - x[kDelta]) / dt));
    a_lo = std::min(a_lo, a_hi);
    rate_lo = std::min(rate_lo, rate_hi);
  }
  Input out;
  out[kAccel] = std::clamp(finiteOr(u[kAccel], 0.0), a_lo, a_hi);
  out[kSteerRate] = std::clamp(finiteOr(u[kSteerRate], 0.0), rate_lo, rate_hi);
  return out;
}

bool isAdmissible(const State& x, const VehicleLimits& limits) {
  constexpr double kTol = 1e-9;
  return x.allFinite() && x[kVx] >= -kTol && x[kVx] <= limits.max_speed_mps + kTol &&
         std::abs(x[kDelta]) <= limits.max_steer_rad + kTol;
}

}  // namespace pfdrive::model
