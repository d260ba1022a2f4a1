#include "driver/plan_follower.hpp"

#include <cmath>
#include <limits>

#include "planner/common/lane_following.hpp"

namespace pfdrive::driver {

namespace {
constexpr double kEps = 1e-9;

// A trajectory the follower can execute: states and inputs, all finite, starting at t0.
bool usable(const planner::Trajectory& t, double t0_s) {
  if (t.empty() || t.x.size() != t.u.size() + 1 || !(t.dt_s > 0.0) || std::abs(t.t0_s - t0_s) > 1e-6) return false;
  for (const model::State& x : t.x) {
    if (!x.allFinite()) return false;
  }
  for (const model::Input& u : t.u) {
    if (!u.allFinite()) return false;
  }
  return true;
}
}  // namespace

void AnytimeCurve::add(const std::vector<planner::CostProgress>& progress) {
  if (progress.size() > cycles.size()) {
    time_ms_sum.resize(progress.size(), 0.0);
    cycles.resize(progress.size(), 0);
    cost_sum.resize(progress.size(), 0.0);
    found.resize(progress.size(), 0);
  }
  for (std::size_t j = 0; j < progress.size(); ++j) {
    time_ms_sum[j] += progress[j].elapsed_ms;
    ++cycles[j];
    if (std::isfinite(progress[j].best_cost)) {
      cost_sum[j] += progress[j].best_cost;
      ++found[j];
    }
  }
}

PlanFollower::PlanFollower(const road::Road& road, const model::VehicleParams& vehicle,
                           std::unique_ptr<planner::Planner> planner, const PlanSchedule& schedule,
                           const planner::Budget& budget, int preferred_lane, double nominal_speed_mps,
                           const prediction::PredictionParams& prediction, std::unique_ptr<control::Tracker> tracker)
    : road_(road),
      vehicle_(vehicle),
      planner_(std::move(planner)),
      schedule_(schedule),
      budget_(budget),
      preferred_lane_(preferred_lane),
      nominal_speed_(nominal_speed_mps),
      prediction_(prediction),
      tracker_(std::move(tracker)) {}

void PlanFollower::cycle(const Observation& obs) {
  // Algorithm 1, line 2: where the ego will be when the plan starts.
  const double t0 = obs.t_s + schedule_.compute_s;
  model::State x = obs.ego;
  for (double t = obs.t_s; t + kEps < t0; t += schedule_.sim_step_s) {
    const double h = std::min(schedule_.sim_step_s, t0 - t);
    const model::Input u =
        model::clampInput(x, active_.empty() ? model::Input::Zero() : active_.inputAt(t), h, vehicle_);
    x = model::step(x, u, h, vehicle_);
  }
  // The obstacle sets S_k at t0 + k T_s, from what is seen now (and the accelerations estimated so far).
  const std::vector<prediction::ObstacleState> ovs = withAccelerations(obs);
  const int steps = static_cast<int>(std::lround(schedule_.horizon_s / schedule_.step_s)) + 1;
  const prediction::EgoLeader ego{planner::egoBox(obs.ego, vehicle_.geometry).centre, obs.ego[model::kVx],
                                  vehicle_.geometry.length_m, vehicle_.limits.max_decel_mps2};
  const prediction::ObstacleSets sets =
      prediction::predict(road_, ovs, schedule_.step_s, steps, prediction_, schedule_.compute_s, ego);

  planner::PlanningProblem problem;
  problem.t0_s = t0;
  problem.start = x;
  problem.start_input = active_.empty() ? model::Input::Zero() : active_.inputAt(t0 - 1e-6);
  problem.road = &road_;
  problem.obstacles = &sets;
  // Where the preferred lane ends ahead (or has not begun), the nearest one that goes on.
  const road::FrenetPoint centre = road_.toFrenet(planner::egoBox(x, vehicle_.geometry).centre);
  problem.preferred_lane =
      planner::continuingLane(road_, centre.s, preferred_lane_, planner::laneRunNeeded(x[model::kVx]));
  // The speed limits of the ego's lane, where its front is and ahead, and v_nom within them.
  problem.speed_limit_mps = planner::limitedSpeed(
      road_, centre.s + 0.5 * vehicle_.geometry.length_m, road_.nearestLane(centre.s, centre.d),
      vehicle_.limits.max_speed_mps, planner::kSpeedLimitDecelMps2, planner::kSpeedLimitLeadS * x[model::kVx]);
  problem.nominal_speed_mps = std::min(nominal_speed_, problem.speed_limit_mps);
  problem.budget = budget_;
  planner::PlanResult r = planner_->plan(problem);
  if (!usable(r.trajectory, t0)) {
    // A planner that breaks its contract must not stop the ego: the follower's own fallback instead.
    ++stats_.planner_failures;
    planner::applyFallback(r, active_, problem, vehicle_, schedule_.margins, schedule_.step_s, steps - 1);
  }

  ++stats_.cycles;
  stats_.calls += r.diag.calls;
  stats_.plan_time_ms.push_back(r.diag.plan_time_ms);
  stats_.plan_cost.push_back(r.trajectory.cost);
  if (r.diag.progress.empty()) {
    // A planner without a curve: its plan at the end of the cycle.
    const double cost =
        r.status == planner::PlanStatus::kOk ? r.trajectory.cost : std::numeric_limits<double>::infinity();
    stats_.anytime.add({{r.diag.plan_time_ms, cost}});
  } else {
    stats_.anytime.add(r.diag.progress);
  }
  if (r.status != planner::PlanStatus::kOk) ++stats_.fallbacks;
  if (r.status == planner::PlanStatus::kKeptCommitted) ++stats_.kept_committed;
  if (r.status == planner::PlanStatus::kFallbackBrake) ++stats_.brake_fallbacks;
  if (on_plan_) on_plan_(obs.t_s, r);
  pending_ = r.trajectory;
  pending_status_ = r.status;
  next_cycle_s_ = obs.t_s + schedule_.exec_s;
}

std::vector<prediction::ObstacleState> PlanFollower::withAccelerations(const Observation& obs) const {
  std::vector<prediction::ObstacleState> ovs = obs.ovs;
  for (prediction::ObstacleState& ov : ovs) {
    const auto it = tracks_.find(ov.id);
    ov.accel_mps2 = prediction_.use_acceleration && it != tracks_.end() ? it->second.accel_mps2 : 0.0;
  }
  return ovs;
}

bool PlanFollower::activePlanStillClear(const Observation& obs) const {
  const int steps = static_cast<int>(std::lround(schedule_.monitor_horizon_s / schedule_.step_s)) + 1;
  // OVs ahead of the ego only: one closing in from behind is the planner's to weigh at its next cycle.
  const geometry::Vec2 centre = planner::egoBox(obs.ego, vehicle_.geometry).centre;
  const double s_ego = road_.toFrenet(centre).s;
  std::vector<prediction::ObstacleState> ahead;
  for (const prediction::ObstacleState& ov : withAccelerations(obs)) {
    if (road_.deltaS(road_.toFrenet(ov.centre).s, s_ego) > 0.0) ahead.push_back(ov);
  }
  if (ahead.empty()) return true;
  const prediction::ObstacleSets sets = prediction::predict(road_, ahead, schedule_.step_s, steps, prediction_, 0.0);
  // The plan's own states (what the tracker follows), against the OV boxes: contact, not the margin the
  // planner keeps, so that the monitor only acts on a real conflict.
  const double dt = schedule_.step_s / std::max(1, schedule_.margins.substeps);
  for (double t = obs.t_s; t <= obs.t_s + schedule_.monitor_horizon_s + kEps; t += dt) {
    if (!planner::obstacleFreeAt(sets, t - obs.t_s, active_.stateAt(t), vehicle_.geometry, 0.0)) return false;
  }
  return true;
}

void PlanFollower::track(const Observation& obs) {
  // First-order filter on the finite differences of each OV's observed speed.
  for (const prediction::ObstacleState& ov : obs.ovs) {
    auto [it, fresh] = tracks_.try_emplace(ov.id, SpeedTrack{obs.t_s, ov.speed_mps, 0.0});
    SpeedTrack& tr = it->second;
    const double dt = obs.t_s - tr.t_s;
    if (!fresh && dt > kEps) {
      const double alpha = dt / (prediction_.accel_filter_s + dt);
      tr.accel_mps2 += alpha * ((ov.speed_mps - tr.speed_mps) / dt - tr.accel_mps2);
      tr.t_s = obs.t_s;
      tr.speed_mps = ov.speed_mps;
    }
  }
}

model::Input PlanFollower::act(const Observation& obs) {
  track(obs);
  if (obs.t_s + kEps >= next_cycle_s_) {
    cycle(obs);
  } else if (schedule_.monitor_period_s > 0.0 && !pending_ && !active_.empty() && obs.t_s + kEps >= next_check_s_) {
    next_check_s_ = obs.t_s + schedule_.monitor_period_s;
    if (obs.t_s + kEps >= next_early_s_ && !activePlanStillClear(obs)) {
      ++stats_.early_cycles;
      next_early_s_ = obs.t_s + schedule_.monitor_min_interval_s;
      cycle(obs);
    }
  }
  if (pending_ && obs.t_s + kEps >= pending_->t0_s) {
    active_ = std::move(*pending_);
    active_status_ = pending_status_;
    pending_.reset();
  }
  last_ = StepTracking{};
  if (active_.empty()) return model::Input::Zero();
  last_.has_plan = true;
  last_.reference = active_.stateAt(obs.t_s);
  last_.output = tracker_->track(obs.t_s, obs.ego, active_);
  if (!last_.output.solved) ++stats_.tracker_failures;
  if (last_.output.solve_ran) stats_.track_time_ms.push_back(last_.output.solve_ms);
  return last_.output.u;
}

}  // namespace pfdrive::driver
