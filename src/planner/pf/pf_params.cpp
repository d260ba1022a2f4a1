#include "planner/pf/pf_params.hpp"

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
  s.lookahead_min_m *= k;
  s.cost_sigma_preferred_lane_m *= k;
  s.margins.road_m *= k;
  s.margins.obstacle_m *= k;
  s.lane_entry.ov_decel_mps2 *= k;
  s.lane_entry.follower_decel_mps2 *= k;
  return s;
}

PfParams fullScalePreset() { return PfParams{}; }

PfParams paperPreset() { return scaled(fullScalePreset(), 1.0 / 18.0); }

}  // namespace pfdrive::planner
