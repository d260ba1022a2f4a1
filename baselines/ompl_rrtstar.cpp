// ompl::geometric::RRTstar on a Reeds-Shepp space driven forwards only, then a speed profile and a tracking
// re-simulation.
#include <algorithm>
#include <cmath>
#include <memory>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "baselines/ompl_common.hpp"

namespace pfdrive::baselines::detail {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

using Pose2 = ob::SE2StateSpace::StateType;

// Writes a rear-axle pose into an SE(2) state.
void setPose(const road::Pose& rear, ob::State* s) {
  auto* p = s->as<Pose2>();
  p->setXY(rear.position.x(), rear.position.y());
  p->setYaw(geometry::wrapAngle(rear.heading_rad));
}

// The road sampler for rear-axle poses.
std::shared_ptr<ob::StateSampler> roadPoseSampler(const ob::StateSpace* space, const Context& c,
                                                  const model::VehicleGeometry& g, double s_lo, double s_hi,
                                                  double spread, std::uint32_t seed) {
  return std::make_shared<RoadSampler>(
      space, c, g, s_lo, s_hi, spread, seed, [](const road::Pose& rear, ompl::RNG&, ob::State* s) { setPose(rear, s); },
      [](const ob::State* from, double dx, double dy, ob::State* s) {
        const auto* n = from->as<Pose2>();
        auto* p = s->as<Pose2>();
        p->setXY(n->getX() + dx, n->getY() + dy);
        p->setYaw(n->getYaw());
      });
}

// Valid interpolated states every `resolution` metres, and driving forwards: a Reeds-Shepp edge may
// contain reversing segments, which our forward-only car cannot follow.
class ForwardMotionValidator : public ob::MotionValidator {
 public:
  ForwardMotionValidator(ob::SpaceInformation* si, double resolution_m)
      : ob::MotionValidator(si), resolution_(resolution_m) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override { return check(a, b, nullptr); }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    return check(a, b, &last_valid);
  }

 private:
  double resolution_;

  bool check(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>* last_valid) const {
    const int n = std::max(1, static_cast<int>(std::ceil(si_->distance(a, b) / resolution_)));
    ob::State* prev = si_->allocState();
    ob::State* cur = si_->allocState();
    si_->copyState(prev, a);
    bool ok = true;
    int i = 1;
    for (; i <= n; ++i) {
      si_->getStateSpace()->interpolate(a, b, static_cast<double>(i) / n, cur);
      const auto* p0 = prev->as<Pose2>();
      const auto* p1 = cur->as<Pose2>();
      const double dx = p1->getX() - p0->getX(), dy = p1->getY() - p0->getY();
      const bool forward = dx * std::cos(p0->getYaw()) + dy * std::sin(p0->getYaw()) > -1e-9;
      if (!forward || !si_->isValid(cur)) {
        ok = false;
        break;
      }
      si_->copyState(prev, cur);
    }
    if (!ok && last_valid != nullptr) {
      last_valid->second = static_cast<double>(i - 1) / n;
      if (last_valid->first != nullptr) si_->copyState(last_valid->first, prev);
    }
    ok ? ++valid_ : ++invalid_;
    si_->freeState(prev);
    si_->freeState(cur);
    return ok;
  }
};

class SeededRRTstar : public og::RRTstar {
 public:
  SeededRRTstar(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTstar(si) { rng_.setLocalSeed(seed); }
};

class RrtStarPlanner final : public OmplPlannerBase {
 public:
  RrtStarPlanner(const planner::PfParams& params, const model::VehicleParams& vehicle, const OmplParams& ompl,
                 std::uint64_t seed)
      : OmplPlannerBase("rrtstar", params, vehicle, ompl, seed, ompl.iterations_per_call_rrtstar) {}

 protected:
  Attempt solve(const Context& c, const GoalStretch& g, const ob::PlannerTerminationCondition& first,
                const ob::PlannerTerminationCondition& all, std::uint32_t seed) override;

