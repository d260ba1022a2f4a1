#pragma once
// Internal to baselines/: what the three OMPL planners share — the per-cycle context, the goal stretch
// and the lane rule, the iteration/time budget as OMPL termination conditions, the road-frame state
// sampler and the goal's test and sampler, the tracker (pure pursuit + speed + gap keeping) and the plan()
// flow with the PF fallback.
// See ompl_planners.hpp for the rules.
#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <functional>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/util/RandomNumbers.h>

#include "baselines/ompl_planners.hpp"
#include "planner/common/cost.hpp"
#include "planner/common/safety.hpp"

namespace pfdrive::baselines::detail {

// Everything one cycle needs, computed once.
struct Context {
  const planner::PlanningProblem* problem = nullptr;
  const road::Road* road = nullptr;
  const prediction::ObstacleSets* obstacles = nullptr;  // never null (an empty set when the problem has none)
  planner::ObstacleFrenet frenet;
  double s0 = 0.0;  // Frenet s of the ego's body centre at t0
  int start_lane = 0;
  int steps = 0;                  // K = floor(T_f / T_s)
  double horizon_s = 0;           // T_f
  double step_s = 0;              // T_s
  double road_tolerance_m = 0.0;  // planner::startTolerance of the start: states may not go further off the road
};

// A stretch of a lane: the goal region (body centre), s relative to Context::s0.
struct GoalStretch {
  int lane = 0;
  double s_lo = 0.0, s_hi = 0.0;
  double d_centre = 0.0;
  double half_width = 1.0;
};

// 0 inside the stretch, else the Frenet distance to it [m].
double goalDistance(const Context& c, const GoalStretch& g, const road::FrenetPoint& f);
// The goal test of a rear-axle pose (x, y, psi): goalDistance of its body centre plus 10 per rad of heading
// error beyond yaw_tol_rad (so that the end state can settle in the lane).
double goalPoseDistance(const Context& c, const GoalStretch& g, const model::VehicleGeometry& geo, double x, double y,
                        double psi, double yaw_tol_rad);
// A rear-axle pose in the goal stretch: body centre at s0 + s_rel, s_rel uniform in [s_lo, s_hi], within 80 % of
// the half width of the stretch's centre, heading along the road. `s_rel` (if given) gets the arc length drawn.
road::Pose sampleGoalPose(const Context& c, const GoalStretch& g, const model::VehicleGeometry& geo, ompl::RNG& rng,
                          double* s_rel = nullptr);
// The rear-axle pose of the ego whose body centre is at `centre` with heading heading_rad.
road::Pose rearAxlePose(const road::Vec2& centre, double heading_rad, const model::VehicleGeometry& g);
// A rear-axle pose whose body centre lies on the road ahead (s0 + [s_lo, s_hi], d across the road less
// half the ego's width), heading within +-spread of the road's: what the samplers draw from.
road::Pose sampleRoadPose(const Context& c, const model::VehicleGeometry& g, ompl::RNG& rng, double s_lo, double s_hi,
                          double spread_rad);

// The state sampler of every planner here: the road ahead in road coordinates (a uniform box around the
// stadium would mostly miss the thin annulus of the road). sampleUniform draws a pose by sampleRoadPose and
// hands it to `put`, which writes it into the planner's state and draws what else that holds from the same
// generator; sampleUniformNear and sampleGaussian move a state's (x, y) through `shift` and keep the rest.
class RoadSampler : public ompl::base::StateSampler {
 public:
  using PutFn = std::function<void(const road::Pose& rear, ompl::RNG& rng, ompl::base::State* out)>;
  using ShiftFn = std::function<void(const ompl::base::State* from, double dx_m, double dy_m, ompl::base::State* out)>;
  RoadSampler(const ompl::base::StateSpace* space, const Context& c, const model::VehicleGeometry& g, double s_lo,
              double s_hi, double spread_rad, std::uint32_t seed, PutFn put, ShiftFn shift);
  void sampleUniform(ompl::base::State* s) override;
  void sampleUniformNear(ompl::base::State* s, const ompl::base::State* near, double distance) override;
  void sampleGaussian(ompl::base::State* s, const ompl::base::State* mean, double std_dev) override;

 private:
  const Context& c_;
  model::VehicleGeometry g_;
  double s_lo_, s_hi_, spread_;
  PutFn put_;
  ShiftFn shift_;
};
// Frenet point of the body centre of the ego at rear-axle pose (x, y, psi) (planner::bodyFrenet is more: the
// whole body in the road frame, with its extent across the road and its lateral speed).
road::FrenetPoint bodyCentreFrenet(const Context& c, const model::VehicleGeometry& geo, double x, double y, double psi);

// The (x, y) bounds of a state space: the axis-aligned box around the road between s_from and s_to (relative
// to s0), padded by pad_m.
ompl::base::RealVectorBounds localBounds(const Context& c, double s_from, double s_to, double pad_m);

// The deterministic iteration count or the wall clock, as cumulative OMPL termination conditions.
class BudgetMeter {
 public:
  BudgetMeter(const planner::Budget& b, int total_iterations);
  // True once `fraction` of the whole budget is spent; each evaluation counts one iteration.
  ompl::base::PlannerTerminationCondition until(double fraction) const;
  int iterations() const { return *count_; }
  // The same test without counting.
  bool spent(double fraction) const;

