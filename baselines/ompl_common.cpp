#include "baselines/ompl_common.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <ompl/base/PlannerData.h>

namespace pfdrive::baselines::detail {

using planner::PlanResult;
using planner::PlanStatus;
using planner::Trajectory;

namespace {
constexpr double kEps = 1e-9;
// Spacing of the lane-centre reference of the tracker [m].
constexpr double kLaneRefSpacingM = 1.0;
// The tracker looks for the nearest reference point this many points ahead of the last one.
constexpr std::size_t kNearestWindow = 60;
}  // namespace

double goalDistance(const Context& c, const GoalStretch& g, const road::FrenetPoint& f) {
  const double rel = c.road->deltaS(f.s, c.s0);
  const double es = std::max({0.0, g.s_lo - rel, rel - g.s_hi});
  const double ed = std::max(0.0, std::abs(f.d - g.d_centre) - g.half_width);
  return es + ed;
}

double goalPoseDistance(const Context& c, const GoalStretch& g, const model::VehicleGeometry& geo, double x, double y,
                        double psi, double yaw_tol_rad) {
  const road::FrenetPoint f = bodyCentreFrenet(c, geo, x, y, psi);
  const double e_yaw = std::abs(geometry::wrapAngle(psi - c.road->headingAt(f.s)));
  return goalDistance(c, g, f) + 10.0 * std::max(0.0, e_yaw - yaw_tol_rad);
}

road::Pose sampleGoalPose(const Context& c, const GoalStretch& g, const model::VehicleGeometry& geo, ompl::RNG& rng,
                          double* s_rel) {
  const road::Road& road = *c.road;
  const double sr = rng.uniformReal(g.s_lo, g.s_hi);
  const road::Pose centre = road.toWorld(road.wrap(c.s0 + sr), g.d_centre + rng.uniformReal(-0.8, 0.8) * g.half_width);
  if (s_rel != nullptr) *s_rel = sr;
  return rearAxlePose(centre.position, centre.heading_rad, geo);
}

road::Pose rearAxlePose(const road::Vec2& centre, double heading_rad, const model::VehicleGeometry& g) {
  return {centre - g.centreOffset() * road::Vec2(std::cos(heading_rad), std::sin(heading_rad)), heading_rad};
}

road::Pose sampleRoadPose(const Context& c, const model::VehicleGeometry& g, ompl::RNG& rng, double s_lo, double s_hi,
                          double spread_rad) {
  const road::Road& road = *c.road;
  const double sr = rng.uniformReal(s_lo, s_hi);
  const road::Strip paved = road.paved(road.wrap(c.s0 + sr));
  const double d = rng.uniformReal(paved.right_m + 0.5 * g.width_m, paved.left_m - 0.5 * g.width_m);
  const road::Pose centre = road.toWorld(road.wrap(c.s0 + sr), d);
  return rearAxlePose(centre.position, centre.heading_rad + rng.uniformReal(-spread_rad, spread_rad), g);
}

RoadSampler::RoadSampler(const ompl::base::StateSpace* space, const Context& c, const model::VehicleGeometry& g,
                         double s_lo, double s_hi, double spread_rad, std::uint32_t seed, PutFn put, ShiftFn shift)
    : ompl::base::StateSampler(space),
      c_(c),
      g_(g),
      s_lo_(s_lo),
      s_hi_(s_hi),
      spread_(spread_rad),
      put_(std::move(put)),
      shift_(std::move(shift)) {
  rng_.setLocalSeed(seed);
}

void RoadSampler::sampleUniform(ompl::base::State* s) {
  put_(sampleRoadPose(c_, g_, rng_, s_lo_, s_hi_, spread_), rng_, s);
}

void RoadSampler::sampleUniformNear(ompl::base::State* s, const ompl::base::State* near, double distance) {
  const double dx = rng_.uniformReal(-distance, distance);
  const double dy = rng_.uniformReal(-distance, distance);
  shift_(near, dx, dy, s);
  space_->enforceBounds(s);
}

void RoadSampler::sampleGaussian(ompl::base::State* s, const ompl::base::State* mean, double std_dev) {
  const double dx = rng_.gaussian(0.0, std_dev);
  const double dy = rng_.gaussian(0.0, std_dev);
  shift_(mean, dx, dy, s);
  space_->enforceBounds(s);
}

road::FrenetPoint bodyCentreFrenet(const Context& c, const model::VehicleGeometry& geo, double x, double y,
                                   double psi) {
  const road::Vec2 centre(x + geo.centreOffset() * std::cos(psi), y + geo.centreOffset() * std::sin(psi));
  return c.road->toFrenet(centre);
}

ompl::base::RealVectorBounds localBounds(const Context& c, double s_from, double s_to, double pad_m) {
  std::array<double, 4> b = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  const road::Road& road = *c.road;
  for (double s = s_from; s <= s_to + kEps; s += 2.0) {
    const road::Strip paved = road.paved(road.wrap(c.s0 + s));
    for (double d : {paved.right_m, paved.left_m}) {
      const road::Vec2 q = road.toWorld(road.wrap(c.s0 + s), d).position;
      b[0] = std::min(b[0], q.x());
      b[1] = std::max(b[1], q.x());
      b[2] = std::min(b[2], q.y());
      b[3] = std::max(b[3], q.y());
    }
  }
  ompl::base::RealVectorBounds bounds(2);
  bounds.setLow(0, b[0] - pad_m);
  bounds.setHigh(0, b[1] + pad_m);
  bounds.setLow(1, b[2] - pad_m);
  bounds.setHigh(1, b[3] + pad_m);
  return bounds;
}

BudgetMeter::BudgetMeter(const planner::Budget& b, int total_iterations)
    : budget_(b),
      total_(std::max(1, total_iterations)),
      count_(std::make_shared<int>(0)),
      start_(std::chrono::steady_clock::now()) {}

bool BudgetMeter::spent(double fraction) const {
  if (budget_.kind == planner::Budget::Kind::kDeterministic) {
    return *count_ >= static_cast<int>(std::lround(fraction * total_));
  }
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() >= fraction * budget_.wall_s;
}

ompl::base::PlannerTerminationCondition BudgetMeter::until(double fraction) const {
  std::shared_ptr<int> count = count_;
  if (budget_.kind == planner::Budget::Kind::kDeterministic) {
    // Repeatable: OMPL's planners evaluate the condition once per loop, so this caps the iterations.
    const int limit = static_cast<int>(std::lround(fraction * total_));
    return ompl::base::PlannerTerminationCondition([count, limit] {
      if (*count >= limit) return true;
      ++*count;
      return false;
    });
  }
  const auto deadline = start_ + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                     std::chrono::duration<double>(fraction * budget_.wall_s));
  return ompl::base::PlannerTerminationCondition([count, deadline] {
    ++*count;
    return std::chrono::steady_clock::now() >= deadline;
  });
}

