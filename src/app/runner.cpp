#include "app/runner.hpp"

#include <algorithm>
#include <cstdio>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include <spdlog/spdlog.h>

#include "app/embedded.hpp"
#include "app/fault_injection.hpp"
#include "app/live_view.hpp"
#include "baselines/ompl_planners.hpp"
#include "model/plant.hpp"
#include "common/errors.hpp"
#include "driver/lanekeep.hpp"
#include "driver/plan_follower.hpp"
#include "eval/events.hpp"
#include "eval/plan_writer.hpp"
#include "planner/lane_following.hpp"
#include "planner/pf_planner.hpp"
#include "planner/safety.hpp"
#include "eval/trace_writer.hpp"
#include "scenario/loader.hpp"
#include "sim/sumo_bridge.hpp"

namespace pfdrive::app {

namespace {

constexpr double kTimeEps = 1e-9;

// Loads the scenario named by the options, or the embedded default (whose net is written to the run
// directory once that is known).
scenario::Scenario loadRequested(const RunOptions& options) {
  if (options.scenario) {
    return scenario::loadScenario(*options.scenario);
  }
  const EmbeddedScenario& e = embeddedDefault();
  return scenario::parseScenario(e.scenario_yaml, "<embedded>/scenarios/" + e.scenario_name, ".");
}

struct DriverSetup {
  std::unique_ptr<driver::Driver> driver;
  driver::PlanFollower* follower = nullptr;  // set when the driver runs a planner
};

DriverSetup makeDriver(const std::string& name, const std::string& controller, const scenario::Scenario& s,
                       const road::Road& road, bool record_particles) {
  DriverSetup out;
  if (name == "lanekeep") {
    out.driver = std::make_unique<driver::LaneKeep>(road, s.ego.vehicle, s.ego.driver.lanekeep, s.preferred_lane);
    return out;
  }
  const planner::PfParams& pf = s.ego.driver.pf;
  std::unique_ptr<planner::Planner> p;
  if (name == "pf") {
    auto pfp = std::make_unique<planner::PfPlanner>(pf, s.ego.vehicle, s.seed);
    pfp->recordParticles(record_particles);
    p = std::move(pfp);
  } else if (name == "rrt" || name == "sst" || name == "rrtstar") {
    // The baselines plan the same problem on the same schedule under the same budget.
    p = baselines::makeOmplPlanner(name, pf, s.ego.vehicle, s.seed);
  } else {
    throw InputError("--planner: \"" + name + "\" is not available");
  }
  if (auto silent = faultWindows(s, scenario::FaultKind::kPlannerSilent); !silent.empty()) {
    p = std::make_unique<SilencedPlanner>(std::move(p), std::move(silent));
  }
  driver::PlanSchedule schedule;
  schedule.exec_s = pf.exec_s;
  schedule.compute_s = pf.compute_s;
  schedule.step_s = pf.step_s;
  schedule.horizon_s = pf.horizon_s;
  schedule.sim_step_s = s.step_s;
  schedule.margins = pf.margins;
  auto follower = std::make_unique<driver::PlanFollower>(road, s.ego.vehicle, std::move(p), schedule, pf.budget,
                                                         s.preferred_lane, pf.nominal_speed_mps,
                                                         s.ego.driver.prediction, makeTracker(controller, s));
  out.follower = follower.get();
  out.driver = std::move(follower);
  return out;
}

eval::PlannerSummary summarize(const driver::PlannerStats& st) {
  eval::PlannerSummary p;
  p.planner_cycles = st.cycles;
  p.fallbacks = st.fallbacks;
  p.planner_failures = st.planner_failures;
  p.early_cycles = st.early_cycles;
  p.kept_committed = st.kept_committed;
  p.brake_fallbacks = st.brake_fallbacks;
  p.plan_time_p50_ms = eval::percentile(st.plan_time_ms, 0.5);
  p.plan_time_p99_ms = eval::percentile(st.plan_time_ms, 0.99);
  p.plan_time_max_ms = eval::percentile(st.plan_time_ms, 1.0);
  p.calls_per_cycle_mean = st.cycles > 0 ? static_cast<double>(st.calls) / st.cycles : 0.0;
  double cost = 0.0;
  for (double c : st.plan_cost) cost += c;
  p.plan_cost_mean = st.plan_cost.empty() ? 0.0 : cost / static_cast<double>(st.plan_cost.size());
  p.tracker_failures = st.tracker_failures;
  p.track_time_p50_ms = eval::percentile(st.track_time_ms, 0.5);
  p.track_time_p99_ms = eval::percentile(st.track_time_ms, 0.99);
  p.track_time_max_ms = eval::percentile(st.track_time_ms, 1.0);
  return p;
}

// The ego's start: body centre on the lane centre at s, heading along the lane, steering on its curvature.
model::State startState(const scenario::Scenario& s, const road::Road& road) {
  const model::VehicleGeometry& g = s.ego.vehicle.geometry;
  const double d = road.laneOffset(s.ego.start.lane);
  const road::Pose centre = road.toWorld(road.wrap(s.ego.start.s_m), d);
  const double kappa_lane = road.laneCurvature(road.wrap(s.ego.start.s_m), s.ego.start.lane);
  model::State x;
  x[model::kPX] = centre.position.x() - g.centreOffset() * std::cos(centre.heading_rad);
  x[model::kPY] = centre.position.y() - g.centreOffset() * std::sin(centre.heading_rad);
  x[model::kPsi] = centre.heading_rad;
  x[model::kVx] = s.ego.start.speed_mps;
  x[model::kDelta] = std::clamp(std::atan(g.wheelbase_m * kappa_lane), -s.ego.vehicle.limits.max_steer_rad,
                                s.ego.vehicle.limits.max_steer_rad);
  return x;
}

// trace.csv's OV columns: where the nearest OV is along the road, and the leader in the ego's lane (the
// one of the TTC).
void fillOvColumns(const road::Road& road, const road::FrenetPoint& f, const std::vector<sim::OvObservation>& ovs,
                   const planner::Leader& leader, eval::TraceRow& row) {
  for (const sim::OvObservation& o : ovs) {
    if (o.id == row.nearest_ov) row.nearest_ds_m = road.deltaS(road.toFrenet(o.centre).s, f.s);
  }
  if (leader.index >= 0) {
    row.lead_ov = ovs[static_cast<std::size_t>(leader.index)].id;
    row.lead_gap_m = leader.gap_m;
    row.lead_v_mps = leader.speed_mps;
  }
}

// events.csv: the run's behaviour events, extracted from its trace.
void writeEvents(const std::filesystem::path& out_dir, int preferred_lane, double nominal_speed_mps) {
  eval::EventParams p;
  p.preferred_lane = preferred_lane;
  p.nominal_speed_mps = nominal_speed_mps;
  eval::writeEventsCsv(out_dir / "events.csv", eval::extractEvents(eval::readTraceSamples(out_dir / "trace.csv"), p));
}

void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
}

// Writes a sibling file, then renames it over `file`: a reader (or a killed run) never sees half a file.
void writeFileAtomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  writeText(tmp, text);
  std::error_code ec;
  std::filesystem::rename(tmp, file, ec);
  if (ec) spdlog::error("{}: cannot write: {}", file.string(), ec.message());
}

