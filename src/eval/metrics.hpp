#pragma once
// Run metrics, accumulated step by step, and the expectations that turn them into the exit code.
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "eval/comfort.hpp"
#include "scenario/scenario.hpp"

namespace pfdrive::eval {

// What the loop measured at one step, after the simulator moved.
struct StepSample {
  double t_s = 0.0;
  double speed_mps = 0.0;                            // of the rear-axle centre, the plant's true state
  double yaw_rad = 0.0;                              // heading psi, the plant's true state (wrapped or not)
  double ds_m = 0.0;                                 // progress along the road since the previous sample
  int lane = -1;                                     // lane of the ego's body centre, -1 off the road
  bool off_road = false;                             // some corner of the ego's box is outside the road (eq. (3))
  double min_gap_m = 0.0;                            // smallest box-to-box distance to any OV (inf with none)
  std::set<std::string> colliding;                   // OVs in contact: SUMO's report or our box overlap
  std::set<std::string> sumo_colliding;              // SUMO's report alone
  std::map<std::string, std::string> not_ego_fault;  // of the colliding: contacts the ego did not cause, and why
  double ttc_s = 0.0;                                // time to collision with the leader in the ego's lane (inf: none)
  double accel_mps2 = 0.0;                           // longitudinal acceleration of the ego over the last step
  double lat_accel_mps2 = 0.0;                       // v^2 tan(delta) / L
  double steer_rate_rad_s = 0.0;                     // over the last step
  double lane_error_m = 0.0;                         // offset from the centre of the lane the ego is in
  bool in_preferred_lane = false;
  double lane_speed_limit_mps = std::numeric_limits<double>::infinity();  // of the lane its front is in
  // Why the ego is in an emergency now (a brake fallback, a cut-in it could not have avoided); empty: none.
  // The comfort bounds are not held in one (ComfortException).
  std::string emergency;
};

// An episode the comfort bounds were not held in: the emergency's first flagged step to its last plus
// kComfortRecoveryS, and its reason.
struct ComfortException {
  double t_start_s = 0.0;
  double t_end_s = 0.0;
  std::string reason;
};
constexpr double kComfortRecoveryS = 1.0;

// The safety figures of SUMO's SSM device for the ego (ssm.xml).
struct SsmSummary {
  int conflicts = 0;
  double min_ttc_s = 0.0;      // inf when SUMO saw no TTC
  double min_pet_s = 0.0;      // inf when none
  double max_drac_mps2 = 0.0;  // 0 when none
};
// Reads ssm.xml; nullopt when the file is absent or has no conflict list.
std::optional<SsmSummary> readSsm(const std::filesystem::path& file);

// What a planner-driven run adds to the metrics.
struct PlannerSummary {
  int planner_cycles = 0;
  int fallbacks = 0;         // cycles without a new safe trajectory
  int kept_committed = 0;    // of which kept the previous plan
  int brake_fallbacks = 0;   // of which braked in lane
  int planner_failures = 0;  // cycles whose planner returned no usable trajectory
  int early_cycles = 0;      // cycles started early because the executed plan met an OV
  double plan_time_p50_ms = 0.0;
  double plan_time_p99_ms = 0.0;
  double plan_time_max_ms = 0.0;
  double plan_time_mean_ms = 0.0;  // the compute time per cycle
  // The budget the planner had per cycle (all planners share it): its mode's name, calls (deterministic) and
  // delta-t (real time).
  std::string budget_mode;
  int budget_calls = 0;
  double budget_wall_s = 0.0;
  // The anytime curve: after the j-th call of a cycle, the mean time spent, the share of cycles with a plan
  // by then, and the mean best cost C over those.
  struct AnytimePoint {
    int call = 0;
    double time_ms = 0.0;
    double found_share = 0.0;
    double best_cost = 0.0;  // NaN when no cycle had a plan
  };
  std::vector<AnytimePoint> anytime;
  double calls_per_cycle_mean = 0.0;
  double plan_cost_mean = 0.0;     // mean over cycles of the chosen trajectory's cost C
  std::string controller;          // feedforward or nmpc
  long tracker_failures = 0;       // control periods where the NMPC fell back
  double track_time_p50_ms = 0.0;  // NMPC solve time per control period
  double track_time_p99_ms = 0.0;
  double track_time_max_ms = 0.0;
};

// Plan vs executed motion, root mean square over the steps with a plan.
struct TrackingErrors {
  long samples = 0;
  double steer_sq = 0.0;    // [rad^2]
  double speed_sq = 0.0;    // [(m/s)^2]
  double lateral_sq = 0.0;  // [m^2]
  void add(double steer_rad, double speed_mps, double lateral_m) {
    ++samples;
    steer_sq += steer_rad * steer_rad;
    speed_sq += speed_mps * speed_mps;
    lateral_sq += lateral_m * lateral_m;
  }
};

// Something that happened to the run from outside: an injected fault, an OV that vanished or jumped.
struct RunIncident {
  double t_s = 0.0;
  std::string what;
};

// One closed-loop score per run, after nuPlan's: the product of the multipliers (each 0 or 1) times the
// weighted mean of the terms (each in [0, 1]).
struct ScoreTerms {
  static constexpr double kProgressWeight = 5.0;
  static constexpr double kTtcWeight = 5.0;
  static constexpr double kSpeedLimitWeight = 4.0;
  static constexpr double kComfortWeight = 2.0;
  static constexpr double kMinProgressRatio = 0.2;  // making progress
  static constexpr double kTtcBoundS = 1.5;
  // Multipliers.
  int no_ego_at_fault_collision = 1;  // collisions_ego_at_fault == 0
  int no_road_departure = 1;          // road_departures == 0
  int making_progress = 1;            // progress_ratio >= kMinProgressRatio
  // Terms.
  double progress = 0.0;     // progress_ratio clipped to [0, 1]
  double ttc = 0.0;          // share of steps with TTC >= kTtcBoundS (no leader closing in counts as above)
  double speed_limit = 0.0;  // share of steps with speed <= speed_limit_mps
  double comfort = 0.0;      // 1 if comfortable, else 0
  double weighted_mean = 0.0;
  double score = 0.0;
};

// The ego may exceed the run's nominal speed by this much before a step counts against its speed-limit term.
constexpr double kSpeedToleranceMps = 1.0;

// How a run ended: its duration was up, or the ego reached the end of its (open) route; both are a
// success. Any other status says why it stopped early.
inline constexpr std::string_view kStatusOk = "ok";
inline constexpr std::string_view kStatusArrived = "arrived";
inline bool succeeded(std::string_view status) { return status == kStatusOk || status == kStatusArrived; }

struct RunMetrics {
  std::string scenario;
  std::string planner;
  std::uint64_t seed = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  long steps = 0;
  int collisions = 0;               // contact episodes with an OV (either detector)
  int sumo_collisions = 0;          // the episodes SUMO itself reported
  int collisions_ego_at_fault = 0;  // of which the ego caused (not standing, not hit from behind)
  int road_departures = 0;          // episodes of the ego's box leaving the road
  double min_gap_m = 0.0;
  double distance_m = 0.0;
  double mean_speed_mps = 0.0;
  int lane_changes = 0;
  bool expectations_met = true;
  std::vector<std::string> expectations_failed;
  std::string status = "ok";  // ok, arrived (the end of an open route), or why the run stopped early
  std::optional<PlannerSummary> planner_summary;
  TrackingErrors tracking;
  // Safety and comfort.
  double min_ttc_s = 0.0;             // inf when never closing on a leader
  double time_ttc_below_1_5_s = 0.0;  // [s] spent with TTC < 1.5 s
  long steps_ttc_below_1_5_s = 0;     // the steps of it
  // Comfort, raw: from one step to the next.
  double max_long_accel_mps2 = 0.0;  // max |a|
  double max_lat_accel_mps2 = 0.0;
  double max_jerk_mps3 = 0.0;
  double max_steer_rate_deg_s = 0.0;
  // Comfort as nuPlan judges it: filtered over 0.5 s (eval/comfort.hpp), held to its bounds outside the
  // comfort exceptions (comfort); inside them (comfort_in_exceptions) and over the run (comfort_total).
  ComfortSummary comfort;
  ComfortSummary comfort_in_exceptions;
  ComfortSummary comfort_total;
  std::vector<ComfortException> comfort_exceptions;
  std::vector<std::string> comfort_exceeded;  // the bounds exceeded; empty: comfortable
  bool comfortable = true;
  double speed_limit_mps = 0.0;          // nominal speed + kSpeedToleranceMps
  long steps_within_speed_limit = 0;     // steps with speed <= speed_limit_mps and the lane's limit + tolerance
  double max_over_lane_limit_mps = 0.0;  // the most the ego's speed exceeded its lane's limit
  double lane_rmse_m = 0.0;              // to the lane centre, outside +-3 s of a lane change
  double time_in_preferred_lane_s = 0.0;
  double nominal_speed_mps = 0.0;
  double progress_ratio = 0.0;  // distance / (v_nom * sim_time), v_nom within the lanes' limits
  std::optional<SsmSummary> ssm;
  std::vector<RunIncident> incidents;
  std::vector<RunIncident> collision_log;  // each collision episode: when, with whom, whose fault
  ScoreTerms score_terms;
  double score = 0.0;  // closed-loop score in [0, 1]: score_terms.score
};

class MetricsRecorder {
 public:
  // nominal_speed_mps: the speed the ego is asked to keep (progress ratio; the speed limit of the score is
  // this plus kSpeedToleranceMps); step_s: the loop's step (the TTC time, the comfort filter's window).
  MetricsRecorder(std::string scenario, std::string planner, std::uint64_t seed, double nominal_speed_mps,
                  double step_s);
  void add(const StepSample& s);
  // Plan vs executed motion at one step (steering [rad], speed [m/s], lateral [m]).
  void addTracking(double steer_rad, double speed_mps, double lateral_m) {
    m_.tracking.add(steer_rad, speed_mps, lateral_m);
  }
  void addIncident(double t_s, std::string what) { m_.incidents.push_back({t_s, std::move(what)}); }
  // The metrics so far with the derived fields filled and the expectations checked; may be called again.
  RunMetrics finish(const scenario::Expectations& e, double wall_time_s, std::string_view status = kStatusOk) const;
  const RunMetrics& current() const { return m_; }

