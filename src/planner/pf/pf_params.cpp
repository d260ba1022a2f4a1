#include "planner/pf/pf_params.hpp"

#include <algorithm>

namespace pfdrive::planner {

PfParams scaled(const PfParams& p, double k) {
  PfParams s = p;
  s.nominal_speed_mps *= k;
  s.sigma_speed_mps *= k;
  s.sigma_lateral_m *= k;
  s.sigma_gap_m *= k;
  s.safety_distance_m *= k;
  s.safety_lateral_m *= k;
  s.sigma_accel_mps2 *= k;
  s.sigma_comfort_accel_mps2 *= k;
  s.lookahead_min_m *= k;
  s.cost_sigma_preferred_lane_m *= k;
  s.margins.road_m *= k;
  s.margins.obstacle_m *= k;
  s.lane_entry.ov_decel_mps2 *= k;
  s.lane_entry.follower_decel_mps2 *= k;
  s.comfort.max_accel_mps2 *= k;
  s.comfort.max_decel_mps2 *= k;
  s.comfort.max_jerk_mps3 *= k;
  s.comfort.max_lat_accel_mps2 *= k;
  s.comfort.max_lat_jerk_mps3 *= k;
  return s;
}

model::VehicleParams planningVehicle(const PfParams& p, model::VehicleParams vehicle) {
  model::VehicleLimits& lim = vehicle.limits;
  lim.max_steer_rate_rad_s *= std::clamp(p.steer_rate_fraction, 0.0, 1.0);
  lim.max_accel_mps2 = std::min(lim.max_accel_mps2, p.comfort.max_accel_mps2);
  lim.max_decel_mps2 = std::min(lim.max_decel_mps2, p.comfort.max_decel_mps2);
  lim.max_lat_accel_mps2 = std::min(lim.max_lat_accel_mps2, p.comfort.max_lat_accel_mps2);
  return vehicle;
}

double lateralReserve(const PfParams& p, const model::VehicleParams& vehicle) {
  return vehicle.limits.max_lat_accel_mps2 * std::clamp(p.lateral_accel_fraction, 0.0, 1.0);
}

PfParams fullScalePreset() { return PfParams{}; }

PfParams paperPreset() { return scaled(fullScalePreset(), 1.0 / 18.0); }

}  // namespace pfdrive::planner