// Who caused a contact, by the simple rule of the safety sweep. Not the ego when it was standing
// (< 0.5 m/s); when the OV hit it from behind (the OV's centre behind the ego's rear bumper, in the ego's
// frame, and the OV not slower than the ego); or when the OV cut in: it changed into the ego's lane ahead
// of it less than kCutInWindow_s before the contact, with a time to collision below kCutInTtc_s then.
class FaultJudge {
 public:
  void observe(double t_s, const road::Road& road, const road::FrenetPoint& ego_f, int ego_lane, double ego_speed_mps,
               double ego_half_length_m, const std::vector<sim::OvObservation>& ovs) {
    for (const sim::OvObservation& o : ovs) {
      const auto [it, fresh] = lane_.try_emplace(o.id, o.lane);
      if (!fresh && it->second != o.lane && o.lane == ego_lane) {
        const double ahead = road.deltaS(road.toFrenet(o.centre).s, ego_f.s);
        const double gap = ahead - ego_half_length_m - 0.5 * o.length_m;
        const double closing = ego_speed_mps - o.speed_mps;
        if (ahead > 0.0) {
          cut_in_[o.id] = {t_s, closing > 0.0 ? std::max(gap, 0.0) / closing : std::numeric_limits<double>::infinity()};
        }
      }
      it->second = o.lane;
    }
  }

