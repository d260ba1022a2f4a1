#include "app/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <thread>

#include <spdlog/spdlog.h>

#include "app/embedded.hpp"
#include "common/errors.hpp"
#include "control/blas_libraries.hpp"
#include "control/controllers.hpp"
#include "eval/events.hpp"
#include "planner/common/safety.hpp"
#include "scenario/loader.hpp"

namespace pfdrive::app {

namespace {

constexpr int kMaxThreads = 256;  // --threads

constexpr double kTimeEps = 1e-9;
constexpr double kStartBlockedMaxS = 60.0;  // how long the ego waits for SUMO's traffic to clear its start [s]
constexpr std::uint64_t kPlantSeedSalt = 0x5eed0f9a1a47ULL;  // the plant's noise: its own stream of the seed

// A repeatable run gives another machine's bytes only on the same BLAS and LAPACK under the NMPC
// (control/blas_libraries.hpp): said once per process when they are not the reference libraries.
void warnUnlessReferenceLinearAlgebra() {
  static const bool warned = [] {
    const control::LinearAlgebraLibraries libs = control::linearAlgebraLibraries();
    if (libs.reference) return false;
    spdlog::warn(
        "the NMPC runs on BLAS {} and LAPACK {}, not the reference libraries {} and {} (Debian: libblas3, "
        "liblapack3): the bytes of this run may differ from another machine's",
        libs.blas.empty() ? "(none)" : libs.blas, libs.lapack.empty() ? "(none)" : libs.lapack,
        libs.reference_blas.empty() ? "(not found at build)" : libs.reference_blas,
        libs.reference_lapack.empty() ? "(not found at build)" : libs.reference_lapack);
    return true;
  }();
  (void)warned;
}

// Loads the scenario named by the options, or the embedded default (whose net is written to the run
// directory once that is known).
scenario::Scenario loadRequested(const RunOptions& options) {
  if (options.sumocfg) {
    if (options.scenario) throw InputError("--sumocfg: takes no SCENARIO file (the configuration is the scenario)");
    if (options.ego_route && options.ego_route->empty()) throw InputError("--ego-route: must name at least one edge");
    if (options.ego_id && options.ego_id->empty()) throw InputError("--ego-id: must name a vehicle of the demand");
    return scenario::sumocfgScenario(*options.sumocfg, options.ego_route.value_or(std::vector<std::string>{}),
                                     options.ego_id.value_or(std::string()));
  }
  if (options.ego_route) throw InputError("--ego-route: needs --sumocfg");
  if (options.ego_id) throw InputError("--ego-id: needs --sumocfg (in a scenario: ego.sumo_id)");
  if (options.scenario) {
    return scenario::loadScenario(*options.scenario);
  }
  const EmbeddedScenario& e = embeddedDefault();
  return scenario::parseScenario(e.scenario_yaml, "<embedded>/scenarios/" + e.scenario_name, ".");
}

// The scenario the options ask for, with --seed, --duration and the budget applied; the options checked.
scenario::Scenario configuredScenario(const RunOptions& options) {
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
    scenario::checkRunWork(s, "--duration");
  }
  if (options.ego_speed_mps) {
    const double v = *options.ego_speed_mps;
    const double top = s.ego.vehicle.limits.max_speed_mps;
    if (!(std::isfinite(v) && v > 0.0 && v <= top)) {
      throw InputError(
          fmt::format("--ego-speed: must be above 0 and at most the ego's top speed {:g} m/s, got {:g}", top, v));
    }
    s.ego.driver.pf.nominal_speed_mps = v;
    s.ego.driver.lanekeep.desired_speed_mps = v;
  }
  if (options.budget) s.ego.driver.pf.budget.kind = budgetOption(*options.budget);
  if (options.budget_calls) scenario::overrideBudgetCalls(s, *options.budget_calls, "--budget-calls");
  if (options.budget_wall_s) scenario::overrideBudgetWall(s, *options.budget_wall_s, "--budget-wall-s");
  if (options.threads && !(*options.threads >= 1 && *options.threads <= kMaxThreads)) {
    throw InputError("--threads: must be from 1 to " + std::to_string(kMaxThreads) + ", got " +
                     std::to_string(*options.threads));
  }
  if (!s.ego.sumo_id.empty() && options.ego_depart_s) {
    throw InputError("--ego-depart: not with " + s.ego.sumo_id_key +
                     " (the ego departs when SUMO departs that vehicle)");
  }
  if (options.screenshot && !options.gui) {
    throw InputError("--screenshot: needs --gui");
  }
  if (!(std::isfinite(options.gui_delay_ms) && options.gui_delay_ms >= 0.0)) {
    throw InputError("--gui-delay: must be a finite number >= 0");
  }
  return s;
}

int planThreads(const RunOptions& options, const scenario::Scenario& s) {
  if (options.threads) return *options.threads;
  if (s.ego.driver.pf.budget.kind == planner::Budget::Kind::kDeterministic) return 1;
  return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

const planner::PlannerInfo& plannerFor(const RunOptions& options, const scenario::Scenario& s) {
  return plannerOption("--planner", options.planner.value_or(s.ego.driver.name));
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

}  // namespace

void clearRunOutputs(const std::filesystem::path& out_dir) {
  static constexpr const char* kRunOutputs[] = {"metrics.json", "timing.json",   "trace.csv",
                                                "plans.csv",    "particles.csv", "events.csv",
                                                "fcd.xml",      "sumo.log",      "ssm.xml"};
  std::error_code ec;
  if (!std::filesystem::is_directory(out_dir, ec)) return;
  int removed = 0;
  for (const char* name : kRunOutputs) {
    for (const std::string& file : {std::string(name), std::string(name) + ".tmp"}) {
      ec.clear();
      if (std::filesystem::remove(out_dir / file, ec)) ++removed;
      if (ec) throw InputError(out_dir.string() + ": cannot clear the earlier run's " + file + ": " + ec.message());
    }
  }
  if (removed > 0) spdlog::info("{}: removed {} output file(s) of an earlier run", out_dir.string(), removed);
}

namespace {

// Creates the run directory (default runs/<scenario>-<planner>-seed<N>), without an earlier run's outputs
// (a --out directory runScenario has cleared before the scenario was read); the embedded default's net is
// written there and s.net names it.
std::filesystem::path openRunDirectory(const RunOptions& options, scenario::Scenario& s, std::string_view planner) {
  const std::filesystem::path out_dir = options.out_dir.value_or(
      std::filesystem::path("runs") / (s.name + "-" + std::string(planner) + "-seed" + std::to_string(s.seed)));
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    throw InputError(out_dir.string() + ": cannot create the run directory: " + ec.message());
  }
  if (!options.out_dir) clearRunOutputs(out_dir);
  if (!options.scenario && !options.sumocfg) {
    const EmbeddedScenario& e = embeddedDefault();
    s.net = out_dir / e.net_name;
    writeText(s.net, e.net_xml);
  }
  return out_dir;
}

sim::SumoOptions sumoOptions(const RunOptions& options, const scenario::Scenario& s,
                             const std::filesystem::path& out_dir) {
  sim::SumoOptions so;
  so.net = s.net;
  if (!s.ego.sumo_id.empty()) so.ego_id = s.ego.sumo_id;
  so.net_display = s.file.string() + ": net";
  so.step_s = s.step_s;
  so.seed = s.seed;
  if (options.fcd) so.fcd_output = out_dir / "fcd.xml";
  so.log_file = out_dir / "sumo.log";
  so.ssm_output = out_dir / "ssm.xml";
  so.demand = s.sumo;
  so.demand_display = s.file.string() + ": sumo";
  so.gui = options.gui;
  so.gui_delay_ms = options.gui_delay_ms;
  return so;
}

// The ego's start where SUMO departed the demand's vehicle it takes over, at the start of the road.
void startAtDeparture(const sim::SumoBridge::Departure& d, const road::Road& road, scenario::Scenario& s) {
  scenario::EgoSpec& ego = s.ego;
  ego.start.lane = road.laneOfSimIndex(0, d.sim_lane);
  if (ego.start.lane < 0) {
    throw InputError(s.file.string() + ": " + ego.sumo_id_key + ": \"" + ego.sumo_id + "\" departs on lane " +
                     std::to_string(d.sim_lane) + " of edge \"" + road.edges().front().id +
                     "\", which is closed to passenger cars");
  }
  const double half_length = 0.5 * ego.vehicle.geometry.length_m;
  // Its front bumper where that vehicle's was; its rear on the road.
  ego.start.s_m = std::max(road.sAt({0, d.front_pos_m}) - half_length, half_length);
  ego.start.speed_mps = std::clamp(d.speed_mps, 0.0, ego.vehicle.limits.max_speed_mps);
}

// The road as SUMO has it (the route of the ego's vehicle of the demand once SUMO departs it, with the ego's
// start there), checked against the scenario.
road::Road circuitRoad(sim::SumoBridge& bridge, scenario::Scenario& s) {
  const std::string file = s.file.string();
  std::optional<sim::SumoBridge::Departure> departure;
  if (!s.ego.sumo_id.empty()) {
    spdlog::info("SUMO's traffic runs until it departs \"{}\", which the ego takes over", s.ego.sumo_id);
    departure = bridge.awaitDeparture(file + ": " + s.ego.sumo_id_key);
  }
  const std::vector<std::string> route = departure              ? departure->route
                                         : s.route_from.empty() ? s.route
                                                                : bridge.findRoute(s.route_from, s.route_to, file);
  const std::string route_key = departure              ? s.ego.sumo_id_key
                                : s.route_from.empty() ? s.route_key
                                                       : std::string("from");
  const std::vector<std::string> edges = bridge.circuitEdges(route, file + ": " + route_key);
  road::Road road = bridge.buildRoad(edges, file + ": net");
  if (road.closed() && s.expectations.arrive.value_or(false)) {
    // --sumocfg expects arrival at the end of an open route; on a circuit there is none.
    if (!s.sumo.config.empty() && s.file == s.sumo.config) {
      s.expectations.arrive.reset();
    } else {
      throw InputError(file +
                       ": expectations.arrive: the route is a circuit (its last edge leads into its first); "
                       "the ego never arrives");
    }
  }
  if (departure) startAtDeparture(*departure, road, s);
  if (!s.preferred_lane_given) s.preferred_lane = std::min(s.preferred_lane, road.laneCount() - 1);
  if (!s.ego_lane_given) s.ego.start.lane = road.firstLane(road.wrap(s.ego.start.s_m));
  scenario::validateAgainstRoad(
      s, road.laneCount(), road.length(), [&road](int lane) { return road.narrowestLaneWidth(lane); },
      [&road](double s_m) { return std::pair<int, int>(road.firstLane(s_m), road.lastLane(s_m)); });
  return road;
}

// The ego's start: body centre on the lane centre at s, heading along the lane, steering on its curvature.
model::State startState(const scenario::Scenario& s, const road::Road& road) {
  const model::VehicleGeometry& g = s.ego.vehicle.geometry;
  const double d = road.laneOffset(road.wrap(s.ego.start.s_m), s.ego.start.lane);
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

std::string controllerFor(const RunOptions& options, const scenario::Scenario& s) {
  const std::string controller = options.controller.value_or(s.ego.driver.controller);
  if (control::findController(controller) == nullptr) {
    throw InputError("--controller: must be " + joinedNames(control::kControllers, " or ") + ", got \"" + controller +
                     "\"");
  }
  return controller;
}

eval::PlannerSummary summarize(const driver::PlannerStats& st, const planner::Budget& budget) {
  eval::PlannerSummary p;
  for (const planner::BudgetModeInfo& mode : planner::kBudgetModes) {
    if (mode.kind == budget.kind) p.budget_mode = std::string(mode.name);
  }
  p.budget_calls = budget.calls;
  p.budget_wall_s = budget.wall_s;
  double plan_time = 0.0;
  for (double t : st.plan_time_ms) plan_time += t;
  p.plan_time_mean_ms = st.plan_time_ms.empty() ? 0.0 : plan_time / static_cast<double>(st.plan_time_ms.size());
  const driver::AnytimeCurve& a = st.anytime;
  for (std::size_t j = 0; j < a.cycles.size(); ++j) {
    const double n = a.cycles[j];
    p.anytime.push_back({static_cast<int>(j) + 1, a.time_ms_sum[j] / n, a.found[j] / n,
                         a.found[j] > 0 ? a.cost_sum[j] / a.found[j] : std::nan("")});
  }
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

// events.csv: the run's behaviour events, extracted from its trace.
void writeEvents(const std::filesystem::path& out_dir, int preferred_lane, double nominal_speed_mps) {
  eval::EventParams p;
  p.preferred_lane = preferred_lane;
  p.nominal_speed_mps = nominal_speed_mps;
  eval::writeEventsCsv(out_dir / "events.csv", eval::extractEvents(eval::readTraceSamples(out_dir / "trace.csv"), p));
}

// The OV as the driver and the judge see it, written over `out` (its id keeps its storage).
void toObstacle(const sim::OvObservation& o, prediction::ObstacleState& out) {
  out.id = o.id;
  out.centre = o.centre;
  out.heading_rad = o.heading_rad;
  out.speed_mps = o.speed_mps;
  out.length_m = o.length_m;
  out.width_m = o.width_m;
  out.accel_mps2 = 0.0;  // unknown here: the plan follower estimates it
  out.on_other_link = o.on_other_link;
}

}  // namespace

ClosedLoop::ClosedLoop(const RunOptions& options)
    : options_(options),
      wall_start_(Clock::now()),
      s_(configuredScenario(options)),
      planner_(plannerFor(options, s_)),
      out_dir_(openRunDirectory(options, s_, planner_.name)),
      sumo_(sumoOptions(options, s_, out_dir_)),
      bridge_(sim::SumoBridge::start(sumo_)),
      road_(circuitRoad(*bridge_, s_)),
      x_(startState(s_, road_)),
      // The live view draws the particles too; recording them changes no plan.
      driver_(makeDriver(planner_, controllerFor(options, s_), s_, road_, options.particles || bridge_->hasGui(),
                         planThreads(options, s_))),
      plans_(openPlanWriter()),
      view_(bridge_->hasGui() ? std::optional<LiveView>(std::in_place, *bridge_) : std::nullopt),
      plant_(s_.ego.vehicle, s_.ego.plant, x_, s_.seed ^ kPlantSeedSalt),
      t0_(placeVehicles()),
      trace_(out_dir_ / "trace.csv", static_cast<int>(std::ceil(1.0 / s_.step_s))),
      recorder_(s_.name, std::string(planner_.name), s_.seed, nominalSpeedMps(planner_, s_), s_.step_s),
      repeatable_(repeatable(planner_, s_)),
      judge_(road_, s_.ego.vehicle.geometry, s_.preferred_lane, s_.step_s, x_),
      next_event_(s_.ovs.size() + s_.sumo.vehicles.size(), 0) {
  for (const scenario::OvSpec& ov : s_.ovs) scenario_ids_.push_back(ov.id);
  std::sort(scenario_ids_.begin(), scenario_ids_.end());
  driver::RightOfWayParams rules = s_.ego.right_of_way;
  rules.ego_length_m = s_.ego.vehicle.geometry.length_m;
  right_of_way_ = driver::RightOfWay(rules);
  if (repeatable_) warnUnlessReferenceLinearAlgebra();
  if (driver_.follower) {
    driver_.follower->onPlan([this](double t, const planner::PlanResult& r) {
      plans_->write(t, r);
      if (view_) view_->show(r);
    });
  }
}

// plans.csv (and particles.csv with --particles) when a planner drives.
std::optional<eval::PlanWriter> ClosedLoop::openPlanWriter() const {
  if (!driver_.follower) return std::nullopt;
  return eval::PlanWriter(out_dir_ / "plans.csv",
                          options_.particles ? out_dir_ / "particles.csv" : std::filesystem::path());
}

// Inserts the OVs and the ego, steps SUMO once to place them and checks that every OV is there. Returns
// SUMO's time then: the run's t = 0.
double ClosedLoop::placeVehicles() {
  bridge_->addOvs(road_, s_.ovs, s_.duration_s);
  // SUMO's own traffic runs until the ego departs.
  if (const std::optional<double> depart = options_.ego_depart_s ? options_.ego_depart_s : s_.ego.depart_s) {
    const double depart_s = *depart;
    if (!(std::isfinite(depart_s) && depart_s >= 0.0 && depart_s <= scenario::kMaxDurationS)) {
      throw InputError(fmt::format("--ego-depart: must be a finite time from 0 to {:g} s", scenario::kMaxDurationS));
    }
    while (bridge_->time() + 0.5 * s_.step_s < depart_s) bridge_->step();
  }
  if (!s_.sumo.empty() && s_.ego.sumo_id.empty()) {
    // SUMO's traffic departs in its first step, maybe onto the ego's start: the ego enters once that is clear.
    const double give_up_s = bridge_->time() + kStartBlockedMaxS;
    if (bridge_->time() < 0.5 * s_.step_s) bridge_->step();
    while (bridge_->egoStartBlocked(road_, x_, s_.ego.vehicle.geometry)) {
      if (bridge_->time() > give_up_s) {
        throw InputError(fmt::format("{}: the ego's start stays blocked by SUMO's traffic for {:g} s", s_.file.string(),
                                     kStartBlockedMaxS));
      }
      bridge_->step();
    }
  }
  bridge_->addEgo(road_, x_, s_.ego.vehicle.geometry, s_.ego.sensing_range_m);
  if (driver_.sumo_drives) bridge_->handEgoToSumo(s_.ego.driver.sumo, s_.file.string() + ": ego.driver.sumo");
  bridge_->step();
  std::vector<sim::OvObservation> inserted;
  bridge_->readOvs(inserted);
  for (const scenario::OvSpec& ov : s_.ovs) {
    if (std::none_of(inserted.begin(), inserted.end(), [&](const sim::OvObservation& o) { return o.id == ov.id; })) {
      throw InputError(s_.file.string() + ": ovs: \"" + ov.id + "\" could not be inserted (its start is blocked)");
    }
  }
  return bridge_->time();
}

std::string ClosedLoop::run() {
  for (;;) {
    const double t = bridge_->time() - t0_;
    if (sumo_arrived_) return std::string(eval::kStatusArrived);
    measure(t);
    const model::Input u = act(t);
    record(t, u);
    if (arrived()) return std::string(eval::kStatusArrived);
    if (t >= s_.duration_s - 0.5 * s_.step_s) return std::string(eval::kStatusOk);
    snapshot(t);
    advance(t, u);
  }
}

// On an open road: the ego's front bumper has reached the end of its route.
bool ClosedLoop::arrived() const {
  if (road_.closed()) return false;
  return judge_.frenet().s + 0.5 * s_.ego.vehicle.geometry.length_m >= road_.length();
}

RunResult ClosedLoop::finish(const std::string& status) {
  trace_.flush();
  bridge_->close();
  RunResult result;
  result.out_dir = out_dir_;
  result.metrics = writeMetrics(status, true);
  writeEvents(out_dir_, s_.preferred_lane, nominalSpeedMps(planner_, s_));
  if (!eval::succeeded(status)) {
    result.exit_code = kExitSimulatorFailure;
  } else {
    result.exit_code = result.metrics.expectations_met ? kExitOk : kExitExpectationMissed;
  }
  return result;
}

// Measure at t: the OVs, the ego among them (eval::StepJudge), the OVs that vanished or jumped.
void ClosedLoop::measure(double t) {
  if (!bridge_->egoPresent()) {
    throw SimulatorError("SUMO no longer has the ego at t = " + std::to_string(t) + " s");
  }
  readOvs();
  // An OV at the end of its route leaves the simulation as it should (on an open road).
  for (const std::string& id : bridge_->arrived()) incidents_.expectGone(id);
  incidents_.notice(scenario_obstacles_, t, s_.step_s, recorder_);
  sample_ = judge_.measure(t, x_, judged_, judged_lanes_, bridge_->egoCollisions());
  if (sample_.emergency.empty() && driver_.follower && driver_.follower->brakingInFallback()) {
    sample_.emergency = "brake fallback";
  }
  recorder_.add(sample_);
}

// Act: the driver sees the measured ego state (the plant's sensors) and the OVs.
model::Input ClosedLoop::act(double t) {
  obs_.t_s = t;
  if (driver_.sumo_drives) return sumo_input_;  // what SUMO did over the last step
  obs_.ego = plant_.measured();
  addStopWalls();
  return model::clampInput(obs_.ego, driver_.driver->act(obs_), s_.step_s, s_.ego.vehicle);
}

// The stop walls of the junctions ahead, each a standing box across the paved strip from the stop line on.
void ClosedLoop::addStopWalls() {
  if (!s_.ego.right_of_way.enabled) return;
  constexpr double kWallLengthM = 1.0;
  const double half_length = 0.5 * s_.ego.vehicle.geometry.length_m;
  const road::FrenetPoint& f = judge_.frenet();
  const double front_s = f.s + half_length;
  bridge_->junctionsAhead(road_, front_s, road_.nearestLane(f.s, f.d), s_.ego.right_of_way.range_m, junctions_);
  const std::vector<driver::StopWall> walls = right_of_way_.update(junctions_, obs_.ego[model::kVx]);
  hold_.reset();
  if (!walls.empty()) hold_ = walls.front();
  for (const driver::StopWall& wall : walls) {
    const double s_wall = front_s + wall.distance_m + 0.5 * kWallLengthM;
    const road::Strip paved = road_.paved(road_.wrap(front_s + wall.distance_m - 1.0));
    const road::Pose pose = road_.toWorld(road_.wrap(s_wall), 0.5 * (paved.left_m + paved.right_m));
    prediction::ObstacleState& w = obs_.ovs.emplace_back();
    w.id = std::string("stop wall: ") + wall.reason;
    w.centre = pose.position;
    w.heading_rad = pose.heading_rad;
    w.speed_mps = 0.0;
    w.accel_mps2 = 0.0;
    w.length_m = kWallLengthM;
    w.width_m = paved.left_m - paved.right_m + 1.0;
  }
}

// Record: the step's row of trace.csv, and plan against executed motion in the metrics.
void ClosedLoop::record(double t, const model::Input& u) {
  eval::TraceRow row = traceRow(t, u);
  if (driver_.follower && driver_.follower->lastStep().has_plan) recordTracking(row);
  trace_.write(row);
}

// The trace and metrics.json so far, every kSnapshotEvery_s.
void ClosedLoop::snapshot(double t) {
  reportProgress(t);
  if (t + kTimeEps < next_snapshot_s_) return;
  trace_.flush();
  writeMetrics("running", false);
  next_snapshot_s_ += kSnapshotEvery_s;
}

void ClosedLoop::reportProgress(double t) {
  if (options_.quiet || s_.duration_s < kProgressFrom_s || t + kTimeEps < next_progress_s_) return;
  next_progress_s_ += 0.1 * s_.duration_s;
  if (t < kTimeEps) return;
  const double wall_s = std::chrono::duration<double>(Clock::now() - wall_start_).count();
  spdlog::info("{}: t = {:.0f} of {:.0f} s ({:.0f} %), {:.0f} s of wall time, about {:.0f} s to go", s_.name, t,
               s_.duration_s, 100.0 * t / s_.duration_s, wall_s, wall_s * (s_.duration_s - t) / t);
}

// Advance from t: what is scheduled now, the plant under u, the ego placed in SUMO, faults due, SUMO's step.
void ClosedLoop::advance(double t, const model::Input& u) {
  applyOvEvents(t);
  if (options_.screenshot && t + 1.5 * s_.step_s >= s_.duration_s) {
    bridge_->screenshot(*options_.screenshot);  // written during the last step
  }
  if (driver_.sumo_drives) {
    // SUMO's models move the ego: its state is what SUMO has after the step, the steering angle the one of
    // a single-track car turning at SUMO's yaw rate.
    injectFaults(t);
    bridge_->step();
    const std::vector<std::string>& arrived = bridge_->arrived();
    if (std::find(arrived.begin(), arrived.end(), bridge_->egoId()) != arrived.end()) {
      sumo_arrived_ = true;  // SUMO took it off at the end of its route
      return;
    }
    const model::State before = x_;
    bridge_->readEgo(road_, x_, s_.ego.vehicle.geometry);
    const double yaw_rate = geometry::wrapAngle(x_[model::kPsi] - before[model::kPsi]) / s_.step_s;
    x_[model::kDelta] =
        x_[model::kVx] > 0.1 ? std::atan(s_.ego.vehicle.geometry.wheelbase_m * yaw_rate / x_[model::kVx]) : 0.0;
    sumo_input_ << (x_[model::kVx] - before[model::kVx]) / s_.step_s,
        (x_[model::kDelta] - before[model::kDelta]) / s_.step_s;
    return;
  }
  // The plant: the ego's own model moves it; SUMO only shows it to the others.
  plant_.step(u, s_.step_s);
  x_ = plant_.state();
  bridge_->placeEgo(road_, x_, s_.ego.vehicle.geometry);
  injectFaults(t);
  bridge_->step();
}

void ClosedLoop::readOvs() {
  bridge_->readOvs(scenario_ovs_);
  bridge_->readTraffic(ovs_);
  obs_.ovs.resize(ovs_.size());
  for (std::size_t i = 0; i < ovs_.size(); ++i) toObstacle(ovs_[i], obs_.ovs[i]);
  std::size_t n = 0;
  const auto judge = [&](const sim::OvObservation& o) {
    if (n == judged_.size()) judged_.emplace_back();
    toObstacle(o, judged_[n]);
    if (n == judged_lanes_.size()) judged_lanes_.emplace_back();
    judged_lanes_[n++] = o.lane;
  };
  for (const sim::OvObservation& o : scenario_ovs_) judge(o);
  scenario_obstacles_.assign(judged_.begin(), judged_.begin() + static_cast<std::ptrdiff_t>(n));
  for (const sim::OvObservation& o : ovs_) {
    if (!std::binary_search(scenario_ids_.begin(), scenario_ids_.end(), o.id)) judge(o);
  }
  judged_.resize(n);
  judged_lanes_.resize(n);
}

eval::TraceRow ClosedLoop::traceRow(double t, const model::Input& u) const {
  const road::FrenetPoint& f = judge_.frenet();
  eval::TraceRow row;
  row.t_s = t;
  row.x = x_;
  row.u = u;
  row.lane = sample_.lane;
  row.s_m = f.s;
  row.d_m = f.d;
  row.distance_m = recorder_.current().distance_m;
  row.gap_m = sample_.min_gap_m;
  row.collision = !sample_.colliding.empty();
  row.off_road = sample_.off_road;
  // Where the nearest OV is along the road, and the leader in the ego's lane (the one of the TTC).
  if (const int n = judge_.nearestIndex(); n >= 0) {
    const prediction::ObstacleState& o = judged_[static_cast<std::size_t>(n)];
    row.nearest_ov = o.id;
    row.nearest_ds_m = road_.deltaS(road_.toFrenet(o.centre).s, f.s);
  }
  if (const planner::Leader& leader = judge_.leader(); leader.index >= 0) {
    row.lead_ov = judged_[static_cast<std::size_t>(leader.index)].id;
    row.lead_gap_m = leader.gap_m;
    row.lead_v_mps = leader.speed_mps;
  }
  if (hold_) {
    row.hold = hold_->reason;
    row.hold_m = hold_->distance_m;
  }
  return row;
}

// Plan against executed motion: steering, speed, and the lateral offset from the plan's position.
void ClosedLoop::recordTracking(eval::TraceRow& row) {
  const driver::StepTracking& st = driver_.follower->lastStep();
  const model::State& ref = st.reference;
  row.has_reference = true;
  row.ref_delta_rad = ref[model::kDelta];
  row.ref_v_mps = ref[model::kVx];
  row.has_prediction = st.output.has_prediction;
  row.pred_delta_rad = st.output.predicted_steer_rad;
  row.pred_v_mps = st.output.predicted_speed_mps;
  const double lateral = -(x_[model::kPX] - ref[model::kPX]) * std::sin(ref[model::kPsi]) +
                         (x_[model::kPY] - ref[model::kPY]) * std::cos(ref[model::kPsi]);
  recorder_.addTracking(x_[model::kDelta] - ref[model::kDelta], x_[model::kVx] - ref[model::kVx], lateral);
}

// Scheduled OV events due now take effect in this step.
void ClosedLoop::applyOvEvents(double t) {
  const std::size_t listed = s_.ovs.size();
  for (std::size_t i = 0; i < next_event_.size(); ++i) {
    // The scenario's OVs, then the vehicles of SUMO's demand with events.
    const scenario::OvSpec& ov = i < listed ? s_.ovs[i] : s_.sumo.vehicles[i - listed];
    for (; next_event_[i] < ov.events.size() && ov.events[next_event_[i]].t_s <= t + kTimeEps; ++next_event_[i]) {
      const scenario::OvEvent& ev = ov.events[next_event_[i]];
      if (!bridge_->applyEvent(road_, ov, ev)) {
        spdlog::warn("t = {:.3f} s: {} is not in the simulation; its event is skipped", t, ov.id);
      } else if (ev.action == scenario::EventAction::kRemove) {
        incidents_.expectGone(ov.id);
        recorder_.addIncident(t, "event: " + ov.id + " removed");
      } else if (ev.action == scenario::EventAction::kTeleport) {
        incidents_.expectJump(ov.id);
        recorder_.addIncident(t, "event: " + ov.id + " teleported");
      }
    }
  }
}

// Injected faults due now; the kinds that end the run act on SUMO here, the others in the driver.
void ClosedLoop::injectFaults(double t) {
  for (; next_fault_ < s_.faults.size() && s_.faults[next_fault_].t_s <= t + kTimeEps; ++next_fault_) {
    const scenario::Fault& fault = s_.faults[next_fault_];
    recorder_.addIncident(t, "fault: " + std::string(scenario::faultKindInfo(fault.kind).name));
    if (fault.kind == scenario::FaultKind::kRemoveEgo) bridge_->removeEgo();
    if (fault.kind == scenario::FaultKind::kSumoError) bridge_->raiseError();
  }
}

// metrics.json and timing.json with `status`; a status other than "ok" fails the expectations. A
// repeatable run keeps the wall-clock fields out of metrics.json so that reruns give the same bytes;
// timing.json always has them.
eval::RunMetrics ClosedLoop::writeMetrics(const std::string& status, bool with_ssm) {
  eval::RunMetrics m = recorder_.finish(s_.expectations, 0.0, status);
  m.wall_time_s = std::chrono::duration<double>(Clock::now() - wall_start_).count();
  if (with_ssm) m.ssm = eval::readSsm(sumo_.ssm_output);
  if (driver_.follower) {
    m.planner_summary = summarize(driver_.follower->stats(), s_.ego.driver.pf.budget);
    m.planner_summary->controller = driver_.follower->trackerName();
  }
  writeFileAtomically(out_dir_ / "metrics.json", eval::toJson(m, !repeatable_));
  writeFileAtomically(out_dir_ / "timing.json", eval::timingJson(m));
  return m;
}

}  // namespace pfdrive::app
