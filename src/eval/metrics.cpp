#include "eval/metrics.hpp"

#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

namespace pfdrive::eval {

MetricsRecorder::MetricsRecorder(std::string scenario, std::string planner, std::uint64_t seed) {
  m_.scenario = std::move(scenario);
  m_.planner = std::move(planner);
  m_.seed = seed;
  m_.min_gap_m = std::numeric_limits<double>::infinity();
}

void MetricsRecorder::add(const StepSample& s) {
  ++m_.steps;
  m_.sim_time_s = s.t_s;
  m_.distance_m += s.ds_m;
  speed_sum_ += s.speed_mps;
  if (std::isfinite(s.min_gap_m)) {
    any_ov_ = true;
    m_.min_gap_m = std::min(m_.min_gap_m, s.min_gap_m);
  }
  // A collision is an episode: counted when an OV comes into contact, not at every step of it.
  for (const std::string& id : s.colliding) {
    if (!in_contact_.count(id)) {
      ++m_.collisions;
      if (s.sumo_colliding.count(id)) {
        ++m_.sumo_collisions;
      }
    }
  }
  in_contact_ = s.colliding;
  if (s.off_road && !was_off_road_) {
    ++m_.road_departures;
  }
  was_off_road_ = s.off_road;
  if (s.lane >= 0) {
    if (last_lane_ >= 0 && s.lane != last_lane_) {
      ++m_.lane_changes;
    }
    last_lane_ = s.lane;
  }
}

RunMetrics MetricsRecorder::finish(const scenario::Expectations& e, double wall_time_s) {
  m_.wall_time_s = wall_time_s;
  m_.mean_speed_mps = m_.steps > 0 ? speed_sum_ / static_cast<double>(m_.steps) : 0.0;
  if (!any_ov_) {
    m_.min_gap_m = std::numeric_limits<double>::infinity();
  }
  m_.expectations_failed = checkExpectations(e, m_);
  m_.expectations_met = m_.expectations_failed.empty() && m_.status == "ok";
  return m_;
}

std::vector<std::string> checkExpectations(const scenario::Expectations& e, const RunMetrics& m) {
  std::vector<std::string> failed;
  auto fmt = [](double v) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.3f", v);
    return std::string(buf);
  };
  if (e.no_collision.value_or(false) && m.collisions > 0) {
    failed.push_back("no_collision: " + std::to_string(m.collisions) + " collision(s)");
  }
  if (e.no_road_departure.value_or(false) && m.road_departures > 0) {
    failed.push_back("no_road_departure: " + std::to_string(m.road_departures) + " departure(s)");
  }
  if (e.min_distance_m && m.distance_m < *e.min_distance_m) {
    failed.push_back("min_distance_m: travelled " + fmt(m.distance_m) + " m < " + fmt(*e.min_distance_m));
  }
  if (e.min_gap_m && m.min_gap_m < *e.min_gap_m) {
    failed.push_back("min_gap_m: " + fmt(m.min_gap_m) + " m < " + fmt(*e.min_gap_m));
  }
  if (e.min_mean_speed_mps && m.mean_speed_mps < *e.min_mean_speed_mps) {
    failed.push_back("min_mean_speed_mps: " + fmt(m.mean_speed_mps) + " < " + fmt(*e.min_mean_speed_mps));
  }
  if (e.min_lane_changes && m.lane_changes < *e.min_lane_changes) {
    failed.push_back("min_lane_changes: " + std::to_string(m.lane_changes) + " < " +
                     std::to_string(*e.min_lane_changes));
  }
  if (e.max_lane_changes && m.lane_changes > *e.max_lane_changes) {
    failed.push_back("max_lane_changes: " + std::to_string(m.lane_changes) + " > " +
                     std::to_string(*e.max_lane_changes));
  }
  return failed;
}

std::string toJson(const RunMetrics& m) {
  nlohmann::ordered_json j;
  j["scenario"] = m.scenario;
  j["planner"] = m.planner;
  j["seed"] = m.seed;
  j["status"] = m.status;
  j["sim_time_s"] = m.sim_time_s;
  j["wall_time_s"] = m.wall_time_s;
  j["steps"] = m.steps;
  j["collisions"] = m.collisions;
  j["sumo_collisions"] = m.sumo_collisions;
  j["road_departures"] = m.road_departures;
  // JSON has no infinity: a run without OVs has no gap.
  j["min_gap_m"] = std::isfinite(m.min_gap_m) ? nlohmann::ordered_json(m.min_gap_m) : nlohmann::ordered_json();
  j["distance_m"] = m.distance_m;
  j["mean_speed_mps"] = m.mean_speed_mps;
  j["lane_changes"] = m.lane_changes;
  j["expectations_met"] = m.expectations_met;
  j["expectations_failed"] = m.expectations_failed;
  if (m.planner_summary) {
    const PlannerSummary& p = *m.planner_summary;
    j["planner_cycles"] = p.planner_cycles;
    j["fallbacks"] = p.fallbacks;
    j["fallbacks_kept_committed"] = p.kept_committed;
    j["fallbacks_brake"] = p.brake_fallbacks;
    j["plan_time_ms"] = {{"p50", p.plan_time_p50_ms}, {"p99", p.plan_time_p99_ms}, {"max", p.plan_time_max_ms}};
    j["pf_calls_per_cycle"] = {{"mean", p.calls_per_cycle_mean}};
    j["plan_cost"] = {{"mean", p.plan_cost_mean}};
    j["controller"] = p.controller;
    if (p.controller == "nmpc") {
      j["nmpc_time_ms"] = {{"p50", p.track_time_p50_ms}, {"p99", p.track_time_p99_ms}, {"max", p.track_time_max_ms}};
      j["nmpc_failures"] = p.tracker_failures;
    }
    const TrackingErrors& t = m.tracking;
    const double n = std::max<long>(1, t.samples);
    j["tracking"] = {{"steer_rmse_deg", std::sqrt(t.steer_sq / n) * 180.0 / M_PI},
                     {"speed_rmse_mps", std::sqrt(t.speed_sq / n)},
                     {"lateral_rmse_m", std::sqrt(t.lateral_sq / n)}};
  }
  return j.dump(2) + "\n";
}

}  // namespace pfdrive::eval