void Reference::push(const road::Vec2& q, double speed) {
  s.push_back(p.empty() ? 0.0 : s.back() + (q - p.back()).norm());
  p.push_back(q);
  v.push_back(speed);
}

LaneGoal::LaneGoal(const ompl::base::SpaceInformationPtr& si, DistanceFn distance, SampleFn sample, std::uint32_t seed)
    : ompl::base::GoalSampleableRegion(si), distance_(std::move(distance)), sample_(std::move(sample)) {
  setThreshold(1e-9);  // distance 0 inside; OMPL tests distance < threshold
  rng_.setLocalSeed(seed);
}

std::uint32_t mixSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b) {
  auto split = [](std::uint64_t z) {
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  };
  const std::uint64_t z = split(split(split(seed) ^ a) ^ (b * 0x632be59bd9b4e019ULL));
  const auto out = static_cast<std::uint32_t>(z ^ (z >> 32));
  return out == 0 ? 1u : out;
}

OmplPlannerBase::OmplPlannerBase(std::string name, const planner::PfParams& params, const model::VehicleParams& vehicle,
                                 const OmplParams& ompl, std::uint64_t seed, int iterations_per_call)
    : p_(params),
      vehicle_(vehicle),
      op_(ompl),
      cost_(params, params.step_s, vehicle),
      seed_(seed),
      top_speed_mps_(vehicle.limits.max_speed_mps),
      name_(std::move(name)),
      iterations_per_call_(iterations_per_call) {}

void OmplPlannerBase::clear() { committed_ = Trajectory(); }

OmplPlannerBase::Attempt OmplPlannerBase::grow(ompl::base::Planner& planner, const ompl::base::ProblemDefinition& pdef,
                                               bool anytime, const ompl::base::PlannerTerminationCondition& first,
                                               const ompl::base::PlannerTerminationCondition& all) {
  planner.solve(first);
  if (anytime && pdef.hasExactSolution()) planner.solve(all);
  Attempt a;
  ompl::base::PlannerData pd(planner.getSpaceInformation());
  planner.getPlannerData(pd);
  a.tree_nodes = static_cast<int>(pd.numVertices());
  a.exact = pdef.hasExactSolution();
  return a;
}

