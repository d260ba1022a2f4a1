// The planner-interface contract, one parameterised test over every planner (pf, rrt, sst, rrtstar) on
// the synthetic stadium: a safe, finite, well-formed trajectory within the budget and the limits.
#include <gtest/gtest.h>

#include <cmath>

#include "baselines/ompl_planners.hpp"
#include "planner/common/safety.hpp"
#include "planner/pf/pf_params.hpp"
#include "planner/pf/pf_planner.hpp"
#include "planning_scene.hpp"

namespace pfdrive::baselines {
namespace {

// The planner under test by name: the PF planner or an OMPL baseline.
std::unique_ptr<planner::Planner> makePlanner(const std::string& name, const planner::PfParams& params,
                                              const model::VehicleParams& vehicle, std::uint64_t seed) {
  if (name == "pf") return std::make_unique<planner::PfPlanner>(params, vehicle, seed);
  return makeOmplPlanner(name, params, vehicle, seed);
}

using geometry::Vec2;
using planner::PlanResult;
using planner::PlanStatus;
using prediction::ObstacleState;

// Lane 0 centre is the reference (d = 0, y = -1.75 on the bottom straight); lane 1 (preferred) is at
// d = 3.5 (y = +1.75); the bottom straight runs east.
class PlannerContract : public ::testing::TestWithParam<std::string>, protected test::PlanningScene {
 protected:
  // What every result must satisfy: non-empty, finite, x and u agree with model::step, inputs within
  // the box (2), safe against S_k, horizon <= T_f.
  void expectWellFormed(const PlanResult& r, const planner::PlanningProblem& pb) const {
    const planner::Trajectory& t = r.trajectory;
    ASSERT_FALSE(t.empty());
    ASSERT_EQ(t.x.size(), t.u.size() + 1);
    EXPECT_LE(t.u.size(), 16u);  // floor(5 / 0.3)
    EXPECT_DOUBLE_EQ(t.dt_s, params.step_s);
    EXPECT_TRUE(std::isfinite(t.cost));
    EXPECT_EQ(t.x.front(), pb.start);
    for (std::size_t k = 0; k < t.u.size(); ++k) {
      ASSERT_TRUE(t.x[k + 1].allFinite());
      ASSERT_TRUE(t.u[k].allFinite());
      EXPECT_GE(t.u[k][0], -vehicle.limits.max_decel_mps2 - 1e-9);
      EXPECT_LE(t.u[k][0], vehicle.limits.max_accel_mps2 + 1e-9);
      EXPECT_LE(std::abs(t.u[k][1]), vehicle.limits.max_steer_rate_rad_s + 1e-9);
      EXPECT_LT((t.x[k + 1] - model::step(t.x[k], t.u[k], t.dt_s, vehicle)).norm(), 1e-9) << k;
    }
    EXPECT_TRUE(planner::trajectoryIsSafe(t, road, *pb.obstacles, pb.t0_s, vehicle, params.margins));
    EXPECT_LE(r.diag.calls, pb.budget.calls * 150 + 2);  // the deterministic cap (plus the final test)
  }
};

TEST_P(PlannerContract, FreeRoadKeepsThePreferredLane) {
  auto planner = makePlanner(GetParam(), params, vehicle, 7);
  const auto s = sets({});
  const auto pb = problem(egoAt(20, 1, 12.0), s);
  const PlanResult r = planner->plan(pb);
  expectWellFormed(r, pb);
  EXPECT_EQ(r.status, PlanStatus::kOk);
  EXPECT_EQ(r.mode, planner::Mode::kStayLane);
  // Goal: lane 1 (d = 3.5 +- 1) between 0.6 * 14 * 5 = 42 m and 70 m ahead, reached within the horizon.
  EXPECT_NEAR(finalOffset(r.trajectory), 3.5, 1.5);
  EXPECT_EQ(r.trajectory.u.size(), 16u);
}

TEST_P(PlannerContract, SlowOvAheadInThePreferredLaneIsNeverHit) {
  // Inner OV at 4 m/s 15 m ahead: at T_f it is 15 + 20 = 35 m ahead, inside [-2.25, 70 + 2.25] m: lane 1's
  // goal is blocked and lane 0 is tried first; whatever comes out never meets S_k.
  auto planner = makePlanner(GetParam(), params, vehicle, 7);
  const auto s = sets({ov("slow", 45 + 15, 1, 4.0)});
  const auto pb = problem(egoAt(45, 1, 8.0), s);
  const PlanResult r = planner->plan(pb);
  expectWellFormed(r, pb);
  EXPECT_EQ(r.status, PlanStatus::kOk);
  if (r.status == PlanStatus::kOk) {
    EXPECT_EQ(r.mode, planner::Mode::kChangeRight);
  }
}

TEST_P(PlannerContract, BlockedRoadFallsBackToBraking) {
  // Standing OVs in both lanes 12.5 m ahead of an ego at 14 m/s: no lane's goal can be reached safely.
  auto planner = makePlanner(GetParam(), params, vehicle, 7);
  const auto s = sets({ov("a", 70, 0, 0.0), ov("b", 70, 1, 0.0)});
  const auto pb = problem(egoAt(57.5, 1, 14.0), s);
  const PlanResult r = planner->plan(pb);
  ASSERT_FALSE(r.trajectory.empty());
  for (const auto& x : r.trajectory.x) EXPECT_TRUE(x.allFinite());
  EXPECT_NE(r.status, PlanStatus::kKeptCommitted);  // nothing was committed before
  if (r.status == PlanStatus::kOk) {
    EXPECT_TRUE(planner::trajectoryIsSafe(r.trajectory, road, s, 0.0, vehicle, params.margins));
  }
}

TEST_P(PlannerContract, SameSeedSameTrajectory) {
  const auto s = sets({ov("slow", 70, 1, 6.0)});
  const auto pb = problem(egoAt(45, 1, 10.0), s);
  auto a = makePlanner(GetParam(), params, vehicle, 9);
  auto b = makePlanner(GetParam(), params, vehicle, 9);
  for (int cycle = 0; cycle < 2; ++cycle) {
    const PlanResult ra = a->plan(pb);
    const PlanResult rb = b->plan(pb);
    ASSERT_EQ(ra.trajectory.x.size(), rb.trajectory.x.size());
    for (std::size_t k = 0; k < ra.trajectory.x.size(); ++k) EXPECT_EQ(ra.trajectory.x[k], rb.trajectory.x[k]);
    EXPECT_EQ(ra.diag.calls, rb.diag.calls);
  }
}

TEST_P(PlannerContract, RealTimeBudgetGivesASafePlan) {
  auto planner = makePlanner(GetParam(), params, vehicle, 3);
  const auto s = sets({ov("slow", 60, 1, 4.0)});
  auto pb = problem(egoAt(45, 1, 8.0), s);
  pb.budget.kind = planner::Budget::Kind::kRealTime;
  pb.budget.wall_s = 0.1;
  const PlanResult r = planner->plan(pb);
  ASSERT_FALSE(r.trajectory.empty());
  EXPECT_TRUE(planner::trajectoryIsSafe(r.trajectory, road, s, 0.0, vehicle, params.margins) ||
              r.status == PlanStatus::kFallbackBrake);
}

INSTANTIATE_TEST_SUITE_P(Planners, PlannerContract, ::testing::Values("pf", "rrt", "sst", "rrtstar"),
                         [](const auto& info) { return info.param; });

TEST(OmplFactory, UnknownNameThrows) {
  EXPECT_THROW(makeOmplPlanner("prm", planner::fullScalePreset(), model::VehicleParams{}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace pfdrive::baselines
