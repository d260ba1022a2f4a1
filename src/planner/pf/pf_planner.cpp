#include "planner/pf/pf_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "planner/common/lane_entry.hpp"

namespace pfdrive::planner {

namespace {
constexpr double kEps = 1e-6;
// A tree node matches the predicted state when it is this close (position, speed) at the same time.
constexpr double kRerootDistanceM = 1.0;
constexpr double kRerootSpeedMps = 1.0;
// In real time a wave has this many calls per thread at most: fewer waves, fewer waits for the slowest call of
// a wave (on 2 threads, 2 calls per wave gave 332 calls per 0.1 s cycle against 295 on one; 4 per thread 943,
// 8 per thread 982, on the traffic jam's first 60 s).
constexpr int kRealTimeCallsPerThread = 16;
// ... and it shrinks to the rounds (one call per thread) that delta-t leaves room for at the last wave's pace,
// the last of them counted when this share of it fits: the cycle overruns delta-t by about half a round.
constexpr double kRealTimeWaveGuard = 0.5;

struct LaneOfState {
  int lane = 0;
  double s = 0.0;  // of the body centre
};

LaneOfState laneOfState(const road::Road& road, const model::State& x, const model::VehicleGeometry& g) {
  const road::FrenetPoint f = road.toFrenet(egoBox(x, g).centre);
  return {road.nearestLane(f.s, f.d), f.s};
}
}  // namespace

PfPlanner::PfPlanner(const PfParams& params, const model::VehicleParams& vehicle, std::uint64_t seed)
    : p_(params),
      vehicle_(planningVehicle(params, vehicle)),
      seed_(seed),
      rng_(seed),
      kernels_(1, PfKernel(params, vehicle)),
      pool_(std::make_unique<ThreadPool>(1)),
      cost_(params, params.step_s, vehicle_),
      lateral_reserve_mps2_(lateralReserve(params, vehicle)) {}

void PfPlanner::setThreads(int threads) {
  threads = std::max(1, threads);
  if (threads == pool_->threads()) return;
  pool_ = std::make_unique<ThreadPool>(threads);
  kernels_.resize(static_cast<std::size_t>(threads), kernels_.front());
}

void PfPlanner::clear() {
  tree_ = Tree();
  committed_ = Trajectory();
  cycle_ = 0;
}

std::mt19937_64 PfPlanner::callStream(std::uint64_t call) const {
  // splitmix64's finaliser over the three, so that neighbouring seeds, cycles and calls give unrelated
  // streams.
  auto mix = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  return std::mt19937_64(mix(mix(mix(seed_) ^ cycle_) ^ call));
}

int PfPlanner::horizonSteps() const { return static_cast<int>(std::lround(p_.horizon_s / p_.step_s)); }

std::array<double, kModeCount> PfPlanner::modeProbabilities(Mode current, int lane, bool left_ok, bool right_ok,
                                                            bool blocked, int preferred_lane) const {
  std::array<double, kModeCount> w{};
  w[static_cast<int>(Mode::kStop)] = 1.0;
  w[static_cast<int>(Mode::kStayLane)] = 1.0;
  w[static_cast<int>(Mode::kChangeLeft)] = left_ok ? 1.0 : 0.0;
  w[static_cast<int>(Mode::kChangeRight)] = right_ok ? 1.0 : 0.0;
  // Context from the obstacle sets and the route: a slow OV ahead favours changing lane (or stopping);
  // being out of the preferred lane favours changing back; a free preferred lane favours staying.
  if (blocked) {
    w[static_cast<int>(Mode::kChangeLeft)] *= 2.0;
    w[static_cast<int>(Mode::kChangeRight)] *= 2.0;
  } else if (lane == preferred_lane) {
    w[static_cast<int>(Mode::kStayLane)] *= 2.0;
    w[static_cast<int>(Mode::kStop)] *= 0.5;
  }
  if (lane < preferred_lane) w[static_cast<int>(Mode::kChangeLeft)] *= 2.0;
  if (lane > preferred_lane) w[static_cast<int>(Mode::kChangeRight)] *= 2.0;
  // Persistence of the current mode.
  w[static_cast<int>(current)] *= 1.0 + p_.mode_keep_prob;
  double sum = 0.0;
  for (double v : w) sum += v;
  for (double& v : w) v /= sum;
  return w;
}

bool PfPlanner::blockedAhead(const model::State& x, int lane, const road::Road& road) const {
  // An OV that leads the ego in the lane, centre within the distance covered in 3 s, slower than the nominal
  // speed.
  if (frenet_.steps == 0) return false;
  const road::FrenetPoint f = road.toFrenet(egoBox(x, vehicle_.geometry).centre);
  const double reach = p_.safety_distance_m + 3.0 * std::max(x[model::kVx], p_.nominal_speed_mps);
  const LateralStrip strip = laneStrip(road, f.s, lane);
  for (int o = 0; o < frenet_.count; ++o) {
    const std::optional<Lead> lead = leads(road, f.s, 0.5 * vehicle_.geometry.length_m, strip, frenet_.box(0, o));
    if (lead && lead->ahead_m < reach && frenet_.speed[o] < p_.nominal_speed_mps - 1.0) return true;
  }
  return false;
}

void PfPlanner::rerootAt(const PlanningProblem& problem) {
  const model::State& x = problem.start;
  int best = -1;
  double best_dist = std::numeric_limits<double>::infinity();
  for (int i = 0; i < tree_.size(); ++i) {
    const TreeNode& n = tree_.node(i);
    if (std::abs(n.t_s - problem.t0_s) > 0.5 * p_.step_s + kEps) continue;
    const double dist = (n.x.head<2>() - x.head<2>()).norm();
    if (dist < best_dist && std::abs(n.x[model::kVx] - x[model::kVx]) < kRerootSpeedMps) {
      best = i;
      best_dist = dist;
    }
  }
  TreeNode root;
  root.x = x;
  root.t_s = problem.t0_s;
  root.u_in = problem.start_input;
  if (best >= 0 && best_dist < kRerootDistanceM) {
    const Mode mode = tree_.node(best).mode;
    const int target = tree_.node(best).target_lane;
    tree_.reroot(best);
    TreeNode& r = tree_.node(Tree::kRoot);
    // The measured state replaces the node's: the plan starts from where the ego really is, and what
    // was kept is re-simulated from there with its own inputs (parents come before children), so every
    // state in the tree is what its inputs produce.
    r.x = x;
    r.t_s = problem.t0_s;
    r.u_in = problem.start_input;
    r.mode = mode;
    r.target_lane = target;
    for (int i = 1; i < tree_.size(); ++i) {
      TreeNode& n = tree_.node(i);
      const model::State& px = tree_.node(n.parent).x;
      n.u_in = model::clampInput(px, n.u_in, p_.step_s, vehicle_);
      n.x = model::step(px, n.u_in, p_.step_s, vehicle_);
    }
    return;
  }
  root.mode = tree_.empty() ? Mode::kStayLane : tree_.node(Tree::kRoot).mode;
  root.target_lane = laneOfState(*problem.road, x, vehicle_.geometry).lane;
  if (root.mode == Mode::kChangeLeft || root.mode == Mode::kChangeRight) root.mode = Mode::kStayLane;
  tree_.reset(root);
}

bool PfPlanner::entryClear(const road::Road& road, const BodyFrenet& body, int k, const LateralStrip& start) const {
  const int k_commit = static_cast<int>(std::lround(p_.lane_entry.commit_s / p_.step_s));
  return laneEntryClear(road, frenet_, k, k_commit, body, start, vehicle_.limits.max_decel_mps2, p_.margins.obstacle_m,
                        p_.lane_entry);
}

void PfPlanner::revalidate(const PlanningProblem& problem) {
  const road::Road& road = *problem.road;
  const prediction::ObstacleSets& s = *problem.obstacles;
  tree_.node(Tree::kRoot).cost = 0.0;
  const double tolerance = startTolerance(road, problem.start, vehicle_.geometry, p_.margins.road_m);
  // The road's cells are searched from those of the node before: the nodes of a call follow each other.
  int hint = -1;
  const LateralStrip start_band =
      bodyBand(bodyFrenet(road, problem.start, vehicle_.geometry, &hint), p_.margins.obstacle_m);
  CornerHints corners = kNoCornerHints;
  tree_.prune([&](int i) {
    const TreeNode& n = tree_.node(i);
    const int k = static_cast<int>(std::lround((n.t_s - problem.t0_s) / p_.step_s));
    return onRoad(road, n.x, vehicle_.geometry, p_.margins.road_m, tolerance, &corners) &&
           obstacleFree(s, k, n.x, vehicle_.geometry, obstacle_margin_m_) &&
           entryClear(road, bodyFrenet(road, n.x, vehicle_.geometry, &hint), k, start_band);
  });
  // Re-price what was kept against the new obstacle sets: parents first.
  for (int i = 1; i < tree_.size(); ++i) {
    TreeNode& n = tree_.node(i);
    const TreeNode& parent = tree_.node(n.parent);
    const int k = static_cast<int>(std::lround((n.t_s - problem.t0_s) / p_.step_s));
    n.cost = parent.cost +
             cost_.stage(n.x, k, road, frenet_, problem.preferred_lane, problem.nominal_speed_mps, &hint) +
             (n.mode != parent.mode ? cost_.modeChangeCost() : 0.0);
  }
}

void PfPlanner::select(const PlanningProblem& problem, std::vector<int>& candidates, std::mt19937_64& rng,
                       Call& c) const {
  const road::Road& road = *problem.road;
  const TreeNode& root = tree_.node(Tree::kRoot);
  const LaneOfState root_lane = laneOfState(road, root.x, vehicle_.geometry);
  // Line 8: a mode from (7). Only lanes that exist and lead on are offered; a lane that ends ahead counts
  // as blocked.
  const double need_m = laneRunNeeded(root.x[model::kVx]);
  const int rl = root_lane.lane;
  const bool ends = road.laneRunAhead(root_lane.s, rl) < need_m;
  const auto probs = modeProbabilities(root.mode, rl, laneWorthEntering(road, root_lane.s, rl, rl + 1, need_m),
                                       laneWorthEntering(road, root_lane.s, rl, rl - 1, need_m),
                                       ends || blockedAhead(root.x, rl, road), problem.preferred_lane);
  std::discrete_distribution<int> pick_mode(probs.begin(), probs.end());
  c.mode = static_cast<Mode>(pick_mode(rng));
  // Algorithm 2, line 1: a node consistent with the mode (the root, or a node of the same mode) with
  // at least two steps of horizon left.
  const double horizon_end = problem.t0_s + p_.horizon_s;
  candidates.clear();
  for (int i = 1; i < tree_.size(); ++i) {
    const TreeNode& n = tree_.node(i);
    if (n.mode == c.mode && horizon_end - n.t_s >= 2.0 * p_.step_s - kEps) candidates.push_back(i);
  }
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  c.from = Tree::kRoot;
  if (!candidates.empty() && uni(rng) >= 0.5) {
    c.from = candidates[std::uniform_int_distribution<std::size_t>(0, candidates.size() - 1)(rng)];
  }
  const TreeNode& start = tree_.node(c.from);
  const LaneOfState start_lane = laneOfState(road, start.x, vehicle_.geometry);
  const int lane = start_lane.lane;
  c.target = lane;
  if (c.mode == start.mode && (c.mode == Mode::kChangeLeft || c.mode == Mode::kChangeRight)) {
    c.target = start.target_lane;
  } else if (c.mode == Mode::kChangeLeft) {
    c.target = lane + 1;
  } else if (c.mode == Mode::kChangeRight) {
    c.target = lane - 1;
  }
  if (!road.laneExists(start_lane.s, c.target)) return;

  PfCallInput& in = c.in;
  in.x0 = start.x;
  in.u0 = start.u_in;
  in.k0 = static_cast<int>(std::lround((start.t_s - problem.t0_s) / p_.step_s));
  in.steps = std::min(horizonSteps(), static_cast<int>(std::floor((horizon_end - start.t_s) / p_.step_s + kEps)));
  in.mode = c.mode;
  in.target_lane = c.target;
  in.v_target_mps = c.mode == Mode::kStop ? 0.0 : problem.nominal_speed_mps;
  in.obstacle_margin_m = obstacle_margin_m_;
  c.t0_s = start.t_s;
  c.selected = in.steps >= 1;
}

void PfPlanner::run(const PlanningProblem& problem, PfKernel& kernel, std::mt19937_64& rng, Call& c) const {
  const road::Road& road = *problem.road;
  const PfCallInput& in = c.in;
  c.result = kernel.run(in, road, *problem.obstacles, frenet_, rng);
  const PfCallResult& r = c.result;
  if (!r.ok) return;
  // Line 10: only an obstacle-free trajectory enters the tree.
  Trajectory t;
  t.t0_s = c.t0_s;
  t.dt_s = p_.step_s;
  t.x = r.x;
  t.u = r.u;
  SafetyMargins margins = p_.margins;
  margins.obstacle_m = obstacle_margin_m_;
  if (!trajectoryIsSafe(t, road, *problem.obstacles, problem.t0_s, vehicle_, margins)) return;
  int hint = -1;
  const BodyFrenet start_body = bodyFrenet(road, in.x0, vehicle_.geometry, &hint);
  const LateralStrip start_band = bodyBand(start_body, p_.margins.obstacle_m);
  // The MMSE trajectory is an average of the survivors: held to the same lateral-motion check of eq. (16)
  // and the lane-entry rule as each of them.
  const double tolerance = startTolerance(road, in.x0, vehicle_.geometry, p_.margins.road_m);
  int end_hint = hint;
  if (!keepsRoomBeforeLaneEnd(road, start_body, bodyFrenet(road, r.x.back(), vehicle_.geometry, &end_hint))) return;
  for (int k = 1; k <= in.steps; ++k) {
    const BodyFrenet body = bodyFrenet(road, r.x[static_cast<std::size_t>(k)], vehicle_.geometry, &hint);
    if (!lateralMotionRecoverable(road, body, lateral_reserve_mps2_, p_.margins.road_m, tolerance) ||
        !entryClear(road, body, in.k0 + k, start_band)) {
      return;
    }
  }
  c.safe = true;
  if (record_particles_) {
    c.particles.clear();
    c.particles.reserve(static_cast<std::size_t>((kernel.lastSteps() + 1) * kernel.particles()));
    for (int k = 0; k <= kernel.lastSteps(); ++k) {
      for (int i = 0; i < kernel.particles(); ++i) {
        c.particles.push_back({k, c.t0_s + p_.step_s * k, kernel.particleX(k, i), kernel.particleY(k, i)});
      }
    }
  }
}

bool PfPlanner::add(const PlanningProblem& problem, Call& c) {
  const PfCallInput& in = c.in;
  if (!c.safe || tree_.size() + in.steps > p_.max_tree_nodes) return false;
  // Lines 11-12: vertices and edges.
  const int call = static_cast<int>(call_particles_.size());
  if (record_particles_) call_particles_.push_back(std::move(c.particles));
  const road::Road& road = *problem.road;
  const PfCallResult& r = c.result;
  int parent = c.from;
  int hint = -1;
  for (int k = 0; k < in.steps; ++k) {
    TreeNode n;
    n.x = r.x[static_cast<std::size_t>(k + 1)];
    n.t_s = c.t0_s + p_.step_s * (k + 1);
    n.parent = parent;
    n.u_in = r.u[static_cast<std::size_t>(k)];
    n.mode = c.mode;
    n.target_lane = c.target;
    n.call = record_particles_ ? call : -1;
    const TreeNode& pn = tree_.node(parent);
    n.cost = pn.cost +
             cost_.stage(n.x, in.k0 + k + 1, road, frenet_, problem.preferred_lane, problem.nominal_speed_mps, &hint) +
             (n.mode != pn.mode ? cost_.modeChangeCost() : 0.0);
    parent = tree_.add(n);
  }
  return true;
}

bool PfPlanner::reachesHorizon(const TreeNode& n, double horizon_end) const {
  // The last step a call can reach (calls take whole steps of T_s up to the horizon's end).
  const double last_step = std::floor(p_.horizon_s / p_.step_s + kEps) * p_.step_s;
  return n.t_s >= horizon_end - p_.horizon_s + last_step - 0.5 * p_.step_s;
}

int PfPlanner::bestLeaf(double horizon_end) const {
  // The cheapest branch that reaches the horizon's end. A shorter branch (what survived re-rooting and
  // re-validation when no call succeeded) is no plan: past its end the tracker would be left with a frozen
  // reference, and the fallback handles that cycle instead.
  int best = -1;
  for (int i = 1; i < tree_.size(); ++i) {
    const TreeNode& n = tree_.node(i);
    if (reachesHorizon(n, horizon_end) && (best < 0 || n.cost < tree_.node(best).cost)) best = i;
  }
  return best;
}

PlanResult PfPlanner::plan(const PlanningProblem& problem) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  PlanResult result;
  const road::Road& road = *problem.road;
  frenet_.build(road, *problem.obstacles);