double OmplPlannerBase::profileTime(double v0, double v_nom, double dist) const {
  // Constant acceleration a towards v_nom, then v_nom.
  const double a = std::max(op_.profile_accel_mps2, 1e-3);
  const double vn = std::max(v_nom, 0.5);
  dist = std::max(dist, 0.0);
  v0 = std::max(v0, 0.0);
  if (std::abs(v0 - vn) < 1e-6) return dist / vn;
  const double d1 = std::abs(vn * vn - v0 * v0) / (2.0 * a);
  if (v0 < vn) {
    if (dist <= d1) return (-v0 + std::sqrt(v0 * v0 + 2.0 * a * dist)) / a;
    return (vn - v0) / a + (dist - d1) / vn;
  }
  if (dist <= d1) return (v0 - std::sqrt(std::max(0.0, v0 * v0 - 2.0 * a * dist))) / a;
  return (v0 - vn) / a + (dist - d1) / vn;
}

Reference OmplPlannerBase::laneReference(const Context& c, int lane, double s_from, double length, double v) const {
  Reference ref;
  const road::Road& road = *c.road;
  const double co = vehicle_.geometry.centreOffset();
  for (double s = s_from; s <= s_from + length + kEps; s += kLaneRefSpacingM) {
    // The lane centre is where the body centre should be; the rear axle sits centreOffset behind it.
    const double sw = road.wrap(c.s0 + s);
    const road::Pose pose = road.toWorld(sw, road.laneOffset(sw, lane));
    ref.push(pose.position - co * road::Vec2(std::cos(pose.heading_rad), std::sin(pose.heading_rad)), v);
  }
  return ref;
}

void OmplPlannerBase::track(const Context& c, const Reference& ref, int steps, Trajectory& t) const {
  if (ref.p.size() < 2 || steps <= 0) return;
  const road::Road& road = *c.road;
  const model::VehicleGeometry& geo = vehicle_.geometry;
  const double T = c.step_s;
  const planner::ObstacleFrenet& of = c.frenet;
  const double obs_dt = c.obstacles->dt() > 0.0 ? c.obstacles->dt() : T;
  std::size_t idx = 0;
  bool first = true;
  int hint = -1;
  for (int j = 0; j < steps; ++j) {
    const model::State x = t.x.back();
    const road::Vec2 q = x.head<2>();
    // Nearest reference point: everywhere the first time, then in a window ahead of the last one.
    const std::size_t lo = first ? 0 : idx;
    const std::size_t hi = first ? ref.p.size() : std::min(ref.p.size(), idx + kNearestWindow);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = lo; i < hi; ++i) {
      const double dd = (ref.p[i] - q).squaredNorm();
      if (dd < best) {
        best = dd;
        idx = i;
      }
    }
    first = false;
    const double v = x[model::kVx];
    // Pure pursuit on the rear axle: the arc through the look-ahead point.
    const double ld = std::max(p_.lookahead_min_m, p_.lookahead_time_s * v);
    std::size_t k = idx;
    while (k + 1 < ref.p.size() && ref.s[k] - ref.s[idx] < ld) ++k;
    const road::Vec2 rel = ref.p[k] - q;
    const double alpha = geometry::wrapAngle(std::atan2(rel.y(), rel.x()) - x[model::kPsi]);
    const double dist = std::max(rel.norm(), 1.0);
    const double delta_target = std::clamp(std::atan(2.0 * geo.wheelbase_m * std::sin(alpha) / dist),
                                           -vehicle_.limits.max_steer_rad, vehicle_.limits.max_steer_rad);
    // Speed tracking with the profile's slope as feed-forward.
    std::size_t kn = idx;
    while (kn + 1 < ref.p.size() && ref.s[kn] - ref.s[idx] < std::max(v, 0.5) * T) ++kn;
    double a = op_.speed_gain_1_s * (ref.v[idx] - v) + (ref.v[kn] - ref.v[idx]) / T;
    // The predicted leaders: keep d_min(v) of eq. (9) to every OV that leads the ego in its own strip or in
    // the lane of the look-ahead point. The path is fixed, so the own strip's slack is the obstacle margin:
    // an OV closer than that across the road is one the ego cannot pass.
    if (of.steps > 0 && of.count > 0) {
      const double t_rel = t.t0_s + T * static_cast<double>(t.u.size()) - c.problem->t0_s;
      const int kk = std::clamp(static_cast<int>(std::lround(t_rel / obs_dt)), 0, of.steps - 1);
      const road::FrenetPoint fe = road.toFrenet(planner::egoBox(x, geo).centre, &hint);
      const planner::LateralStrip own = planner::bodyStrip(fe.d, 0.5 * geo.width_m, p_.margins.obstacle_m);
      const road::FrenetPoint fr = road.toFrenet(ref.p[k]);
      const planner::LateralStrip target = planner::laneStrip(road, fr.s, road.nearestLane(fr.s, fr.d));
      for (int o = 0; o < of.count; ++o) {
        const planner::RoadBox ov = of.box(kk, o);
        std::optional<planner::Lead> lead = planner::leads(road, fe.s, 0.5 * geo.length_m, own, ov);
        if (!lead) lead = planner::leads(road, fe.s, 0.5 * geo.length_m, target, ov);
        if (!lead) continue;
        const double v_o = of.speed[static_cast<std::size_t>(kk) * of.count + o];
        a = std::min(a,
                     op_.gap_gain_1_s2 * (lead->gap_m - cost_.safetyDistance(v)) + op_.rel_speed_gain_1_s * (v_o - v));
      }
    }
    model::Input u;
    u << a, (delta_target - x[model::kDelta]) / T;
    u = model::clampInput(x, u, T, vehicle_);
    t.u.push_back(u);
    t.x.push_back(model::step(x, u, T, vehicle_));
  }
}

