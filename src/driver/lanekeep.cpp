#include "driver/lanekeep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/common/lane_following.hpp"
#include "planner/common/safety.hpp"

namespace pfdrive::driver {

namespace {
planner::IdmParams idmParams(const LanekeepParams& p, const model::VehicleParams& vehicle) {
  planner::IdmParams idm;
  idm.max_accel_mps2 = vehicle.limits.max_accel_mps2;
  idm.comfort_decel_mps2 = p.comfort_decel_mps2;
  idm.desired_speed_mps = std::min(p.desired_speed_mps, vehicle.limits.max_speed_mps);
  idm.accel_exponent = p.accel_exponent;
  idm.min_gap_m = p.min_gap_m;
  idm.time_headway_s = p.time_headway_s;
  return idm;
}
}  // namespace

LaneKeep::LaneKeep(const road::Road& road, const model::VehicleParams& vehicle, const LanekeepParams& params,
                   int preferred_lane)
    : road_(road),
      vehicle_(vehicle),
      params_(params),
      idm_(idmParams(params, vehicle)),
      preferred_lane_(std::clamp(preferred_lane, 0, road.laneCount() - 1)),
      lane_(preferred_lane_) {}

double LaneKeep::freeRoadAccel(double v) const { return idm_.freeRoad(v); }

double LaneKeep::idmAccel(double v, double gap_m, double lead_speed_mps) const {
  return idm_.accel(v, gap_m, lead_speed_mps);
}

model::Input LaneKeep::act(const Observation& obs) {
  const model::State& x = obs.ego;
  const model::VehicleGeometry& g = vehicle_.geometry;
  const double v = x[model::kVx];
  const road::FrenetPoint f_centre = road_.toFrenet(planner::egoBox(x, g).centre, &hint_);

  // The shared lane steering law (curvature feed-forward plus pure pursuit) plus integral action.
  const double lookahead = params_.lookahead_min_m + params_.lookahead_time_s * v;
  // The preferred lane, or the nearest one that goes on where it ends.
  lane_ = planner::continuingLane(road_, f_centre.s, preferred_lane_, planner::laneRunNeeded(v));
  const double d_lane = road_.laneOffset(f_centre.s, lane_);
  if (last_t_s_ >= 0.0 && obs.t_s > last_t_s_) {
    // Integral action with a clamp against wind-up (1 degree covers any plausible offset).
    constexpr double kIntegralLimitRad = M_PI / 180.0;
    integral_rad_ =
        std::clamp(integral_rad_ + params_.steer_integral_gain * (d_lane - f_centre.d) * (obs.t_s - last_t_s_),
                   -kIntegralLimitRad, kIntegralLimitRad);
  }
  last_t_s_ = obs.t_s;
  const double delta_target = planner::laneSteeringTarget(road_, f_centre, x, lane_, lookahead, g) + integral_rad_;
  const double steer_rate = params_.steer_gain_1_s * (delta_target - x[model::kDelta]);

  // IDM on the nearest OV ahead that reaches into the ego's current or target lane strip.
  const planner::Leader leader = planner::nearestLeader(
      road_, f_centre.s, 0.5 * g.length_m, planner::laneStrip(road_, f_centre.s, lane_, f_centre.d), obs.ovs);
  const double v0 =
      planner::limitedSpeed(road_, f_centre.s + 0.5 * g.length_m, road_.nearestLane(f_centre.s, f_centre.d),
                            idm_.desiredSpeed(), planner::kSpeedLimitDecelMps2, planner::kSpeedLimitLeadS * v);
  double accel = 0.0;
  if (v0 < idm_.desiredSpeed()) {
    // Towards the limit instead.
    accel = idm_.freeRoad(v, std::max(v0, 0.1));
    if (leader.index >= 0) accel -= idm_.interaction(idm_.desiredGap(v, leader.speed_mps), leader.gap_m);
  } else {
    accel = leader.index >= 0 ? idmAccel(v, leader.gap_m, leader.speed_mps) : freeRoadAccel(v);
  }

  model::Input u;
  u[model::kAccel] = accel;
  u[model::kSteerRate] = steer_rate;
  return u;
}

}  // namespace pfdrive::driver