  rerootAt(problem);  // lines 2-4
  // The margin to the OVs of this cycle's plans: less than SafetyMargins::obstacle_m where an OV is nearer.
  obstacle_margin_m_ = startObstacleMargin(*problem.obstacles, problem.start, vehicle_.geometry, p_.margins.obstacle_m);
  revalidate(problem);  // line 5
  call_particles_.clear();
  for (int i = 0; i < tree_.size(); ++i) tree_.node(i).call = -1;

  // Lines 7-14: expand until the budget ends, in waves of calls (PfParams::calls_per_wave). A wave's calls
  // choose their start from the tree as the wave found it, run on the pool, and enter the tree in call
  // order. The best branch so far is followed for the anytime curve: a call that adds one adds it as its
  // last node.
  const double horizon_end = problem.t0_s + p_.horizon_s;
  const int kept = bestLeaf(horizon_end);
  double best_cost = kept > 0 ? tree_.node(kept).cost : std::numeric_limits<double>::infinity();
  const bool deterministic = problem.budget.kind == Budget::Kind::kDeterministic;
  const int wave_size = deterministic || threads() == 1
                            ? std::max(1, p_.calls_per_wave)
                            : std::max(p_.calls_per_wave, kRealTimeCallsPerThread * threads());
  std::vector<int> candidates;
  candidates.reserve(static_cast<std::size_t>(p_.max_tree_nodes));
  std::vector<Call> wave(static_cast<std::size_t>(wave_size));
  std::vector<std::mt19937_64> streams(static_cast<std::size_t>(wave_size));
  double round_s = 0.0;  // real time: how long a round of the last wave took (one call per thread)
  for (;;) {
    int n = wave_size;
    const double wave_start_s = elapsed();
    if (deterministic) {
      n = std::min(n, problem.budget.calls - result.diag.calls);
      if (n <= 0) break;
    } else if (wave_start_s > problem.budget.wall_s) {
      break;
    } else if (wave_size > 1 && round_s > 0.0) {
      // Real time: as many rounds as delta-t leaves room for, the last one when half of it fits.
      const int rounds = static_cast<int>((problem.budget.wall_s - wave_start_s) / round_s + kRealTimeWaveGuard);
      if (rounds <= 0) break;
      n = std::min(n, rounds * threads());
    }
    const auto engine = [&](int i) -> std::mt19937_64& {
      return wave_size == 1 ? rng_ : streams[static_cast<std::size_t>(i)];
    };
    for (int i = 0; i < n; ++i) {
      Call& c = wave[static_cast<std::size_t>(i)];
      c = Call();
      if (wave_size > 1)
        streams[static_cast<std::size_t>(i)] = callStream(static_cast<std::uint64_t>(result.diag.calls + i));
      select(problem, candidates, engine(i), c);
    }
    pool_->parallelFor(n, [&](int i, int worker) {
      Call& c = wave[static_cast<std::size_t>(i)];
      if (c.selected) run(problem, kernels_[static_cast<std::size_t>(worker)], engine(i), c);
    });
    for (int i = 0; i < n; ++i) {
      ++result.diag.calls;
      if (add(problem, wave[static_cast<std::size_t>(i)])) {
        ++result.diag.calls_added;
        const TreeNode& leaf = tree_.node(tree_.size() - 1);
        if (reachesHorizon(leaf, horizon_end)) best_cost = std::min(best_cost, leaf.cost);
      }
      result.diag.progress.push_back({1e3 * elapsed(), best_cost});
    }
    round_s = (elapsed() - wave_start_s) / ((n + threads() - 1) / threads());
  }