bool OmplPlannerBase::goalBlocked(const Context& c, const GoalStretch& g) const {
  const planner::ObstacleFrenet& of = c.frenet;
  if (of.steps == 0 || of.count == 0) return false;
  const road::Road& road = *c.road;
  const double dt = c.obstacles->dt() > 0.0 ? c.obstacles->dt() : c.step_s;
  const int k_end = std::clamp(static_cast<int>(std::floor(c.horizon_s / dt + 1e-6)), 0, of.steps - 1);
  // The OVs in the lane's strip, as the leader searches see it (planner::leads), ahead of the ego's rear
  // bumper and not past the stretch: the ego would have to pass one of them in the lane.
  const planner::LateralStrip strip = planner::laneStrip(road, c.s0, g.lane);
  for (int o = 0; o < of.count; ++o) {
    const planner::RoadBox ov = of.box(k_end, o);
    if (!strip.reaches(ov.d_m, ov.half_width_m)) continue;
    const double ahead = road.deltaS(ov.s_m, c.s0);
    if (ahead + ov.half_length_m > -0.5 * vehicle_.geometry.length_m && ahead < g.s_hi + ov.half_length_m) {
      return true;
    }
  }
  return false;
}

std::vector<GoalStretch> OmplPlannerBase::goalOrder(const Context& c) const {
  const road::Road& road = *c.road;
  const int n = road.laneCount();
  const int pref = std::clamp(c.problem->preferred_lane, 0, n - 1);
  const double v_nom = c.problem->nominal_speed_mps;
  auto stretch = [&](int lane) {
    GoalStretch g;
    g.lane = lane;
    g.s_lo = op_.goal_near_fraction * v_nom * c.horizon_s;
    g.s_hi = v_nom * c.horizon_s;
    g.d_centre = road.laneOffset(road.wrap(c.s0 + 0.5 * (g.s_lo + g.s_hi)), lane);
    g.half_width = op_.goal_half_width_m;
    return g;
  };
  std::vector<GoalStretch> out = {stretch(pref)};
  // The other lane: the preferred lane's neighbour on the ego's side (either on a two-lane road).
  // Only a lane that is there at the stretch's end and leads on (where lanes end or appear) is a goal.
  const double need_m = planner::laneRunNeeded(v_nom);
  auto usable = [&](int lane) {
    return lane >= 0 && lane < n && road.laneExists(road.wrap(c.s0 + v_nom * c.horizon_s), lane) &&
           planner::laneWorthEntering(road, c.s0, c.start_lane, lane, need_m);
  };
  int other = c.start_lane > pref ? pref + 1 : pref - 1;
  if (!usable(other)) other = c.start_lane >= pref ? pref - 1 : pref + 1;
  if (usable(other) && other != pref) {
    out.push_back(stretch(other));
    if (goalBlocked(c, out[0]) && !goalBlocked(c, out[1])) std::swap(out[0], out[1]);
  }
  return out;
}