  // Empty when the ego is at fault, else why it is not.
  std::string notEgoFault(double t_s, const geometry::OrientedBox& ego, double ego_speed_mps,
                          const sim::OvObservation& ov) const {
    constexpr double kStandingMps = 0.5;
    if (ego_speed_mps < kStandingMps) return "the ego was standing";
    const geometry::Vec2 heading(std::cos(ego.heading_rad), std::sin(ego.heading_rad));
    const double behind_m = -(ov.centre - ego.centre).dot(heading);
    if (behind_m > ego.half_length_m && ov.speed_mps >= ego_speed_mps) return "hit from behind";
    const auto c = cut_in_.find(ov.id);
    if (c != cut_in_.end() && t_s - c->second.t_s < kCutInWindow_s && c->second.ttc_s < kCutInTtc_s) {
      char why[96];
      std::snprintf(why, sizeof(why), "cut in at t = %.2f s with a TTC of %.2f s", c->second.t_s, c->second.ttc_s);
      return why;
    }
    return {};
  }

 private:
  static constexpr double kCutInWindow_s = 5.0;
  static constexpr double kCutInTtc_s = 2.0;
  struct CutIn {
    double t_s = 0.0;
    double ttc_s = 0.0;
  };
  std::map<std::string, int> lane_;  // SUMO lane index of each OV at the last step
  std::map<std::string, CutIn> cut_in_;
};

// OVs that left the simulation, or moved further in one step than they could drive, without a scheduled
// event saying so (SUMO removes or teleports a vehicle it considers stuck): each becomes an incident.
void noticeIncidents(const std::vector<sim::OvObservation>& ovs, double t_s, double dt_s,
                     std::map<std::string, geometry::Vec2>& last_seen, std::set<std::string>& expected_gone,
                     std::set<std::string>& expected_jump, eval::MetricsRecorder& recorder) {
  constexpr double kJumpSlack_m = 5.0;
  std::map<std::string, geometry::Vec2> seen;
  for (const sim::OvObservation& o : ovs) {
    seen.emplace(o.id, o.centre);
    const auto it = last_seen.find(o.id);
    if (it == last_seen.end()) continue;
    if ((o.centre - it->second).norm() > o.speed_mps * dt_s + kJumpSlack_m && expected_jump.erase(o.id) == 0) {
      recorder.addIncident(t_s, o.id + " jumped " + std::to_string((o.centre - it->second).norm()) + " m");
    }
  }
  for (const auto& [id, position] : last_seen) {
    if (seen.count(id) == 0 && expected_gone.erase(id) == 0) recorder.addIncident(t_s, id + " left the simulation");
  }
  last_seen = std::move(seen);
}

}  // namespace

const std::vector<std::string>& availablePlanners() {
  static const std::vector<std::string> names = {"lanekeep", "pf", "rrt", "sst", "rrtstar"};
  return names;
}

