// ompl::control::RRT and SST in (x, y, psi, v, delta, t) with model::step as the state propagator.
#include <algorithm>
#include <cmath>
#include <memory>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleDirectedControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "baselines/ompl_common.hpp"

namespace pfdrive::baselines::detail {

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

// Subspaces of the compound state space.
enum Sub : unsigned { kXY = 0, kHeading = 1, kSpeed = 2, kSteer = 3, kTime = 4 };

model::State toModel(const ob::State* s) {
  const auto* cs = s->as<ob::CompoundState>();
  const auto* xy = cs->as<ob::RealVectorStateSpace::StateType>(kXY);
  model::State x;
  x << xy->values[0], xy->values[1], cs->as<ob::SO2StateSpace::StateType>(kHeading)->value,
      cs->as<ob::RealVectorStateSpace::StateType>(kSpeed)->values[0],
      cs->as<ob::RealVectorStateSpace::StateType>(kSteer)->values[0];
  return x;
}
double timeOf(const ob::State* s) {
  return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(kTime)->values[0];
}
void fromModel(const model::State& x, double t, ob::State* s) {
  auto* cs = s->as<ob::CompoundState>();
  auto* xy = cs->as<ob::RealVectorStateSpace::StateType>(kXY);
  xy->values[0] = x[model::kPX];
  xy->values[1] = x[model::kPY];
  cs->as<ob::SO2StateSpace::StateType>(kHeading)->value = geometry::wrapAngle(x[model::kPsi]);
  cs->as<ob::RealVectorStateSpace::StateType>(kSpeed)->values[0] = x[model::kVx];
  cs->as<ob::RealVectorStateSpace::StateType>(kSteer)->values[0] = x[model::kDelta];
  cs->as<ob::RealVectorStateSpace::StateType>(kTime)->values[0] = t;
}

// The road sampler for (x, y, psi, v, delta, t): the pose on the road, v, delta and t uniform in their limits.
std::shared_ptr<ob::StateSampler> roadStateSampler(const ob::StateSpace* space, const Context& c,
                                                   const model::VehicleParams& vp, double s_lo, double s_hi,
                                                   double heading_spread, std::uint32_t seed) {
  const model::VehicleLimits lim = vp.limits;
  const double horizon_s = c.horizon_s;
  return std::make_shared<RoadSampler>(
      space, c, vp.geometry, s_lo, s_hi, heading_spread, seed,
      [lim, horizon_s](const road::Pose& rear, ompl::RNG& rng, ob::State* s) {
        model::State x;
        x << rear.position.x(), rear.position.y(), rear.heading_rad, rng.uniformReal(0.0, lim.max_speed_mps),
            rng.uniformReal(-lim.max_steer_rad, lim.max_steer_rad);
        fromModel(x, rng.uniformReal(0.0, horizon_s), s);
      },
      [](const ob::State* from, double dx, double dy, ob::State* s) {
        model::State x = toModel(from);
        x[0] += dx;
        x[1] += dy;
        fromModel(x, timeOf(from), s);
      });
}

// Uniform controls in the box of eq. (2), from a generator with our seed.
class SeededControlSampler : public oc::ControlSampler {
 public:
  SeededControlSampler(const oc::ControlSpace* space, const model::VehicleLimits& l, std::uint32_t seed)
      : oc::ControlSampler(space), l_(l) {
    rng_.setLocalSeed(seed);
  }
  void sample(oc::Control* control) override {
    auto* u = control->as<oc::RealVectorControlSpace::ControlType>();
    u->values[0] = rng_.uniformReal(-l_.max_decel_mps2, l_.max_accel_mps2);
    u->values[1] = rng_.uniformReal(-l_.max_steer_rate_rad_s, l_.max_steer_rate_rad_s);
  }

 private:
  model::VehicleLimits l_;
};

// SST's objective: the stage cost of C at the end of each motion, times its number of T_s steps.
class StageCostObjective : public ob::OptimizationObjective {
 public:
  StageCostObjective(const ob::SpaceInformationPtr& si, const Context& c, const planner::TrajectoryCost& cost)
      : ob::OptimizationObjective(si), c_(c), cost_(cost) {}
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    const double dt = std::max(0.0, timeOf(b) - timeOf(a));
    const double obs_dt = c_.obstacles->dt() > 0.0 ? c_.obstacles->dt() : c_.step_s;
    const int k = static_cast<int>(std::lround(timeOf(b) / obs_dt));
    return ob::Cost(
        dt / c_.step_s *
        cost_.stage(toModel(b), k, *c_.road, c_.frenet, c_.problem->preferred_lane, c_.problem->nominal_speed_mps));
  }

 private:
  const Context& c_;
  const planner::TrajectoryCost& cost_;
};

