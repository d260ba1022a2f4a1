#include "eval/judge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "planner/common/safety.hpp"

namespace pfdrive::eval {

double timeToCollision(const planner::Leader& leader, double ego_speed_mps) {
  if (leader.index >= 0 && ego_speed_mps > leader.speed_mps) {
    return std::max(leader.gap_m, 0.0) / (ego_speed_mps - leader.speed_mps);
  }
  return std::numeric_limits<double>::infinity();
}

void FaultJudge::observe(double t_s, const road::Road& road, const road::FrenetPoint& ego_f, int ego_lane,
                         double ego_speed_mps, double ego_half_length_m,
                         const std::vector<prediction::ObstacleState>& ovs, const std::vector<int>& lanes) {
  for (std::size_t i = 0; i < ovs.size(); ++i) {
    const prediction::ObstacleState& o = ovs[i];
    const int lane = lanes[i];
    const auto [it, fresh] = lane_.try_emplace(o.id, lane);
    // Into the ego's lane since the last call, or there when first seen after the start: SUMO inserts a
    // vehicle of its demand where its trip departs, in front of the ego as well.
    const bool entered = fresh ? t_s > 0.0 : it->second != lane;
    if (entered && lane == ego_lane) {
      const double ahead = road.deltaS(road.toFrenet(o.centre).s, ego_f.s);
      const double gap = ahead - ego_half_length_m - 0.5 * o.length_m;
      const double closing = ego_speed_mps - o.speed_mps;
      if (ahead > 0.0) {
        cut_in_[o.id] = {t_s, closing > 0.0 ? std::max(gap, 0.0) / closing : std::numeric_limits<double>::infinity(),
                         gap};
      }
    }
    it->second = lane;
  }
}

std::string FaultJudge::recentCutIn(double t_s) const {
  for (const auto& [id, c] : cut_in_) {
    if (c.unavoidableAt(t_s)) return "cut-in by " + id;
  }
  return {};
}

std::string FaultJudge::notEgoFault(double t_s, const geometry::OrientedBox& ego, double ego_speed_mps,
                                    const prediction::ObstacleState& ov) const {
  constexpr double kStandingMps = 0.5;
  if (ego_speed_mps < kStandingMps) return "the ego was standing";
  const geometry::Vec2 heading(std::cos(ego.heading_rad), std::sin(ego.heading_rad));
  const double behind_m = -(ov.centre - ego.centre).dot(heading);
  if (behind_m > ego.half_length_m && ov.speed_mps >= ego_speed_mps) return "hit from behind";
  const auto c = cut_in_.find(ov.id);
  if (c != cut_in_.end() && c->second.unavoidableAt(t_s)) {
    char why[128];
    std::snprintf(why, sizeof(why), "cut in at t = %.2f s, %.2f m ahead, with a TTC of %.2f s", c->second.t_s,
                  std::max(c->second.gap_m, 0.0), c->second.ttc_s);
    return why;
  }
  return {};
}

void IncidentWatch::notice(const std::vector<prediction::ObstacleState>& ovs, double t_s, double dt_s,
                           MetricsRecorder& recorder) {
  constexpr double kJumpSlack_m = 5.0;
  for (Seen& e : last_) e.present = false;
  for (const prediction::ObstacleState& o : ovs) {
    const auto it = std::lower_bound(last_.begin(), last_.end(), o.id,
                                     [](const Seen& e, const std::string& id) { return e.id < id; });
    if (it == last_.end() || it->id != o.id) {
      last_.insert(it, Seen{o.id, o.centre, true});  // first seen: nothing to compare with
      continue;
    }
    if ((o.centre - it->centre).norm() > o.speed_mps * dt_s + kJumpSlack_m && expected_jump_.erase(o.id) == 0) {
      recorder.addIncident(t_s, o.id + " jumped " + std::to_string((o.centre - it->centre).norm()) + " m");
    }
    it->centre = o.centre;
    it->present = true;
  }
  for (const Seen& e : last_) {
    if (!e.present && expected_gone_.erase(e.id) == 0) recorder.addIncident(t_s, e.id + " left the simulation");
  }
  std::erase_if(last_, [](const Seen& e) { return !e.present; });
}

StepJudge::StepJudge(const road::Road& road, const model::VehicleGeometry& g, int preferred_lane, double step_s,
                     const model::State& start)
    : road_(road),
      g_(g),
      preferred_lane_(preferred_lane),
      dt_s_(step_s),
      x_prev_(start),
      last_s_(road.toFrenet(planner::egoBox(start, g).centre).s) {}

StepSample StepJudge::measure(double t_s, const model::State& x, const std::vector<prediction::ObstacleState>& ovs,
                              const std::vector<int>& lanes, const std::vector<std::string>& sumo_colliding) {
  const geometry::OrientedBox ego_box = planner::egoBox(x, g_);
  f_ = road_.toFrenet(ego_box.centre, &hint_);
  StepSample s;
  s.t_s = t_s;
  s.speed_mps = x[model::kVx];
  s.yaw_rad = x[model::kPsi];
  s.ds_m = road_.deltaS(f_.s, last_s_);
  last_s_ = f_.s;
  s.lane = road_.laneAt(f_.s, f_.d);
  const std::array<geometry::Vec2, 4> corners = ego_box.corners();
  for (std::size_t i = 0; i < corners.size(); ++i) {
    s.off_road = road_.boundary(corners[i], &corner_hints_[i]) > 0.0 || s.off_road;
  }
  contacts(ego_box, ovs, sumo_colliding, s);
  const int ego_lane = road_.nearestLane(f_.s, f_.d);
  faults_.observe(t_s, road_, f_, ego_lane, x[model::kVx], 0.5 * g_.length_m, ovs, lanes);
  for (const prediction::ObstacleState& o : ovs) {
    if (!s.colliding.count(o.id)) continue;
    if (std::string why = faults_.notEgoFault(t_s, ego_box, x[model::kVx], o); !why.empty()) {
      s.not_ego_fault[o.id] = std::move(why);
    }
  }
  // The leader: the nearest OV ahead whose box reaches into the ego's lane.
  leader_ = planner::nearestLeader(road_, f_.s, 0.5 * g_.length_m, planner::laneStrip(road_, f_.s, ego_lane), ovs);
  s.ttc_s = timeToCollision(leader_, x[model::kVx]);
  s.accel_mps2 = (x[model::kVx] - x_prev_[model::kVx]) / dt_s_;
  s.steer_rate_rad_s = (x[model::kDelta] - x_prev_[model::kDelta]) / dt_s_;
  s.lat_accel_mps2 = x[model::kVx] * x[model::kVx] * std::tan(x[model::kDelta]) / g_.wheelbase_m;
  s.lane_error_m = f_.d - road_.laneOffset(f_.s, ego_lane);
  s.in_preferred_lane = s.lane == preferred_lane_;
  s.lane_speed_limit_mps = road_.speedLimit(f_.s + 0.5 * g_.length_m, ego_lane);  // of its front, as SUMO's
  s.emergency = faults_.recentCutIn(t_s);
  x_prev_ = x;
  return s;
}

// The smallest box-to-box gap and its OV, and the OVs in contact: our box overlap or the simulator's report.
void StepJudge::contacts(const geometry::OrientedBox& ego, const std::vector<prediction::ObstacleState>& ovs,
                         const std::vector<std::string>& sumo_colliding, StepSample& s) {
  s.min_gap_m = std::numeric_limits<double>::infinity();
  nearest_ = -1;
  for (std::size_t i = 0; i < ovs.size(); ++i) {
    const geometry::OrientedBox box = ovs[i].box();
    const double gap = geometry::distance(ego, box);
    if (gap < s.min_gap_m) {
      s.min_gap_m = gap;
      nearest_ = static_cast<int>(i);
    }
    if (geometry::overlaps(ego, box)) s.colliding.insert(ovs[i].id);
  }
  for (const std::string& id : sumo_colliding) {
    s.colliding.insert(id);
    s.sumo_colliding.insert(id);
  }
}

}  // namespace pfdrive::eval