 private:
  RunMetrics m_;
  std::set<std::string> in_contact_;
  bool was_off_road_ = false;
  int last_lane_ = -1;
  double speed_sum_ = 0.0;
  double limited_share_sum_ = 0.0;  // min(v_nom, lane limit) / v_nom summed over the steps
  bool any_ov_ = false;
  double step_s_ = 0.025;
  double last_accel_ = 0.0;
  bool have_accel_ = false;
  ComfortFilter comfort_;
  std::vector<double> lane_change_times_;
  std::vector<std::pair<double, double>> lane_errors_;  // (t, error)
};

// The closed-loop score of m from its counts, progress ratio, TTC and speed-limit steps and comfort flag.
ScoreTerms closedLoopScore(const RunMetrics& m);

// Checks e against m; returns the descriptions of the expectations that failed.
std::vector<std::string> checkExpectations(const scenario::Expectations& e, const RunMetrics& m);

// metrics.json. Without timing, the fields measured by the wall clock (wall_time_s, plan_time_ms,
// nmpc_time_ms) are left out, so that a repeatable run writes the same bytes every time.
std::string toJson(const RunMetrics& m, bool with_timing = true);
// timing.json: the wall-clock fields alone.
std::string timingJson(const RunMetrics& m);

}  // namespace pfdrive::eval