// The planners with their own generator seeded by us (OMPL seeds it from a process-wide sequence).
class SeededRRT : public oc::RRT {
 public:
  SeededRRT(const oc::SpaceInformationPtr& si, std::uint32_t seed) : oc::RRT(si) { rng_.setLocalSeed(seed); }
};
class SeededSST : public oc::SST {
 public:
  SeededSST(const oc::SpaceInformationPtr& si, std::uint32_t seed) : oc::SST(si) { rng_.setLocalSeed(seed); }
};

class ControlPlanner final : public OmplPlannerBase {
 public:
  ControlPlanner(bool sst, const planner::PfParams& params, const model::VehicleParams& vehicle, const OmplParams& ompl,
                 std::uint64_t seed)
      : OmplPlannerBase(sst ? "sst" : "rrt", params, vehicle, ompl, seed, ompl.iterations_per_call_control),
        sst_(sst) {}

 protected:
  Attempt solve(const Context& c, const GoalStretch& g, const ob::PlannerTerminationCondition& first,
                const ob::PlannerTerminationCondition& all, std::uint32_t seed) override;

 private:
  bool sst_;
};

ControlPlanner::Attempt ControlPlanner::solve(const Context& c, const GoalStretch& g,
                                              const ob::PlannerTerminationCondition& first,
                                              const ob::PlannerTerminationCondition& all, std::uint32_t seed) {
  const model::VehicleParams& vp = vehicle_;
  const model::VehicleLimits& lim = vp.limits;
  const double T = c.step_s;
  const double s_reach = std::max(g.s_hi, lim.max_speed_mps * c.horizon_s);

  // State space: (x, y) [m], psi, (v, delta), t [s since t0] with weight 0 in the distance.
  auto xy = std::make_shared<ob::RealVectorStateSpace>(2);
  xy->setBounds(localBounds(c, -20.0, s_reach + 20.0, 10.0));
  auto speed = std::make_shared<ob::RealVectorStateSpace>(1);
  speed->setBounds(0.0, lim.max_speed_mps);
  auto steer = std::make_shared<ob::RealVectorStateSpace>(1);
  steer->setBounds(-lim.max_steer_rad, lim.max_steer_rad);
  auto tt = std::make_shared<ob::RealVectorStateSpace>(1);
  tt->setBounds(-1.0, c.horizon_s);  // -1 marks a motion that was unsafe inside a step (see propagate)
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(xy, 1.0);
  space->addSubspace(std::make_shared<ob::SO2StateSpace>(), op_.heading_weight_m);
  space->addSubspace(speed, op_.speed_weight_s);
  space->addSubspace(steer, op_.steer_weight_m);
  space->addSubspace(tt, 0.0);
  space->lock();
  const double sample_hi = g.s_hi + 20.0;
  space->setStateSamplerAllocator([&c, &vp, sample_hi, this, seed](const ob::StateSpace* sp) {
    return roadStateSampler(sp, c, vp, -2.0, sample_hi, op_.sample_heading_spread_rad, mixSeed(seed, 1, 0));
  });

  auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds bu(2);
  bu.setLow(0, -lim.max_decel_mps2);
  bu.setHigh(0, lim.max_accel_mps2);
  bu.setLow(1, -lim.max_steer_rate_rad_s);
  bu.setHigh(1, lim.max_steer_rate_rad_s);
  cspace->setBounds(bu);
  cspace->setControlSamplerAllocator([&lim, seed](const oc::ControlSpace* cs) {
    return std::make_shared<SeededControlSampler>(cs, lim, mixSeed(seed, 2, 0));
  });

  auto si = std::make_shared<oc::SpaceInformation>(space, cspace);
  const prediction::ObstacleSets& obs = *c.obstacles;
  const planner::SafetyMargins& m = p_.margins;
  si->setStateValidityChecker([&](const ob::State* s) {
    const double t = timeOf(s);
    if (!(t >= 0.0 && t <= c.horizon_s + 1e-9)) return false;
    const model::State x = toModel(s);
    return model::isAdmissible(x, vp) && planner::onRoad(*c.road, x, vp.geometry, m.road_m, c.road_tolerance_m) &&
           planner::obstacleFreeAt(obs, t, x, vp.geometry, m.obstacle_m);
  });
  // model::step over whole steps of T_s, the control projected by clampInput first (as in the re-simulation
  // below); the points inside each step are checked as trajectoryIsSafe does, t = -1 marks a failure.
  const int sub = std::max(1, m.substeps);
  si->setStatePropagator(
      [&, T, sub](const ob::State* from, const oc::Control* control, double duration, ob::State* result) {
        const double* cu = control->as<oc::RealVectorControlSpace::ControlType>()->values;
        const model::Input u_raw(cu[0], cu[1]);
        model::State x = toModel(from);
        double t = timeOf(from);
        bool ok = t >= 0.0;
        const int n = std::max(1, static_cast<int>(std::lround(duration / T)));
        for (int i = 0; i < n; ++i) {
          const model::Input u = model::clampInput(x, u_raw, T, vp);
          for (int j = 1; ok && j < sub; ++j) {
            const double h = T * j / sub;
            const model::State xj = model::step(x, u, h, vp);
            ok = planner::onRoad(*c.road, xj, vp.geometry, m.road_m, c.road_tolerance_m) &&
                 planner::obstacleFreeAt(obs, t + h, xj, vp.geometry, m.obstacle_m);
          }
          x = model::step(x, u, T, vp);
          t += T;
        }
        fromModel(x, ok ? t : -1.0, result);
      });
  si->setPropagationStepSize(T);
  si->setMinMaxControlDuration(1, static_cast<unsigned>(std::max(1, op_.max_control_steps)));
  const unsigned k = static_cast<unsigned>(std::max(1, op_.directed_control_samples));
  si->setDirectedControlSamplerAllocator(
      [k](const oc::SpaceInformation* s) { return std::make_shared<oc::SimpleDirectedControlSampler>(s, k); });
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(space);
  fromModel(c.problem->start, 0.0, start.get());
  pdef->addStartState(start);
  const double v_nom = c.problem->nominal_speed_mps;
  auto goal = std::make_shared<LaneGoal>(
      si,
      [&c, &g, &vp, yaw_tol = op_.goal_yaw_tol_rad](const ob::State* s) {
        const model::State x = toModel(s);
        return goalPoseDistance(c, g, vp.geometry, x[0], x[1], x[2], yaw_tol);
      },
      [&c, &g, &vp, v_nom](ompl::RNG& rng, ob::State* s) {
        double sr = 0.0;
        const road::Pose rear = sampleGoalPose(c, g, vp.geometry, rng, &sr);
        model::State x;
        x << rear.position.x(), rear.position.y(), rear.heading_rad, std::clamp(v_nom, 0.0, vp.limits.max_speed_mps),
            0.0;
        fromModel(x, std::min(c.horizon_s, sr / std::max(v_nom, 0.5)), s);
      },
      mixSeed(seed, 3, 0));
  pdef->setGoal(goal);

  std::shared_ptr<ob::Planner> planner;
  if (sst_) {
    auto p = std::make_shared<SeededSST>(si, mixSeed(seed, 4, 0));
    p->setGoalBias(op_.goal_bias);
    p->setSelectionRadius(op_.sst_selection_radius);
    p->setPruningRadius(op_.sst_pruning_radius);
    pdef->setOptimizationObjective(std::make_shared<StageCostObjective>(si, c, cost_));
    planner = p;
  } else {
    auto p = std::make_shared<SeededRRT>(si, mixSeed(seed, 4, 0));
    p->setGoalBias(op_.goal_bias);
    p->setIntermediateStates(false);
    planner = p;
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  // SST is anytime: with the goal reached it keeps improving until the whole budget is spent.
  Attempt a = grow(*planner, *pdef, sst_, first, all);
  if (pdef->hasSolution()) {
    const auto* path = pdef->getSolutionPath()->as<oc::PathControl>();
    // Re-simulate from the exact start on the T_s grid: each control held for its whole steps.
    planner::Trajectory& t = a.raw;
    t.t0_s = c.problem->t0_s;
    t.dt_s = T;
    t.x.push_back(c.problem->start);
    for (std::size_t i = 0; i < path->getControlCount(); ++i) {
      const double* cu = path->getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
      const model::Input u_raw(cu[0], cu[1]);
      const int n = std::max(1, static_cast<int>(std::lround(path->getControlDuration(i) / T)));
      for (int j = 0; j < n && static_cast<int>(t.u.size()) < c.steps; ++j) {
        const model::Input u = model::clampInput(t.x.back(), u_raw, T, vp);
        t.u.push_back(u);
        t.x.push_back(model::step(t.x.back(), u, T, vp));
      }
    }
    a.found = !t.u.empty();
  }
  planner->clear();  // the tree goes with the cycle (see ompl_planners.hpp)
  return a;
}

}  // namespace

std::unique_ptr<planner::Planner> makeControlPlanner(bool sst, const planner::PfParams& params,
                                                     const model::VehicleParams& vehicle, const OmplParams& ompl,
                                                     std::uint64_t seed) {
  return std::make_unique<ControlPlanner>(sst, params, vehicle, ompl, seed);
}

}  // namespace pfdrive::baselines::detail