 private:
  // The speed profile along a dense path (see ompl_planners.hpp); yaw[i] is the path heading at ref.p[i].
  void speedProfile(const Context& c, const std::vector<double>& yaw, Reference& ref) const;
};

void RrtStarPlanner::speedProfile(const Context& c, const std::vector<double>& yaw, Reference& ref) const {
  const std::size_t n = ref.p.size();
  const double a = op_.profile_accel_mps2;
  const double v_nom = std::clamp(c.problem->nominal_speed_mps, 0.0, vehicle_.limits.max_speed_mps);
  // Curvature over a pure-pursuit look-ahead window: what the tracker drives, not the arcs' 1/r_min.
  const double half_window = 0.5 * std::max(p_.lookahead_min_m, p_.lookahead_time_s * v_nom);
  std::vector<double> cap(n, v_nom);
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (ref.s[i] - ref.s[lo] > half_window) ++lo;
    while (hi + 1 < n && ref.s[hi] - ref.s[i] < half_window) ++hi;
    const double len = ref.s[hi] - ref.s[lo];
    if (len > 1e-3) {
      const double kappa = std::abs(geometry::wrapAngle(yaw[hi] - yaw[lo])) / len;
      if (kappa > 1e-6) cap[i] = std::min(cap[i], std::sqrt(op_.lateral_accel_max_mps2 / kappa));
    }
  }
  // Forward pass: constant acceleration towards v_nom from the start speed, below the caps.
  ref.v[0] = std::max(0.0, c.problem->start[model::kVx]);
  for (std::size_t i = 1; i < n; ++i) {
    const double ds = ref.s[i] - ref.s[i - 1];
    const double vp = ref.v[i - 1];
    const double up = std::sqrt(vp * vp + 2.0 * a * ds);
    const double down = std::sqrt(std::max(0.0, vp * vp - 2.0 * a * ds));
    ref.v[i] = std::min(vp < v_nom ? std::min(up, v_nom) : std::max(down, v_nom), cap[i]);
  }
  // Backward pass: slow down in time for what comes.
  for (std::size_t i = n - 1; i-- > 0;) {
    const double ds = ref.s[i + 1] - ref.s[i];
    ref.v[i] = std::min(ref.v[i], std::sqrt(ref.v[i + 1] * ref.v[i + 1] + 2.0 * a * ds));
  }
}