 private:
  planner::Budget budget_;
  int total_ = 0;
  std::shared_ptr<int> count_;
  std::chrono::steady_clock::time_point start_;
};

// A dense reference for the tracker: rear-axle path points, cumulative length, speed.
struct Reference {
  std::vector<road::Vec2> p;
  std::vector<double> s;
  std::vector<double> v;
  void push(const road::Vec2& q, double speed);
};

// A goal region given by a distance (0 inside; OMPL's test is strict, so the threshold is tiny) and a
// sampler of states inside it, with its own seeded generator.
class LaneGoal : public ompl::base::GoalSampleableRegion {
 public:
  using DistanceFn = std::function<double(const ompl::base::State*)>;
  using SampleFn = std::function<void(ompl::RNG&, ompl::base::State*)>;
  LaneGoal(const ompl::base::SpaceInformationPtr& si, DistanceFn distance, SampleFn sample, std::uint32_t seed);
  double distanceGoal(const ompl::base::State* st) const override { return distance_(st); }
  void sampleGoal(ompl::base::State* st) const override { sample_(rng_, st); }
  unsigned int maxSampleCount() const override { return 1u << 30; }

 private:
  DistanceFn distance_;
  SampleFn sample_;
  mutable ompl::RNG rng_;
};

// splitmix64 of (seed, a, b) folded to a non-zero 32-bit seed.
std::uint32_t mixSeed(std::uint64_t seed, std::uint64_t a, std::uint64_t b);

class OmplPlannerBase : public planner::Planner {
 public:
  OmplPlannerBase(std::string name, const planner::PfParams& params, const model::VehicleParams& vehicle,
                  const OmplParams& ompl, std::uint64_t seed, int iterations_per_call);
  std::string name() const override { return name_; }
  planner::PlanResult plan(const planner::PlanningProblem& problem) override;
  void clear() override;

 protected:
  struct Attempt {
    bool found = false;       // some path (exact or approximate) with at least one step
    bool exact = false;       // it reaches the goal
    planner::Trajectory raw;  // from problem.start at T_s, re-simulated with model::step
    int tree_nodes = 0;
  };
  // One lane's goal: grow until `first` (no exact solution -> return), and, for an anytime planner,
  // improve until `all`. `seed` is the attempt's local seed for every RNG the planner owns.
  virtual Attempt solve(const Context& c, const GoalStretch& g, const ompl::base::PlannerTerminationCondition& first,
                        const ompl::base::PlannerTerminationCondition& all, std::uint32_t seed) = 0;
  // What solve() does with its planner, set up on `pdef`: grow until `first`; an anytime planner that reached
  // the goal goes on improving until `all`. The attempt's tree size and whether it reached the goal (the
  // path is the caller's to read).
  static Attempt grow(ompl::base::Planner& planner, const ompl::base::ProblemDefinition& pdef, bool anytime,
                      const ompl::base::PlannerTerminationCondition& first,
                      const ompl::base::PlannerTerminationCondition& all);

  // Appends `steps` steps to t (from t.x.back()) tracking `ref`, with the gap law on the OVs.
  void track(const Context& c, const Reference& ref, int steps, planner::Trajectory& t) const;
  // The centre line of `lane` (rear-axle points) from s_from to s_from + length (relative to s0), at v.
  Reference laneReference(const Context& c, int lane, double s_from, double length, double v) const;
  // Distance covered in time t under the speed profile's constant acceleration towards v_nom from v0, and
  // its inverse (the time to cover a distance).
  double profileTime(double v0, double v_nom, double dist) const;

  planner::PfParams p_;
  model::VehicleParams vehicle_;  // its top speed within the problem's speed limit, set at each plan()
  OmplParams op_;
  planner::TrajectoryCost cost_;
  std::uint64_t seed_;

 private:
  double top_speed_mps_;  // the vehicle's own
  std::string name_;
  int iterations_per_call_;
  std::uint64_t cycle_ = 0;
  planner::Trajectory committed_;
  prediction::ObstacleSets no_obstacles_;

  std::vector<GoalStretch> goalOrder(const Context& c) const;
  bool goalBlocked(const Context& c, const GoalStretch& g) const;
  // The raw attempt continued to K steps (or cut to K) and checked; nullopt when nothing safe.
  std::optional<planner::Trajectory> finish(const Context& c, const GoalStretch& g, const Attempt& a) const;
};

// The planners (ompl_control.cpp, ompl_rrtstar.cpp).
std::unique_ptr<planner::Planner> makeControlPlanner(bool sst, const planner::PfParams& params,
                                                     const model::VehicleParams& vehicle, const OmplParams& ompl,
                                                     std::uint64_t seed);
std::unique_ptr<planner::Planner> makeRrtStarPlanner(const planner::PfParams& params,
                                                     const model::VehicleParams& vehicle, const OmplParams& ompl,
                                                     std::uint64_t seed);

}  // namespace pfdrive::baselines::detail
