#include "eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>

#include <nlohmann/json.hpp>

#include "control/controllers.hpp"

namespace pfdrive::eval {

MetricsRecorder::MetricsRecorder(std::string scenario, std::string planner, std::uint64_t seed,
                                 double nominal_speed_mps, double step_s)
    : step_s_(step_s), comfort_(step_s) {
  m_.scenario = std::move(scenario);
  m_.planner = std::move(planner);
  m_.seed = seed;
  m_.nominal_speed_mps = nominal_speed_mps;
  m_.speed_limit_mps = nominal_speed_mps + kSpeedToleranceMps;
  m_.min_gap_m = std::numeric_limits<double>::infinity();
  m_.min_ttc_s = std::numeric_limits<double>::infinity();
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
      const auto why = s.not_ego_fault.find(id);
      const bool at_fault = why == s.not_ego_fault.end();
      m_.collisions_ego_at_fault += at_fault ? 1 : 0;
      m_.collision_log.push_back(
          {s.t_s, id + (at_fault ? ": ego at fault" : ": not the ego's fault (" + why->second + ")")});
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
      lane_change_times_.push_back(s.t_s);
    }
    last_lane_ = s.lane;
  }
  // Safety and comfort.
  if (std::isfinite(s.ttc_s)) {
    m_.min_ttc_s = std::min(m_.min_ttc_s, s.ttc_s);
    if (s.ttc_s < ScoreTerms::kTtcBoundS) {
      m_.time_ttc_below_1_5_s += step_s_;
      ++m_.steps_ttc_below_1_5_s;
    }
  }
  if (s.speed_mps <= std::min(m_.speed_limit_mps, s.lane_speed_limit_mps + kSpeedToleranceMps)) {
    ++m_.steps_within_speed_limit;
  }
  m_.max_over_lane_limit_mps = std::max(m_.max_over_lane_limit_mps, s.speed_mps - s.lane_speed_limit_mps);
  limited_share_sum_ +=
      s.lane_speed_limit_mps < m_.nominal_speed_mps ? s.lane_speed_limit_mps / m_.nominal_speed_mps : 1.0;
  // An emergency, and the recovery after it, is a comfort exception: one episode while the flagged steps
  // follow each other within kComfortRecoveryS.
  if (!s.emergency.empty()) {
    if (m_.comfort_exceptions.empty() || s.t_s > m_.comfort_exceptions.back().t_end_s) {
      m_.comfort_exceptions.push_back({s.t_s, s.t_s + kComfortRecoveryS, s.emergency});
    }
    m_.comfort_exceptions.back().t_end_s = s.t_s + kComfortRecoveryS;
  }
  const bool exempt = !m_.comfort_exceptions.empty() && s.t_s <= m_.comfort_exceptions.back().t_end_s;
  comfort_.add(s.t_s, s.speed_mps, s.yaw_rad, exempt);
  if (m_.steps > 1) {
    m_.max_long_accel_mps2 = std::max(m_.max_long_accel_mps2, std::abs(s.accel_mps2));
    if (have_accel_) m_.max_jerk_mps3 = std::max(m_.max_jerk_mps3, std::abs(s.accel_mps2 - last_accel_) / step_s_);
    last_accel_ = s.accel_mps2;
    have_accel_ = true;
    m_.max_steer_rate_deg_s = std::max(m_.max_steer_rate_deg_s, std::abs(s.steer_rate_rad_s) * 180.0 / M_PI);
  }
  m_.max_lat_accel_mps2 = std::max(m_.max_lat_accel_mps2, std::abs(s.lat_accel_mps2));
  if (s.in_preferred_lane) m_.time_in_preferred_lane_s += step_s_;
  if (s.lane >= 0) lane_errors_.emplace_back(s.t_s, s.lane_error_m);
}