  // Line 15: the lowest-cost safe branch.
  const int best = bestLeaf(horizon_end);
  if (best > 0) {
    const std::vector<int> path = tree_.pathTo(best);
    Trajectory& t = result.trajectory;
    t.t0_s = problem.t0_s;
    t.dt_s = p_.step_s;
    for (std::size_t j = 0; j < path.size(); ++j) {
      const TreeNode& n = tree_.node(path[j]);
      t.x.push_back(n.x);
      if (j > 0) t.u.push_back(n.u_in);
    }
    t.cost = tree_.node(best).cost;
    const int call = tree_.node(best).call;
    if (call >= 0 && call < static_cast<int>(call_particles_.size())) result.particles = call_particles_[call];
    result.mode = tree_.node(path.size() > 1 ? path[1] : best).mode;
    result.status = PlanStatus::kOk;
    // The executed branch's mode becomes the root's for the next cycle's transition model.
    tree_.node(Tree::kRoot).mode = result.mode;
    tree_.node(Tree::kRoot).target_lane = tree_.node(path.back()).target_lane;
  } else {
    // No safe branch: keep the previous plan from t0 when it is still safe, else brake in lane.
    applyFallback(result, committed_, problem, vehicle_, p_.margins, p_.step_s, horizonSteps());
  }
  committed_ = result.trajectory;
  result.diag.tree_nodes = tree_.size();
  result.diag.plan_time_ms = 1e3 * elapsed();
  ++cycle_;
  return result;
}

}  // namespace pfdrive::planner
