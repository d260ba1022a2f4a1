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
  // Lanes that run long enough beat those that do not; among them the nearest to `wanted`, among the
  // others the one that runs farthest. The first (rightmost) wins a tie.
  const auto better = [&](int a, double run_a, int b, double run_b) {
    const bool long_a = run_a >= need_m;
    const bool long_b = run_b >= need_m;
    if (long_a != long_b) return long_a;
    return long_a ? std::abs(a - wanted) < std::abs(b - wanted) : run_a > run_b;
  };
  const int first = road.firstLane(s);
  const int last = road.lastLane(s);
  int best = first;
  double best_run = road.laneRunAhead(s, best);
  for (int lane = best + 1; lane <= last; ++lane) {
    const double run = road.laneRunAhead(s, lane);
    if (better(lane, run, best, best_run)) {
      best = lane;
      best_run = run;
    }
  }
  if (best_run >= need_m) return best;
  // Every lane here ends within need_m: a lane that opens ahead before they end and runs on farther (a turn
  // lane beside them) is reached through the lane here next to it. With a left-turn lane of 40 m opening
  // beside two lanes that go straight on, the ego kept to the right one until the turn lane was in sight,
  // 30 m before the stop line, and had two changes to make in it behind a queue.
  constexpr double kLookStepM = 5.0;
  for (double ahead = kLookStepM; ahead < best_run; ahead += kLookStepM) {
    const double s_ahead = road.closed() ? road.wrap(s + ahead) : s + ahead;
    for (int lane = road.firstLane(s_ahead); lane <= road.lastLane(s_ahead); ++lane) {
      if (lane >= first && lane <= last) continue;
      if (ahead + road.laneRunAhead(s_ahead, lane) > best_run) return std::clamp(lane, first, last);
    }
  }
  return best;
}

double limitedSpeed(const road::Road& road, double s, int lane, double v_want, double decel_mps2, double lead_m) {
  double v = std::min(v_want, road.speedLimit(s, lane));
  const int edges = static_cast<int>(road.edges().size());
  const int here = road.edgeAt(s);
  const double reach = 0.5 * v_want * v_want / decel_mps2;
  const double s_here = road.wrap(s);
  for (int i = 1; i < edges; ++i) {
    const int e = road.closed() ? (here + i) % edges : here + i;
    if (e >= edges) break;
    const double start = road.sAt({e, 0.0});
    double ahead = start - s_here;
    if (road.closed() && ahead < 0.0) ahead += road.length();
    if (ahead > reach + lead_m) break;
    ahead -= lead_m;
    const double limit = road.speedLimit(start, lane);
    if (limit < v) v = std::min(v, std::sqrt(limit * limit + 2.0 * decel_mps2 * std::max(ahead, 0.0)));
  }
  return v;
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