RunMetrics MetricsRecorder::finish(const scenario::Expectations& e, double wall_time_s, std::string_view status) const {
  RunMetrics m = m_;
  m.status = std::string(status);
  m.wall_time_s = wall_time_s;
  m.mean_speed_mps = m.steps > 0 ? speed_sum_ / static_cast<double>(m.steps) : 0.0;
  if (!any_ov_) {
    m.min_gap_m = std::numeric_limits<double>::infinity();
  }
  // Lane keeping outside lane changes: steps at least 3 s from any change of lane.
  constexpr double kAroundChangeS = 3.0;
  double sq = 0.0;
  long n = 0;
  std::size_t c = 0;
  for (const auto& [t, err] : lane_errors_) {
    while (c < lane_change_times_.size() && lane_change_times_[c] < t - kAroundChangeS) ++c;
    const bool near_change = c < lane_change_times_.size() && lane_change_times_[c] <= t + kAroundChangeS;
    if (near_change) continue;
    sq += err * err;
    ++n;
  }
  m.lane_rmse_m = n > 0 ? std::sqrt(sq / static_cast<double>(n)) : 0.0;
  // Against v_nom where the lanes allow it, their limit where they do not (a share of exactly 1 on roads
  // whose limits are all above v_nom).
  const double limited_share = m.steps > 0 ? limited_share_sum_ / static_cast<double>(m.steps) : 1.0;
  m.progress_ratio = m.nominal_speed_mps > 0.0 && m.sim_time_s > 0.0
                         ? m.distance_m / (m.nominal_speed_mps * limited_share * m.sim_time_s)
                         : 0.0;
  m.comfort = comfort_.summary();
  m.comfort_in_exceptions = comfort_.exceptions();
  m.comfort_total = comfort_.total();
  m.comfort_exceeded = exceededComfortBounds(m.comfort);
  m.comfortable = m.comfort_exceeded.empty();
  m.score_terms = closedLoopScore(m);
  m.score = m.score_terms.score;
  m.expectations_failed = checkExpectations(e, m);
  m.expectations_met = m.expectations_failed.empty() && succeeded(m.status);
  return m;
}

