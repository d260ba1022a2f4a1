#include "planner/common/cost.hpp"

#include <algorithm>
#include <cmath>

#include "planner/common/safety.hpp"

namespace pfdrive::planner {

void ObstacleFrenet::build(const road::Road& road, const prediction::ObstacleSets& sets) {
  steps = sets.steps();
  count = sets.count();
  const std::size_t n = static_cast<std::size_t>(steps) * count;
  s.assign(n, 0.0);
  d.assign(n, 0.0);
  speed.assign(n, 0.0);
  half_length.assign(n, 0.0);
  half_width.assign(n, 0.0);
  reach_m = 0.0;
  for (int k = 0; k < steps; ++k) {
    for (int o = 0; o < count; ++o) {
      const geometry::OrientedBox& b = sets.at(k, o);
      const road::FrenetPoint f = road.toFrenet(b.centre);
      const std::size_t i = static_cast<std::size_t>(k) * count + o;
      s[i] = f.s;
      d[i] = f.d;
      speed[i] = sets.speedAt(k, o);
      half_length[i] = b.half_length_m;
      half_width[i] = b.half_width_m;
      reach_m = std::max(reach_m, std::hypot(b.half_length_m, b.half_width_m));
    }
  }
}

TrajectoryCost::TrajectoryCost(const CostParams& params, double step_s, const model::VehicleParams& vehicle)
    : p_(params), step_s_(step_s), g_(vehicle.geometry) {}

double TrajectoryCost::laneEndUrgency(const road::Road& road, const road::FrenetPoint& f, double v) const {
  if (road.uniform()) return 1.0;
  const double need = laneRunNeeded(v);
  const double run = road.laneRunAhead(f.s, road.nearestLane(f.s, f.d));
  const double urgency = run < need ? 1.0 - run / need : 0.0;
  return 1.0 + p_.cost_lane_end_weight * urgency;
}

bool TrajectoryCost::passingSlowerLeader(const road::Road& road, const road::FrenetPoint& f, double v, int kk,
                                         const ObstacleFrenet& of, int preferred_lane, double v_nom) const {
  constexpr double kSlowerByMps = 1.0;
  constexpr double kReachTimeS = 3.0;
  constexpr double kBrakingMps2 = 1.0;
  const double reach = safetyDistance(v) + kReachTimeS * std::max(v, v_nom);
  for (int o = 0; o < of.count; ++o) {
    const std::size_t oi = static_cast<std::size_t>(kk) * of.count + o;
    if (of.speed[oi] >= v_nom - kSlowerByMps) continue;
    // A leader braking is no car to pass for speed (C prices the stop behind it as it is): one predicted
    // slower at step kk (at least the next step) than now by more than kBrakingMps2 over the time between.
    const int kb = std::min(std::max(kk, 1), of.steps - 1);
    if (of.speed[o] - of.speed[static_cast<std::size_t>(kb) * of.count + o] > kBrakingMps2 * step_s_ * kb) continue;
    const double ahead = road.deltaS(of.s[oi], f.s);
    if (ahead <= 0.0 || ahead > reach) continue;
    if (road.nearestLane(of.s[oi], of.d[oi]) != preferred_lane) continue;
    if (2.0 * of.half_width[oi] >= road.laneWidth(of.s[oi], preferred_lane)) continue;
    return true;
  }
  return false;
}

double TrajectoryCost::stage(const model::State& x, int k, const road::Road& road, const ObstacleFrenet& of,
                             int preferred_lane, double v_nom, int* hint) const {
  const road::FrenetPoint f = road.toFrenet(egoBox(x, g_).centre, hint);
  const double ev = (x[model::kVx] - v_nom) / p_.sigma_speed_mps;
  const double ed = (f.d - road.laneOffset(f.s, preferred_lane)) / p_.cost_sigma_preferred_lane_m;
  double c = ev * ev;
  double preference = 1.0;
  if (of.steps > 0) {
    const int kk = std::clamp(k, 0, of.steps - 1);
    if (passingSlowerLeader(road, f, x[model::kVx], kk, of, preferred_lane, v_nom)) {
      preference = p_.cost_overtake_preference;
    }
    const double d_min = safetyDistance(x[model::kVx]);
    for (int o = 0; o < of.count; ++o) {
      const std::size_t oi = static_cast<std::size_t>(kk) * of.count + o;
      const double gs = std::abs(road.deltaS(of.s[oi], f.s)) - 0.5 * g_.length_m - of.half_length[oi];
      const double gd = std::abs(of.d[oi] - f.d) - 0.5 * g_.width_m - of.half_width[oi];
      const double eg = safetyTermFrenet(gs, gd, d_min, p_.safety_lateral_m) / p_.sigma_gap_m;
      c += eg * eg;
    }
  }
  // The lane-end urgency u_k - 1 comes on top of the (possibly scaled) preference.
  c += ed * ed * (preference + laneEndUrgency(road, f, x[model::kVx]) - 1.0);
  return step_s_ * c;
}

double TrajectoryCost::total(const Trajectory& t, int k0, const road::Road& road, const ObstacleFrenet& of,
                             int preferred_lane, double v_nom) const {
  double c = 0.0;
  int hint = -1;
  for (std::size_t i = 1; i < t.x.size(); ++i) {
    c += stage(t.x[i], k0 + static_cast<int>(i), road, of, preferred_lane, v_nom, &hint);
  }
  return c;
}

}  // namespace pfdrive::planner
