#include "planner/common/lane_following.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/box.hpp"

namespace pfdrive::planner {

double bodySlipAngle(const model::State& x, const model::VehicleGeometry& g) {
  return std::atan(g.centreOffset() * std::tan(x[model::kDelta]) / g.wheelbase_m);
}

double laneSteeringTarget(const road::Road& road, const road::FrenetPoint& body, const model::State& x, int lane,
                          double lookahead_m, const model::VehicleGeometry& g) {
  const double course_err = geometry::wrapAngle(x[model::kPsi] + bodySlipAngle(x, g) - road.headingAt(body.s));
  const double alpha = std::atan2(road.laneOffset(body.s, lane) - body.d, lookahead_m) - course_err;
  return std::atan(g.wheelbase_m * road.laneCurvature(body.s, lane)) +
         std::atan(2.0 * g.wheelbase_m * std::sin(alpha) / lookahead_m);
}

LateralStrip laneStrip(const road::Road& road, double s, int lane) {
  return laneStrip(road, s, lane, road.laneOffset(s, lane));
}

LateralStrip laneStrip(const road::Road& road, double s, int lane, double d) {
  const double centre = road.laneOffset(s, lane);
  const double half = 0.5 * road.laneWidth(s, lane);
  return {std::min(centre, d) - half, std::max(centre, d) + half};
}

int continuingLane(const road::Road& road, double s, int wanted, double need_m) {
  if (road.laneRunAhead(s, wanted) >= need_m) return wanted;
  int best = -1;
  double best_run = -1.0;
  for (int lane = road.firstLane(s); lane <= road.lastLane(s); ++lane) {
    const double run = road.laneRunAhead(s, lane);
    const bool long_enough = run >= need_m;
    const bool best_long_enough = best >= 0 && best_run >= need_m;
    if (best < 0 || (long_enough && !best_long_enough) ||
        (long_enough == best_long_enough &&
         (long_enough ? std::abs(lane - wanted) < std::abs(best - wanted) : run > best_run))) {
      best = lane;
      best_run = run;
    }
  }
  return best;
}

bool laneWorthEntering(const road::Road& road, double s, int from, int to, double need_m) {
  const double run = road.laneRunAhead(s, to);
  return run > 0.0 && (run >= road.laneRunAhead(s, from) || run >= 3.0 * need_m);
}

Leader nearestLeader(const road::Road& road, double s, double half_length_m, const LateralStrip& strip,
                     const std::vector<prediction::ObstacleState>& obstacles) {
  Leader best;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const prediction::ObstacleState& ov = obstacles[i];
    const road::FrenetPoint f = road.toFrenet(ov.centre);
    const std::optional<Lead> lead =
        leads(road, s, half_length_m, strip, {f.s, f.d, 0.5 * ov.length_m, 0.5 * ov.width_m});
    if (lead && lead->gap_m < best.gap_m) {
      best.index = static_cast<int>(i);
      best.gap_m = lead->gap_m;
      best.speed_mps = ov.speed_mps;
    }
  }
  return best;
}

}  // namespace pfdrive::planner
