#pragma once
// The planner interface shared by the particle-filter planner and every baseline: a planning problem in
// (ego state at plan start, road, predicted obstacle sets over the horizon, preferred lane, nominal speed,
// budget), a result out (time-stamped states and inputs over the horizon, the chosen mode, a status,
// diagnostics). A planner keeps what it learnt between cycles (the PF planner's tree); `clear()` forgets it.
#include <limits>
#include <string>
#include <vector>

#include "model/vehicle_model.hpp"
#include "prediction/prediction.hpp"
#include "road/road.hpp"

namespace pfdrive::planner {

// The driving modes M of eq. (6).
enum class Mode : int { kStop = 0, kStayLane = 1, kChangeLeft = 2, kChangeRight = 3 };
inline constexpr int kModeCount = 4;
const char* modeName(Mode m);

// The receding-horizon schedule of Table I (Sec. IV-B): how often a planner plans, how far ahead, on which
// grid. Every planner is run on it (driver::PlanSchedule holds it), so PfParams is one.
struct RecedingHorizon {
  double exec_s = 0.6;     // Delta-t: how long a plan is executed before the next cycle
  double compute_s = 0.1;  // delta-t: allocated computation time; the plan starts this far ahead
  double step_s = 0.3;     // T_s: sampling period of the planner
  double horizon_s = 5.0;  // T_f: planning horizon (T = T_f / T_s steps)
};

// How much a planning cycle may compute.
struct Budget {
  enum class Kind { kDeterministic, kRealTime };
  Kind kind = Kind::kDeterministic;
  double wall_s = 0.1;  // real time: the allocated computation time delta-t
  int calls = 12;       // deterministic: Algorithm-2 calls (or planner iterations) per cycle
};

struct PlanningProblem {
  double t0_s = 0.0;                                // time of the plan's first state
  model::State start = model::State::Zero();        // ego state at t0 (predicted delta-t ahead)
  model::Input start_input = model::Input::Zero();  // the input the executed plan applies up to t0
  const road::Road* road = nullptr;
  const prediction::ObstacleSets* obstacles = nullptr;  // S_k at t0 + k * obstacles->dt()
  int preferred_lane = 0;
  double nominal_speed_mps = 10.0;  // v_nom, within speed_limit_mps
  // The lanes' speed limit for the ego here, lowered ahead of lower limits to brake for them in time
  // (planner::limitedSpeed); +inf: none.
  double speed_limit_mps = std::numeric_limits<double>::infinity();
  Budget budget;
};

// States x[k] at t0 + k dt; u[k] is held from t0 + k dt to t0 + (k+1) dt, so u.size() == x.size() - 1.
struct Trajectory {
  double t0_s = 0.0;
  double dt_s = 0.3;
  std::vector<model::State> x;
  std::vector<model::Input> u;
  double cost = 0.0;  // the trajectory cost C

  bool empty() const { return u.empty(); }
  double endTime() const { return t0_s + dt_s * static_cast<double>(u.size()); }
  // The input held at time t (the last one past the end, the first one before the start).
  model::Input inputAt(double t) const;
  // The state at time t, interpolated linearly between the samples.
  model::State stateAt(double t) const;
};

enum class PlanStatus {
  kOk,             // a new safe trajectory
  kKeptCommitted,  // no new safe trajectory: the previous safe one is kept
  kFallbackBrake,  // nothing safe known: braking in lane
};
const char* statusName(PlanStatus s);

// The best plan a cycle has found so far, after one of its Algorithm-2 calls: the anytime curve.
struct CostProgress {
  double elapsed_ms = 0.0;  // wall-clock time since plan() began (measured only, never decided on)
  double best_cost = 0.0;   // the cost C of the cheapest safe branch so far; +inf while there is none
};

struct PlanDiagnostics {
  int calls = 0;              // Algorithm-2 calls (or planner iterations) this cycle
  int calls_added = 0;        // of which gave an obstacle-free trajectory added to the tree
  int tree_nodes = 0;         // after the cycle
  double plan_time_ms = 0.0;  // wall-clock time of plan()
  // After each call, for planners that report it (the PF planner); empty for the others, whose best cost is
  // known at the end of the cycle only.
  std::vector<CostProgress> progress;
};

// One particle of Algorithm 2 at step k (rear-axle position), for plots.
struct ParticlePoint {
  int k = 0;
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
};

struct PlanResult {
  Trajectory trajectory;  // never empty, never non-finite
  // The particles of the PF call that produced the chosen branch, when the planner records them.
  std::vector<ParticlePoint> particles;
  Mode mode = Mode::kStayLane;
  PlanStatus status = PlanStatus::kOk;
  PlanDiagnostics diag;
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual PlanResult plan(const PlanningProblem& problem) = 0;
  // Forgets everything kept between cycles.
  virtual void clear() = 0;
};

}  // namespace pfdrive::planner
