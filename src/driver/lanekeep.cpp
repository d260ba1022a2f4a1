#include "driver/lanekeep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pfdrive::driver {

namespace {
// How far ahead the curvature feed-forward looks, in seconds of travel.
constexpr double kPreviewS = 0.0;
}  // namespace

LaneKeep::LaneKeep(const road::Road& road, const model::VehicleParams& vehicle,
                   const scenario::LanekeepParams& params, int preferred_lane)
    : road_(road),
      vehicle_(vehicle),
      params_(params),
      lane_(std::clamp(preferred_lane, 0, road.laneCount() - 1)) {}

double LaneKeep::freeRoadAccel(double v) const {
  const double v0 = std::min(params_.desired_speed_mps, vehicle_.limits.max_speed_mps);
  return vehicle_.limits.max_accel_mps2 * (1.0 - std::pow(std::max(v, 0.0) / v0, params_.accel_exponent));
}

double LaneKeep::idmAccel(double v, double gap_m, double lead_speed_mps) const {
  const double a_max = vehicle_.limits.max_accel_mps2;
  const double s_star = params_.min_gap_m +
                        std::max(0.0, v * params_.time_headway_s +
                                          v * (v - lead_speed_mps) / (2.0 * std::sqrt(a_max * params_.comfort_decel_mps2)));
  const double gap = std::max(gap_m, 0.1);
  return freeRoadAccel(v) - a_max * (s_star / gap) * (s_star / gap);
}

model::Input LaneKeep::act(const Observation& obs) {
  const model::State& x = obs.ego;
  const model::VehicleGeometry& g = vehicle_.geometry;
  const double psi = x[model::kPsi];
  const double v = x[model::kVx];
  const geometry::Vec2 heading(std::cos(psi), std::sin(psi));
  const road::FrenetPoint f_centre = road_.toFrenet(x.head<2>() + g.centreOffset() * heading, &hint_);

  // Curvature feed-forward (taken a little ahead, since the steering angle moves at a bounded rate)
  // plus pure pursuit towards the lane centre.
  const double lookahead = params_.lookahead_min_m + params_.lookahead_time_s * v;
  const double d_lane = road_.laneOffset(lane_);
  const double heading_err = geometry::wrapAngle(psi - road_.headingAt(f_centre.s));
  const double alpha = std::atan2(d_lane - f_centre.d, lookahead) - heading_err;
  const double kappa_ref = road_.curvatureAt(road_.wrap(f_centre.s + kPreviewS * v));
  const double kappa_lane = kappa_ref / std::max(0.1, 1.0 - kappa_ref * d_lane);
  if (last_t_s_ >= 0.0 && obs.t_s > last_t_s_) {
    // Integral action with a clamp against wind-up (1 degree covers any plausible offset).
    constexpr double kIntegralLimitRad = M_PI / 180.0;
    integral_rad_ = std::clamp(integral_rad_ + params_.steer_integral_gain * (d_lane - f_centre.d) * (obs.t_s - last_t_s_),
                               -kIntegralLimitRad, kIntegralLimitRad);
  }
  last_t_s_ = obs.t_s;
  const double delta_target = std::atan(g.wheelbase_m * kappa_lane) +
                              std::atan(2.0 * g.wheelbase_m * std::sin(alpha) / lookahead) + integral_rad_;
  const double steer_rate = params_.steer_gain_1_s * (delta_target - x[model::kDelta]);

  // IDM on the nearest OV ahead that reaches into the ego's current or target lane strip.
  const double half_ego = 0.5 * g.length_m;
  const double lane_lo = std::min(road_.laneOffset(lane_), f_centre.d) - 0.5 * road_.laneWidth(lane_);
  const double lane_hi = std::max(road_.laneOffset(lane_), f_centre.d) + 0.5 * road_.laneWidth(lane_);
  double best_gap = std::numeric_limits<double>::infinity();
  double lead_speed = 0.0;
  for (const prediction::ObstacleState& ov : obs.ovs) {
    const road::FrenetPoint f_ov = road_.toFrenet(ov.centre);
    const double half_width = 0.5 * ov.width_m;
    if (f_ov.d + half_width < lane_lo || f_ov.d - half_width > lane_hi) {
      continue;
    }
    const double ahead = road_.deltaS(f_ov.s, f_centre.s);
    const double gap = ahead - half_ego - 0.5 * ov.length_m;
    if (ahead > 0.0 && gap < best_gap) {
      best_gap = gap;
      lead_speed = ov.speed_mps;
    }
  }
  const double accel = std::isfinite(best_gap) ? idmAccel(v, best_gap, lead_speed) : freeRoadAccel(v);

  model::Input u;
  u[model::kAccel] = accel;
  u[model::kSteerRate] = steer_rate;
  return u;
}

}  // namespace pfdrive::driver
