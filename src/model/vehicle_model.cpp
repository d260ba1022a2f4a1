#include "model/vehicle_model.hpp"

#include <algorithm>

namespace pfdrive::model {

Input clampInput(const State& x, const Input& u, double dt, const VehicleParams& p) {
  Input out = u;
  if (dt > 0.0) {
    clampInputOf(x[kVx], x[kDelta], &out[kAccel], &out[kSteerRate], dt, p.limits, p.geometry.wheelbase_m);
    return out;
  }
  const VehicleLimits& limits = p.limits;
  out[kAccel] = std::clamp(lanes::finiteOr(u[kAccel], 0.0), -limits.max_decel_mps2, limits.max_accel_mps2);
  out[kSteerRate] =
      std::clamp(lanes::finiteOr(u[kSteerRate], 0.0), -limits.max_steer_rate_rad_s, limits.max_steer_rate_rad_s);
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