std::optional<Trajectory> OmplPlannerBase::finish(const Context& c, const GoalStretch& g, const Attempt& a) const {
  Trajectory t = a.raw;
  if (t.u.size() > static_cast<std::size_t>(c.steps)) {
    t.u.resize(static_cast<std::size_t>(c.steps));
    t.x.resize(static_cast<std::size_t>(c.steps) + 1);
  }
  if (t.u.empty() || t.x.size() != t.u.size() + 1) return std::nullopt;
  const road::Road& road = *c.road;
  const planner::PlanningProblem& pb = *c.problem;
  if (t.u.size() < static_cast<std::size_t>(c.steps)) {
    // Continue to the horizon on the goal lane so that C sums over the same steps as the PF planner's.
    const model::State& xe = t.x.back();
    const double s_end = road.deltaS(bodyCentreFrenet(c, vehicle_.geometry, xe[0], xe[1], xe[2]).s, c.s0);
    const Reference ref =
        laneReference(c, g.lane, s_end - 5.0, 3.0 * pb.nominal_speed_mps * c.horizon_s + 20.0, pb.nominal_speed_mps);
    Trajectory ext = t;
    track(c, ref, c.steps - static_cast<int>(t.u.size()), ext);
    if (planner::trajectoryIsSafe(ext, road, *c.obstacles, pb.t0_s, vehicle_, p_.margins)) return ext;
  }
  if (planner::trajectoryIsSafe(t, road, *c.obstacles, pb.t0_s, vehicle_, p_.margins)) return t;
  return std::nullopt;
}

PlanResult OmplPlannerBase::plan(const planner::PlanningProblem& problem) {
  const auto t_start = std::chrono::steady_clock::now();
  PlanResult result;
  const road::Road& road = *problem.road;
  // Sampled speeds, the tracker's and the goal's stay within the speed limit.
  vehicle_.limits.max_speed_mps = std::min(top_speed_mps_, problem.speed_limit_mps);
  Context c;
  c.problem = &problem;
  c.road = &road;
  c.obstacles = problem.obstacles != nullptr ? problem.obstacles : &no_obstacles_;
  c.frenet.build(road, *c.obstacles);
  const road::FrenetPoint f0 = road.toFrenet(planner::egoBox(problem.start, vehicle_.geometry).centre);
  c.s0 = road.wrap(f0.s);
  c.start_lane = road.nearestLane(f0.s, f0.d);
  c.step_s = p_.step_s;
  c.horizon_s = p_.horizon_s;
  c.steps = static_cast<int>(std::floor(p_.horizon_s / p_.step_s + 1e-6));
  c.road_tolerance_m = planner::startTolerance(road, problem.start, vehicle_.geometry, p_.margins.road_m);

  const BudgetMeter meter(problem.budget, problem.budget.calls * iterations_per_call_);
  const std::vector<GoalStretch> goals = goalOrder(c);
  std::optional<Trajectory> best;
  int tree_nodes = 0;
  int reached = 0;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    if (i > 0 && meter.spent(1.0)) break;
    const double first = (i == 0 && goals.size() > 1) ? 0.5 : 1.0;
    const Attempt a =
        solve(c, goals[i], meter.until(first), meter.until(1.0), mixSeed(seed_, cycle_, static_cast<std::uint64_t>(i)));
    tree_nodes += a.tree_nodes;
    if (!a.found) continue;
    std::optional<Trajectory> t = finish(c, goals[i], a);
    if (!t) continue;
    t->cost = cost_.total(*t, 0, road, c.frenet, problem.preferred_lane, problem.nominal_speed_mps);
    if (a.exact) {
      best = std::move(t);
      ++reached;
      break;
    }
    // Approximate: keep the one that lasts longest, then the cheapest, and try the next lane.
    if (!best || t->u.size() > best->u.size() || (t->u.size() == best->u.size() && t->cost < best->cost)) {
      best = std::move(t);
    }
  }
  ++cycle_;

  if (best) {
    result.trajectory = std::move(*best);
    const model::State& xe = result.trajectory.x.back();
    const road::FrenetPoint fe = bodyCentreFrenet(c, vehicle_.geometry, xe[0], xe[1], xe[2]);
    const int end_lane = road.nearestLane(fe.s, fe.d);
    result.mode = end_lane > c.start_lane   ? planner::Mode::kChangeLeft
                  : end_lane < c.start_lane ? planner::Mode::kChangeRight
                                            : planner::Mode::kStayLane;
    result.status = PlanStatus::kOk;
  } else {
    // The PF planner's fallback: keep the previous plan from t0 when it is still safe, else brake in lane.
    planner::applyFallback(result, committed_, problem, vehicle_, p_.margins, p_.step_s, c.steps);
    result.trajectory.cost =
        cost_.total(result.trajectory, 0, road, c.frenet, problem.preferred_lane, problem.nominal_speed_mps);
  }
  committed_ = result.trajectory;
  result.diag.calls = meter.iterations();
  result.diag.calls_added = reached;
  result.diag.tree_nodes = tree_nodes;
  result.diag.plan_time_ms = 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

}  // namespace pfdrive::baselines::detail