RrtStarPlanner::Attempt RrtStarPlanner::solve(const Context& c, const GoalStretch& g,
                                              const ob::PlannerTerminationCondition& first,
                                              const ob::PlannerTerminationCondition& all, std::uint32_t seed) {
  const model::VehicleParams& vp = vehicle_;
  const model::VehicleGeometry& geo = vp.geometry;
  const road::Road& road = *c.road;
  const double r_min = geo.wheelbase_m / std::tan(vp.limits.max_steer_rad);
  // Reeds-Shepp: a symmetric distance (RRT* rewires both ways); the motion validator keeps the car moving
  // forwards. (OMPL 1.5.2's DubinsStateSpace aborts on numerical assertions on this road.)
  auto space = std::make_shared<ob::ReedsSheppStateSpace>(r_min);
  space->setBounds(localBounds(c, -10.0, g.s_hi + 30.0, 10.0));
  const double sample_hi = g.s_hi + 15.0;
  space->setStateSamplerAllocator([&c, &geo, sample_hi, this, seed](const ob::StateSpace* sp) {
    return roadPoseSampler(sp, c, geo, 0.0, sample_hi, op_.sample_heading_spread_rad, mixSeed(seed, 1, 0));
  });

  auto si = std::make_shared<ob::SpaceInformation>(space);
  const prediction::ObstacleSets& obs = *c.obstacles;
  const planner::SafetyMargins& m = p_.margins;
  const double v0 = c.problem->start[model::kVx];
  const double v_nom = c.problem->nominal_speed_mps;
  // A pose has no time: the ego passes it when the speed profile has covered the arc length to it.
  si->setStateValidityChecker([&, v0, v_nom](const ob::State* s) {
    const auto* p = s->as<Pose2>();
    model::State x;
    x << p->getX(), p->getY(), p->getYaw(), std::max(v0, 0.0), 0.0;
    if (!planner::onRoad(road, x, geo, m.road_m, c.road_tolerance_m)) return false;
    const double rel = road.deltaS(bodyCentreFrenet(c, geo, x[0], x[1], x[2]).s, c.s0);
    const double t_est = profileTime(v0, v_nom, rel);
    for (double dt : {-op_.time_slack_s, 0.0, op_.time_slack_s}) {
      if (!planner::obstacleFreeAt(obs, std::max(0.0, t_est + dt), x, geo, m.obstacle_m)) return false;
    }
    return true;
  });
  si->setMotionValidator(std::make_shared<ForwardMotionValidator>(si.get(), op_.motion_resolution_m));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::ReedsSheppStateSpace> start(space);
  start->setXY(c.problem->start[model::kPX], c.problem->start[model::kPY]);
  start->setYaw(geometry::wrapAngle(c.problem->start[model::kPsi]));
  pdef->addStartState(start);
  const double yaw_tol = op_.goal_yaw_tol_rad;
  auto goal = std::make_shared<LaneGoal>(
      si,
      [&c, &g, &geo, yaw_tol](const ob::State* s) {
        const auto* p = s->as<Pose2>();
        return goalPoseDistance(c, g, geo, p->getX(), p->getY(), p->getYaw(), yaw_tol);
      },
      [&c, &g, &geo](ompl::RNG& rng, ob::State* s) { setPose(sampleGoalPose(c, g, geo, rng), s); },
      mixSeed(seed, 3, 0));
  pdef->setGoal(goal);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  auto planner = std::make_shared<SeededRRTstar>(si, mixSeed(seed, 4, 0));
  planner->setRange(op_.rrtstar_range_m);
  planner->setGoalBias(op_.goal_bias);
  planner->setProblemDefinition(pdef);
  planner->setup();
  // RRT* is anytime: with the goal reached it keeps shortening the path until the whole budget is spent.
  Attempt a = grow(*planner, *pdef, true, first, all);
  if (pdef->hasSolution()) {
    og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
    if (path.getStateCount() >= 2 && path.length() > 1e-3) {
      path.interpolate(std::max(2u, static_cast<unsigned>(std::ceil(path.length() / op_.motion_resolution_m))));
      Reference ref;
      std::vector<double> yaw;
      for (std::size_t i = 0; i < path.getStateCount(); ++i) {
        const auto* p = path.getState(i)->as<Pose2>();
        const road::Vec2 q(p->getX(), p->getY());
        if (!ref.p.empty() && (q - ref.p.back()).norm() < 1e-6) continue;
        ref.push(q, 0.0);
        yaw.push_back(p->getYaw());
      }
      // Then on along the end lane, so that the tracker always has a look-ahead point.
      const road::Vec2 qe = ref.p.back();
      const double s_end = road.deltaS(bodyCentreFrenet(c, geo, qe.x(), qe.y(), yaw.back()).s, c.s0);
      const road::FrenetPoint fe = bodyCentreFrenet(c, geo, qe.x(), qe.y(), yaw.back());
      const int end_lane = road.nearestLane(fe.s, fe.d);
      const Reference tail = laneReference(c, end_lane, s_end + 1.0, 2.0 * v_nom * c.horizon_s + 30.0, 0.0);
      for (const road::Vec2& q : tail.p) {
        const road::FrenetPoint f = road.toFrenet(q);
        yaw.push_back(yaw.back() + geometry::wrapAngle(road.headingAt(f.s) - yaw.back()));
        ref.push(q, 0.0);
      }
      // Keep the yaws continuous for the curvature windows.
      for (std::size_t i = 1; i < yaw.size(); ++i) yaw[i] = yaw[i - 1] + geometry::wrapAngle(yaw[i] - yaw[i - 1]);
      speedProfile(c, yaw, ref);
      planner::Trajectory& t = a.raw;
      t.t0_s = c.problem->t0_s;
      t.dt_s = c.step_s;
      t.x.push_back(c.problem->start);
      track(c, ref, c.steps, t);
      a.found = !t.u.empty();
    }
  }
  planner->clear();  // the tree goes with the cycle (see ompl_planners.hpp)
  return a;
}

}  // namespace

std::unique_ptr<planner::Planner> makeRrtStarPlanner(const planner::PfParams& params,
                                                     const model::VehicleParams& vehicle, const OmplParams& ompl,
                                                     std::uint64_t seed) {
  return std::make_unique<RrtStarPlanner>(params, vehicle, ompl, seed);
}

}  // namespace pfdrive::baselines::detail
