#pragma once
// The closed loop of one run: scenario -> SUMO -> measurement -> ego driver -> plant -> SUMO, step after
// step. Each step measures (the OVs from SUMO, the ego's box and Frenet point, the step's sample: how the
// run is judged, eval/judge.hpp), acts (the driver's inputs, clamped to the limits (2)), records (a row of
// trace.csv, the metrics; metrics.json every kSnapshotEvery_s) and advances (the OVs' scheduled events, the
// plant, the ego placed in SUMO, injected faults, SUMO's step). The per-step containers are members,
// refilled in place: a step allocates nothing of its own once they have grown to the OV count.
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/drivers.hpp"
#include "app/live_view.hpp"
#include "app/runner.hpp"
#include "driver/driver.hpp"
#include "eval/judge.hpp"
#include "eval/metrics.hpp"
#include "eval/plan_writer.hpp"
#include "eval/trace_writer.hpp"
#include "model/plant.hpp"
#include "planner/registry.hpp"
#include "road/road.hpp"
#include "scenario/scenario.hpp"
#include "sim/sumo_bridge.hpp"

namespace pfdrive::app {

// The files a run writes into its directory (metrics.json, trace.csv, ...), and their ".tmp" siblings.
// Each run removes those of an earlier run first, so that what it leaves is its own alone: an earlier
// success is never read as the result of a run that failed. Nothing else in the directory is touched.
void clearRunOutputs(const std::filesystem::path& out_dir);

class ClosedLoop {
 public:
  // Sets the run up: the scenario with the options applied, the run directory, SUMO and the road, the
  // driver, the vehicles inserted, the outputs. Throws InputError for bad input (the options, the scenario
  // against the net, a blocked start) and SimulatorError when SUMO cannot start.
  explicit ClosedLoop(const RunOptions& options);
  ClosedLoop(const ClosedLoop&) = delete;
  ClosedLoop& operator=(const ClosedLoop&) = delete;

  // Steps until the scenario's duration ("ok") or, on an open road, until the ego reaches the end of its route
  // ("arrived"), and returns which. Throws what fails on the way (SimulatorError when SUMO fails or loses the
  // ego); everything measured until then stays for finish().
  std::string run();

  // Ends the run with `status` ("ok", or why it stopped): trace.csv flushed, SUMO closed (its outputs
  // complete), metrics.json (status, expectations), timing.json and events.csv written. The exit code is
  // kExitOk or kExitExpectationMissed after "ok", kExitSimulatorFailure after anything else.
  RunResult finish(const std::string& status);

  // metrics.json is rewritten this often [s of simulated time] while the run goes (status "running"), so
  // that whatever stops the process leaves the metrics up to then.
  static constexpr double kSnapshotEvery_s = 5.0;
  // A run of at least this many simulated seconds says how far it is at every tenth of its duration
  // (not with --quiet). The points are in simulated time: no clock decides what is printed.
  static constexpr double kProgressFrom_s = 60.0;

 private:
  using Clock = std::chrono::steady_clock;

  // Set up, in this order (the members below are initialized in it).
  const RunOptions& options_;
  Clock::time_point wall_start_;
  scenario::Scenario s_;
  const planner::PlannerInfo& planner_;
  std::filesystem::path out_dir_;
  sim::SumoOptions sumo_;
  std::unique_ptr<sim::SumoBridge> bridge_;
  road::Road road_;
  model::State x_;  // the plant's true state at the current step
  DriverSetup driver_;
  std::optional<eval::PlanWriter> plans_;  // with a planner
  std::optional<LiveView> view_;           // with --gui
  model::Plant plant_;
  double t0_;  // SUMO's time at the first step
  eval::TraceWriter trace_;
  eval::MetricsRecorder recorder_;
  bool repeatable_;  // metrics.json without wall-clock figures
  eval::StepJudge judge_;
  eval::IncidentWatch incidents_;
  std::vector<std::size_t> next_event_;  // per OV, then per vehicle of sumo.vehicles: its next scheduled event
  std::size_t next_fault_ = 0;
  double next_snapshot_s_ = kSnapshotEvery_s;
  double next_progress_s_ = 0.0;

  // Refilled every step.
  std::vector<sim::OvObservation> scenario_ovs_;  // the scenario's OVs, wherever they are
  std::vector<sim::OvObservation> ovs_;           // the vehicles within the ego's sensing range
  std::vector<std::string> scenario_ids_;         // the scenario's OV ids, sorted
  // What the judge and the incident watch follow: the scenario's OVs first (all of them: the judge knows who
  // changed lanes into the ego's), then the other vehicles within the ego's sensing range; SUMO's lane index of
  // each.
  std::vector<prediction::ObstacleState> judged_;
  std::vector<prediction::ObstacleState> scenario_obstacles_;  // judged_'s first part: the incident watch's
  std::vector<int> judged_lanes_;
  driver::Observation obs_;  // what the driver sees; obs_.ovs: the vehicles within its sensing range
  // Right of way at junctions: the stop walls it asks for are standing obstacles in obs_.ovs (after the
  // vehicles), seen by the driver only, never judged.
  driver::RightOfWay right_of_way_;
  std::vector<driver::JunctionApproach> junctions_;
  std::optional<driver::StopWall> hold_;  // the nearest wall of the last step, for the trace
  eval::StepSample sample_;
  // The `sumo` driver: what SUMO did to the ego over the last step (acceleration, steering rate), and whether
  // SUMO took it off at the end of its route.
  model::Input sumo_input_ = model::Input::Zero();
  bool sumo_arrived_ = false;

  // Set-up steps that need the members declared before them (and only those: they run in the initializer list).
  std::optional<eval::PlanWriter> openPlanWriter() const;
  double placeVehicles();

  // One step at t (time since the first step).
  void measure(double t);
  model::Input act(double t);
  void record(double t, const model::Input& u);
  void snapshot(double t);
  void reportProgress(double t);
  void advance(double t, const model::Input& u);

  void readOvs();
  void addStopWalls();
  bool arrived() const;
  eval::TraceRow traceRow(double t, const model::Input& u) const;
  void recordTracking(eval::TraceRow& row);
  void applyOvEvents(double t);
  void injectFaults(double t);
  eval::RunMetrics writeMetrics(const std::string& status, bool with_ssm);
};

}  // namespace pfdrive::app