RunResult runScenario(const RunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  if (options.duration_s && !(std::isfinite(*options.duration_s) && *options.duration_s > 0.0 &&
                              *options.duration_s <= scenario::kMaxDurationS)) {
    throw InputError(fmt::format("--duration: must be a finite number > 0 and <= {:g} s", scenario::kMaxDurationS));
  }
  if (options.seed && *options.seed > scenario::kMaxSeed) {
    throw InputError("--seed: must be an integer from 0 to " + std::to_string(scenario::kMaxSeed) +
                     " (SUMO's seed is a signed 32-bit integer)");
  }
  scenario::Scenario s = loadRequested(options);
  if (s.seed > scenario::kMaxSeed) {
    throw InputError(s.file.string() + ": seed: must be <= " + std::to_string(scenario::kMaxSeed) +
                     " (SUMO's seed is a signed 32-bit integer)");
  }
  if (options.seed) s.seed = *options.seed;
  if (options.duration_s) {
    if (*options.duration_s < s.step_s) {
      throw InputError(fmt::format("--duration: must be at least one step (step_s = {:g} s)", s.step_s));
    }
    s.duration_s = *options.duration_s;
  }
  if (options.budget) {
    if (*options.budget == "deterministic") {
      s.ego.driver.pf.budget.kind = planner::Budget::Kind::kDeterministic;
    } else if (*options.budget == "realtime") {
      s.ego.driver.pf.budget.kind = planner::Budget::Kind::kRealTime;
    } else {
      throw InputError("--budget: must be deterministic or realtime, got \"" + *options.budget + "\"");
    }
  }
  if (options.screenshot && !options.gui) {
    throw InputError("--screenshot: needs --gui");
  }
  if (!(std::isfinite(options.gui_delay_ms) && options.gui_delay_ms >= 0.0)) {
    throw InputError("--gui-delay: must be a finite number >= 0");
  }
  const std::string planner = options.planner.value_or(s.ego.driver.name);
  if (std::find(availablePlanners().begin(), availablePlanners().end(), planner) == availablePlanners().end()) {
    std::string list;
    for (const auto& p : availablePlanners()) list += (list.empty() ? "" : ", ") + p;
    throw InputError("--planner: unknown planner \"" + planner + "\" (available: " + list + ")");
  }
  const std::filesystem::path out_dir = options.out_dir.value_or(
      std::filesystem::path("runs") / (s.name + "-" + planner + "-seed" + std::to_string(s.seed)));
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    throw InputError(out_dir.string() + ": cannot create the run directory: " + ec.message());
  }
  if (!options.scenario) {
    const EmbeddedScenario& e = embeddedDefault();
    s.net = out_dir / e.net_name;
    writeText(s.net, e.net_xml);
  }
  const std::string file = s.file.string();

  sim::SumoOptions so;
  so.net = s.net;
  so.net_display = file + ": net";
  so.step_s = s.step_s;
  so.seed = s.seed;
  so.fcd_output = out_dir / "fcd.xml";
  so.log_file = out_dir / "sumo.log";
  so.ssm_output = out_dir / "ssm.xml";
  so.gui = options.gui;
  so.gui_delay_ms = options.gui_delay_ms;
  const std::unique_ptr<sim::SumoBridge> bridge = sim::SumoBridge::start(so);

  const std::vector<std::string> edges = bridge->circuitEdges(s.route, file + ": route");
  const road::Road road = bridge->buildRoad(edges, file + ": net");
  if (road.laneCount() < 2) {
    throw InputError(file + ": net: the circuit needs at least two lanes; " + s.net.string() + " has " +
                     std::to_string(road.laneCount()));
  }
  scenario::validateAgainstRoad(s, road.laneCount(), road.length(), [&road](int lane) { return road.laneWidth(lane); });

  const model::VehicleParams& vp = s.ego.vehicle;
  const model::VehicleGeometry& g = vp.geometry;
  model::State x = startState(s, road);
  const std::string controller = options.controller.value_or(s.ego.driver.controller);
  if (controller != "nmpc" && controller != "feedforward") {
    throw InputError("--controller: must be nmpc or feedforward, got \"" + controller + "\"");
  }
  // The live view draws the particles too; recording them changes no plan.
  DriverSetup setup = makeDriver(planner, controller, s, road, options.particles || bridge->hasGui());
  driver::Driver* drv = setup.driver.get();
  std::optional<eval::PlanWriter> plans;
  std::optional<LiveView> view;
  if (bridge->hasGui()) view.emplace(*bridge);
  if (setup.follower) {
    plans.emplace(out_dir / "plans.csv", options.particles ? out_dir / "particles.csv" : std::filesystem::path());
    setup.follower->onPlan([&plans, &view](double t, const planner::PlanResult& r) {
      plans->write(t, r);
      if (view) view->show(r);
    });
  }

  model::Plant plant(vp, s.ego.plant, x, s.seed ^ 0x5eed0f9a1a47ULL);
  bridge->addOvs(road, s.ovs, s.duration_s);
  bridge->addEgo(road, x, g);
  bridge->step();  // inserts everything
  const double t0 = bridge->time();
  for (const auto& ov : s.ovs) {
    bool present = false;
    for (const auto& o : bridge->readOvs()) present = present || o.id == ov.id;
    if (!present) {
      throw InputError(file + ": ovs: \"" + ov.id + "\" could not be inserted (its start is blocked)");
    }
  }

  eval::TraceWriter trace(out_dir / "trace.csv", static_cast<int>(std::ceil(1.0 / s.step_s)));
  const double nominal_speed = planner == "lanekeep" ? std::min(s.ego.driver.lanekeep.desired_speed_mps, vp.limits.max_speed_mps)
                                                    : s.ego.driver.pf.nominal_speed_mps;
  eval::MetricsRecorder recorder(s.name, planner, s.seed, nominal_speed, s.step_s);
  // A repeatable run (deterministic budget, or no planner) keeps the wall-clock fields out of
  // metrics.json so that reruns give the same bytes; timing.json always has them.
  const bool repeatable = planner == "lanekeep" || s.ego.driver.pf.budget.kind == planner::Budget::Kind::kDeterministic;
  // metrics.json, rewritten every kSnapshotEvery_s of simulated time while the run goes (status
  // "running"), so that whatever stops the process leaves the metrics up to then.
  constexpr double kSnapshotEvery_s = 5.0;
  const auto writeMetrics = [&](const std::string& status, bool with_ssm) {
    eval::RunMetrics m = recorder.finish(s.expectations, 0.0);
    m.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    if (with_ssm) m.ssm = eval::readSsm(so.ssm_output);
    if (setup.follower) {
      m.planner_summary = summarize(setup.follower->stats());
      m.planner_summary->controller = setup.follower->trackerName();
    }
    if (status != "ok") {
      m.status = status;
      m.expectations_met = false;
    }
    writeFileAtomically(out_dir / "metrics.json", eval::toJson(m, !repeatable));
    writeFileAtomically(out_dir / "timing.json", eval::timingJson(m));
    return m;
  };
  model::State x_prev = x;
  std::vector<std::size_t> next_event(s.ovs.size(), 0);
  std::size_t next_fault = 0;
  const double dt = s.step_s;
  int hint = -1;
  double last_s = road.toFrenet(planner::egoBox(x, g).centre).s;
  double next_snapshot_s = kSnapshotEvery_s;
  // Where each OV was at the last step, to notice OVs that vanish or jump without a scheduled event.
  std::map<std::string, geometry::Vec2> last_seen;
  std::set<std::string> expected_gone;
  std::set<std::string> expected_jump;
  FaultJudge judge;
  RunResult result;
  result.out_dir = out_dir;

  try {
    for (;;) {
      const double t = bridge->time() - t0;
      if (!bridge->egoPresent()) {
        throw SimulatorError("SUMO no longer has the ego at t = " + std::to_string(t) + " s");
      }
      const std::vector<sim::OvObservation> ovs = bridge->readOvs();
      noticeIncidents(ovs, t, dt, last_seen, expected_gone, expected_jump, recorder);

      // Measure at t.
      const geometry::OrientedBox ego_box = planner::egoBox(x, g);
      const road::FrenetPoint f = road.toFrenet(ego_box.centre, &hint);
      eval::StepSample sample;
      sample.t_s = t;
      sample.speed_mps = x[model::kVx];
      sample.yaw_rad = x[model::kPsi];
      sample.ds_m = road.deltaS(f.s, last_s);
      last_s = f.s;
      sample.lane = road.laneAt(f.d);
      for (const geometry::Vec2& c : ego_box.corners()) {
        sample.off_road = sample.off_road || road.boundary(c) > 0.0;
      }
      sample.min_gap_m = std::numeric_limits<double>::infinity();
      std::string nearest;
      for (const sim::OvObservation& o : ovs) {
        const double gap = geometry::distance(ego_box, o.box());
        if (gap < sample.min_gap_m) {
          sample.min_gap_m = gap;
          nearest = o.id;
        }
        if (geometry::overlaps(ego_box, o.box())) {
          sample.colliding.insert(o.id);
        }
      }
      for (const std::string& id : bridge->egoCollisions()) {
        sample.colliding.insert(id);
        sample.sumo_colliding.insert(id);
      }
      judge.observe(t, road, f, road.nearestLane(f.d), x[model::kVx], 0.5 * g.length_m, ovs);
      for (const sim::OvObservation& o : ovs) {
        if (!sample.colliding.count(o.id)) continue;
        if (std::string why = judge.notEgoFault(t, ego_box, x[model::kVx], o); !why.empty()) {
          sample.not_ego_fault[o.id] = std::move(why);
        }
      }
      // Time to collision with the leader: the nearest OV ahead whose box reaches into the ego's lane.
      sample.ttc_s = std::numeric_limits<double>::infinity();
      const int ego_lane = road.nearestLane(f.d);
      std::vector<prediction::ObstacleState> ov_states;
      ov_states.reserve(ovs.size());
      for (const sim::OvObservation& o : ovs) {
        ov_states.push_back({o.id, o.centre, o.heading_rad, o.speed_mps, o.length_m, o.width_m});
      }
      const planner::Leader leader =
          planner::nearestLeader(road, f.s, 0.5 * g.length_m, planner::laneStrip(road, ego_lane), ov_states);
      if (leader.index >= 0 && x[model::kVx] > leader.speed_mps) {
        sample.ttc_s = std::max(leader.gap_m, 0.0) / (x[model::kVx] - leader.speed_mps);
      }
      sample.accel_mps2 = (x[model::kVx] - x_prev[model::kVx]) / dt;
      sample.steer_rate_rad_s = (x[model::kDelta] - x_prev[model::kDelta]) / dt;
      sample.lat_accel_mps2 = x[model::kVx] * x[model::kVx] * std::tan(x[model::kDelta]) / g.wheelbase_m;
      sample.lane_error_m = f.d - road.laneOffset(ego_lane);
      sample.in_preferred_lane = sample.lane == s.preferred_lane;
      x_prev = x;
      recorder.add(sample);

      // Act.
      driver::Observation obs;
      obs.t_s = t;
      obs.ego = plant.measured();
      obs.ovs = std::move(ov_states);
      const model::Input u = model::clampInput(obs.ego, drv->act(obs), dt, vp);

      eval::TraceRow row;
      row.t_s = t;
      row.x = x;
      row.u = u;
      row.lane = sample.lane;
      row.s_m = f.s;
      row.d_m = f.d;
      row.distance_m = recorder.current().distance_m;
      row.nearest_ov = nearest;
      row.gap_m = sample.min_gap_m;
      row.collision = !sample.colliding.empty();
      row.off_road = sample.off_road;
      fillOvColumns(road, f, ovs, leader, row);
      if (setup.follower && setup.follower->lastStep().has_plan) {
        // Plan vs executed motion: steering, speed, and the lateral offset from the plan's position.
        const driver::StepTracking& st = setup.follower->lastStep();
        const model::State& ref = st.reference;
        row.has_reference = true;
        row.ref_delta_rad = ref[model::kDelta];
        row.ref_v_mps = ref[model::kVx];
        row.has_prediction = st.output.has_prediction;
        row.pred_delta_rad = st.output.predicted_steer_rad;
        row.pred_v_mps = st.output.predicted_speed_mps;
        const double lateral = -(x[model::kPX] - ref[model::kPX]) * std::sin(ref[model::kPsi]) +
                               (x[model::kPY] - ref[model::kPY]) * std::cos(ref[model::kPsi]);
        recorder.addTracking(x[model::kDelta] - ref[model::kDelta], x[model::kVx] - ref[model::kVx], lateral);
      }
      trace.write(row);

      if (t >= s.duration_s - 0.5 * dt) {
        break;
      }
      if (t + kTimeEps >= next_snapshot_s) {
        trace.flush();
        writeMetrics("running", false);
        next_snapshot_s += kSnapshotEvery_s;
      }
      // Scheduled OV events due now take effect in this step.
      for (std::size_t i = 0; i < s.ovs.size(); ++i) {
        const auto& events = s.ovs[i].events;
        while (next_event[i] < events.size() && events[next_event[i]].t_s <= t + kTimeEps) {
          const scenario::OvEvent& ev = events[next_event[i]];
          if (!bridge->applyEvent(road, s.ovs[i], ev)) {
            spdlog::warn("t = {:.3f} s: {} is not in the simulation; its event is skipped", t, s.ovs[i].id);
          } else if (ev.action == scenario::EventAction::kRemove || ev.action == scenario::EventAction::kTeleport) {
            const bool removed = ev.action == scenario::EventAction::kRemove;
            (removed ? expected_gone : expected_jump).insert(s.ovs[i].id);
            recorder.addIncident(t, "event: " + s.ovs[i].id + (removed ? " removed" : " teleported"));
          }
          ++next_event[i];
        }
      }
      if (options.screenshot && t + 1.5 * dt >= s.duration_s) {
        bridge->screenshot(*options.screenshot);  // written during the last step
      }
      // The plant: the ego's own model moves it; SUMO only shows it to the others.
      plant.step(u, dt);
      x = plant.state();
      bridge->placeEgo(road, x, g);
      // Injected faults due now.
      for (; next_fault < s.faults.size() && s.faults[next_fault].t_s <= t + kTimeEps; ++next_fault) {
        const scenario::Fault& fault = s.faults[next_fault];
        recorder.addIncident(t, "fault: " + std::string(scenario::faultKindInfo(fault.kind).name));
        if (fault.kind == scenario::FaultKind::kRemoveEgo) bridge->removeEgo();
        if (fault.kind == scenario::FaultKind::kSumoError) bridge->raiseError();
      }
      bridge->step();
    }
  } catch (const std::exception& e) {
    // SUMO failed or lost the ego (or something else went wrong mid-run): keep what was measured.
    const bool simulator = dynamic_cast<const SimulatorError*>(&e) != nullptr;
    spdlog::error("{}", e.what());
    trace.flush();
    bridge->close();
    result.exit_code = kExitSimulatorFailure;
    result.metrics = writeMetrics(std::string(simulator ? "simulator_error: " : "error: ") + e.what(), true);
    writeEvents(out_dir, s.preferred_lane, nominal_speed);
    return result;
  }
  trace.flush();
  bridge->close();
  result.metrics = writeMetrics("ok", true);
  writeEvents(out_dir, s.preferred_lane, nominal_speed);
  result.exit_code = result.metrics.expectations_met ? kExitOk : kExitExpectationMissed;
  return result;
}

}  // namespace pfdrive::app