ScoreTerms closedLoopScore(const RunMetrics& m) {
  ScoreTerms st;
  st.no_ego_at_fault_collision = m.collisions_ego_at_fault == 0 ? 1 : 0;
  st.no_road_departure = m.road_departures == 0 ? 1 : 0;
  st.making_progress = m.progress_ratio >= ScoreTerms::kMinProgressRatio ? 1 : 0;
  const double steps = static_cast<double>(std::max<long>(1, m.steps));
  st.progress = std::clamp(m.progress_ratio, 0.0, 1.0);
  st.ttc = m.steps > 0 ? 1.0 - static_cast<double>(m.steps_ttc_below_1_5_s) / steps : 1.0;
  st.speed_limit = m.steps > 0 ? static_cast<double>(m.steps_within_speed_limit) / steps : 1.0;
  st.comfort = m.comfortable ? 1.0 : 0.0;
  constexpr double kWeights =
      ScoreTerms::kProgressWeight + ScoreTerms::kTtcWeight + ScoreTerms::kSpeedLimitWeight + ScoreTerms::kComfortWeight;
  st.weighted_mean = (ScoreTerms::kProgressWeight * st.progress + ScoreTerms::kTtcWeight * st.ttc +
                      ScoreTerms::kSpeedLimitWeight * st.speed_limit + ScoreTerms::kComfortWeight * st.comfort) /
                     kWeights;
  st.score = st.no_ego_at_fault_collision * st.no_road_departure * st.making_progress * st.weighted_mean;
  return st;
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
  if (e.arrive.value_or(false) && m.status != kStatusArrived) {
    failed.push_back("arrive: the ego did not reach the end of its route (status " + m.status + ")");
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

std::optional<SsmSummary> readSsm(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  if (text.find("<SSMLog") == std::string::npos) return std::nullopt;
  SsmSummary s;
  s.min_ttc_s = std::numeric_limits<double>::infinity();
  s.min_pet_s = std::numeric_limits<double>::infinity();
  // One <conflict> per encounter, with <minTTC .../>, <maxDRAC .../> and <PET .../>; "NA" when absent.
  auto values = [&](const std::string& tag, auto&& fn) {
    const std::regex re("<" + tag + R"re( [^>]*value="([-0-9.eE+]+)")re");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
      fn(std::stod((*it)[1]));
    }
  };
  for (std::size_t p = text.find("<conflict "); p != std::string::npos; p = text.find("<conflict ", p + 1)) {
    ++s.conflicts;
  }
  values("minTTC", [&](double v) { s.min_ttc_s = std::min(s.min_ttc_s, v); });
  values("PET", [&](double v) { s.min_pet_s = std::min(s.min_pet_s, v); });
  values("maxDRAC", [&](double v) { s.max_drac_mps2 = std::max(s.max_drac_mps2, v); });
  return s;
}

std::string timingJson(const RunMetrics& m) {
  nlohmann::ordered_json j;
  j["wall_time_s"] = m.wall_time_s;
  j["real_time_factor"] = m.wall_time_s > 0.0 ? m.sim_time_s / m.wall_time_s : 0.0;
  if (m.planner_summary) {
    const PlannerSummary& p = *m.planner_summary;
    j["plan_time_ms"] = {{"p50", p.plan_time_p50_ms},
                         {"p99", p.plan_time_p99_ms},
                         {"max", p.plan_time_max_ms},
                         {"mean", p.plan_time_mean_ms}};
    if (p.controller == control::controllerName(control::ControllerKind::kNmpc)) {
      j["nmpc_time_ms"] = {{"p50", p.track_time_p50_ms}, {"p99", p.track_time_p99_ms}, {"max", p.track_time_max_ms}};
    }
    // The anytime curve, one list per field (the j-th entries are after the j-th call of a cycle).
    nlohmann::ordered_json calls = nlohmann::ordered_json::array(), time = nlohmann::ordered_json::array(),
                           found = nlohmann::ordered_json::array(), cost = nlohmann::ordered_json::array();
    for (const PlannerSummary::AnytimePoint& a : p.anytime) {
      calls.push_back(a.call);
      time.push_back(a.time_ms);
      found.push_back(a.found_share);
      cost.push_back(std::isfinite(a.best_cost) ? nlohmann::ordered_json(a.best_cost) : nlohmann::ordered_json());
    }
    j["anytime"] = {{"call", calls}, {"time_ms", time}, {"found_share", found}, {"best_cost", cost}};
  }
  return j.dump(2) + "\n";
}

namespace {

using Json = nlohmann::ordered_json;

// JSON has no infinity: null stands for "never" (no gap, no closing leader).
Json finiteOrNull(double v) { return std::isfinite(v) ? Json(v) : Json(); }

Json safetyJson(const RunMetrics& m) {
  Json j;
  j["ttc"] = {{"min_s", finiteOrNull(m.min_ttc_s)}, {"time_below_1_5_s", m.time_ttc_below_1_5_s}};
  if (m.ssm) {
    j["ssm"] = {{"conflicts", m.ssm->conflicts},
                {"min_ttc_s", finiteOrNull(m.ssm->min_ttc_s)},
                {"min_pet_s", finiteOrNull(m.ssm->min_pet_s)},
                {"max_drac_mps2", m.ssm->max_drac_mps2}};
  }
  return j;
}

// The filtered extremes of one ComfortSummary, under the keys the bounds are named by.
Json comfortExtremesJson(const ComfortSummary& c) {
  return {{"lon_accel_min_mps2", c.lon_accel_min_mps2},
          {"lon_accel_max_mps2", c.lon_accel_max_mps2},
          {"lat_accel_max_abs_mps2", c.lat_accel_max_abs_mps2},
          {"lon_jerk_max_abs_mps3", c.lon_jerk_max_abs_mps3},
          {"jerk_max_abs_mps3", c.jerk_max_abs_mps3},
          {"yaw_rate_max_abs_rad_s", c.yaw_rate_max_abs_rad_s},
          {"yaw_accel_max_abs_rad_s2", c.yaw_accel_max_abs_rad_s2}};
}

// Raw step-to-step figures first, then the filtered ones held to nuPlan's bounds (eval/comfort.hpp) outside
// the comfort exceptions, the exceptions themselves, and the filtered extremes inside them and over the run.
Json comfortJson(const RunMetrics& m) {
  Json j = {{"max_long_accel_mps2", m.max_long_accel_mps2},
            {"max_lat_accel_mps2", m.max_lat_accel_mps2},
            {"max_jerk_mps3", m.max_jerk_mps3},
            {"max_steer_rate_deg_s", m.max_steer_rate_deg_s},
            {"window_s", m.comfort.window_s}};
  j.update(comfortExtremesJson(m.comfort));
  j["comfortable"] = m.comfortable;
  j["exceeded"] = m.comfort_exceeded;
  Json exceptions = Json::array();
  for (const ComfortException& e : m.comfort_exceptions) {
    exceptions.push_back({{"t_start_s", e.t_start_s}, {"t_end_s", e.t_end_s}, {"reason", e.reason}});
  }
  j["comfort_exceptions"] = std::move(exceptions);
  j["in_exceptions"] = comfortExtremesJson(m.comfort_in_exceptions);
  j["whole_run"] = comfortExtremesJson(m.comfort_total);
  return j;
}

Json scoreTermsJson(const RunMetrics& m) {
  const ScoreTerms& st = m.score_terms;
  return {{"no_ego_at_fault_collision", st.no_ego_at_fault_collision},
          {"no_road_departure", st.no_road_departure},
          {"making_progress", st.making_progress},
          {"progress", {{"value", st.progress}, {"weight", ScoreTerms::kProgressWeight}}},
          {"ttc", {{"value", st.ttc}, {"weight", ScoreTerms::kTtcWeight}}},
          {"speed_limit",
           {{"value", st.speed_limit}, {"weight", ScoreTerms::kSpeedLimitWeight}, {"limit_mps", m.speed_limit_mps}}},
          {"comfort", {{"value", st.comfort}, {"weight", ScoreTerms::kComfortWeight}}},
          {"weighted_mean", st.weighted_mean}};
}

// The planner's and the tracker's figures, into j (flat, as they have always been).
void addPlannerJson(const RunMetrics& m, bool with_timing, Json& j) {
  const PlannerSummary& p = *m.planner_summary;
  j["planner_cycles"] = p.planner_cycles;
  j["fallbacks"] = p.fallbacks;
  j["fallbacks_kept_committed"] = p.kept_committed;
  j["fallbacks_brake"] = p.brake_fallbacks;
  j["planner_failures"] = p.planner_failures;
  j["early_cycles"] = p.early_cycles;
  if (with_timing) {
    j["plan_time_ms"] = {{"p50", p.plan_time_p50_ms},
                         {"p99", p.plan_time_p99_ms},
                         {"max", p.plan_time_max_ms},
                         {"mean", p.plan_time_mean_ms}};
  }
  j["budget"] = {{"mode", p.budget_mode}, {"calls", p.budget_calls}, {"wall_s", p.budget_wall_s}};
  j["pf_calls_per_cycle"] = {{"mean", p.calls_per_cycle_mean}};
  j["plan_cost"] = {{"mean", p.plan_cost_mean}};
  j["controller"] = p.controller;
  if (p.controller == control::controllerName(control::ControllerKind::kNmpc)) {
    if (with_timing) {
      j["nmpc_time_ms"] = {{"p50", p.track_time_p50_ms}, {"p99", p.track_time_p99_ms}, {"max", p.track_time_max_ms}};
    }
    j["nmpc_failures"] = p.tracker_failures;
  }
  const TrackingErrors& t = m.tracking;
  const double n = std::max<long>(1, t.samples);
  j["tracking"] = {{"steer_rmse_deg", std::sqrt(t.steer_sq / n) * 180.0 / M_PI},
                   {"speed_rmse_mps", std::sqrt(t.speed_sq / n)},
                   {"lateral_rmse_m", std::sqrt(t.lateral_sq / n)}};
}

Json logJson(const std::vector<RunIncident>& entries) {
  Json out = Json::array();
  for (const RunIncident& i : entries) {
    Json entry;
    entry["t_s"] = i.t_s;
    entry["what"] = i.what;
    out.push_back(std::move(entry));
  }
  return out;
}

}  // namespace

std::string toJson(const RunMetrics& m, bool with_timing) {
  Json j;
  j["scenario"] = m.scenario;
  j["planner"] = m.planner;
  j["seed"] = m.seed;
  j["status"] = m.status;
  j["sim_time_s"] = m.sim_time_s;
  if (with_timing) j["wall_time_s"] = m.wall_time_s;
  j["steps"] = m.steps;
  j["collisions"] = m.collisions;
  j["collisions_ego_at_fault"] = m.collisions_ego_at_fault;
  j["sumo_collisions"] = m.sumo_collisions;
  j["road_departures"] = m.road_departures;
  j["min_gap_m"] = finiteOrNull(m.min_gap_m);
  j["distance_m"] = m.distance_m;
  j["mean_speed_mps"] = m.mean_speed_mps;
  j["lane_changes"] = m.lane_changes;
  j["expectations_met"] = m.expectations_met;
  j["expectations_failed"] = m.expectations_failed;
  j.update(safetyJson(m));
  j["comfort"] = comfortJson(m);
  j["comfort_exceptions"] = m.comfort_exceptions.size();
  j["lane_keeping"] = {{"lateral_rmse_m", m.lane_rmse_m}, {"time_in_preferred_lane_s", m.time_in_preferred_lane_s}};
  j["progress_ratio"] = m.progress_ratio;
  j["max_over_lane_limit_mps"] = m.max_over_lane_limit_mps;
  j["score"] = m.score;
  j["score_terms"] = scoreTermsJson(m);
  if (m.planner_summary) addPlannerJson(m, with_timing, j);
  j["collision_log"] = logJson(m.collision_log);
  j["incidents"] = logJson(m.incidents);
  return j.dump(2) + "\n";
}

}  // namespace pfdrive::eval
