// The particle-filter planner: Algorithm 2 (kernel) and Algorithm 1 (planner) on the synthetic stadium.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "planner/pf/pf_kernel.hpp"
#include "planner/pf/pf_planner.hpp"
#include "planner/pf/tree.hpp"
#include "planning_scene.hpp"

namespace pfdrive::planner {
namespace {

using geometry::Vec2;
using prediction::ObstacleState;

// Lane 0 centre is the reference (d = 0); lane 1 (inner, preferred) is at d = 3.5. The bottom straight
// runs east along y = -1.75 (lane 0) and y = +1.75 (lane 1).
class PfPlannerTest : public ::testing::Test, protected test::PlanningScene {
 protected:
  // Algorithm 2 from `in` on the road without OVs.
  PfCallResult runOnFreeRoad(PfKernel& kernel, const PfCallInput& in, std::uint64_t seed) {
    return runAmong(kernel, in, {}, seed);
  }
};

TEST(PfKernelTerms, SafetyTermIsZeroBeyondDminAndGrowsInside) {
  // eq. (9) with f = identity: g = 0 for d > d_min, d_min - d inside.
  EXPECT_DOUBLE_EQ(safetyTerm(12.0, 8.0), 0.0);
  EXPECT_DOUBLE_EQ(safetyTerm(8.0, 8.0), 0.0);
  EXPECT_DOUBLE_EQ(safetyTerm(3.0, 8.0), 5.0);
  EXPECT_GT(safetyTerm(1.0, 8.0), safetyTerm(2.0, 8.0));
}

TEST(PfKernelTerms, SystematicResamplingKeepsTheDistribution) {
  // N = 1000 weights, four of them not zero: each of those is drawn floor(N q) or ceil(N q) times, whatever the
  // offset u0, and a particle of weight zero never.
  const int n = 1000;
  const std::vector<int> at = {0, 250, 600, n - 1};
  const std::vector<double> q = {0.1, 0.2, 0.3, 0.4};
  std::vector<double> w(n, 0.0);
  for (std::size_t j = 0; j < at.size(); ++j) w[static_cast<std::size_t>(at[j])] = q[j];
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uni(0.0, 1.0 / n);
  std::vector<int> idx(n + 8);
  for (int trial = 0; trial < 20; ++trial) {
    systematicResample(w.data(), n, uni(rng), idx.data());
    std::vector<int> count(n, 0);
    for (int i = 0; i < n; ++i) ++count[static_cast<std::size_t>(idx[static_cast<std::size_t>(i)])];
    int drawn = 0;
    for (std::size_t j = 0; j < at.size(); ++j) {
      EXPECT_NEAR(count[static_cast<std::size_t>(at[j])], n * q[j], 1.0) << "j = " << at[j];
      drawn += count[static_cast<std::size_t>(at[j])];
    }
    EXPECT_EQ(drawn, n) << "a particle of weight zero was drawn";
  }
}

TEST_F(PfPlannerTest, TheProposalStartsFromTheAppliedInputAndKeepsTheComfortLimits) {
  // Braking at 2 m/s^2 when the call starts, on a free road below v_nom: the MMSE acceleration moves from
  // there by at most the comfort jerk per step, never above the comfort acceleration, and the steering
  // rate keeps the comfort lateral jerk.
  PfKernel kernel(params, vehicle);
  PfCallInput in;
  in.x0 = egoAt(50, 1, 10.0);
  in.u0 = model::Input(-2.0, 0.0);
  in.steps = 16;
  in.target_lane = 0;  // a lane change: steering too
  in.v_target_mps = 14.0;
  const PfCallResult r = runOnFreeRoad(kernel, in, 3);
  ASSERT_TRUE(r.ok);
  const double step = params.comfort.max_jerk_mps3 * params.step_s;
  double before = in.u0[model::kAccel];
  bool accelerated = false;
  for (int k = 0; k < in.steps; ++k) {
    const double a = r.u[k][model::kAccel];
    EXPECT_LE(std::abs(a - before), step + 1e-9) << k;
    EXPECT_LE(a, params.comfort.max_accel_mps2 + 1e-9) << k;
    const double v = r.x[k][model::kVx];
    EXPECT_LE(v * v * std::abs(r.u[k][model::kSteerRate]) / vehicle.geometry.wheelbase_m,
              params.comfort.max_lat_jerk_mps3 + 1e-6)
        << k;
    accelerated = accelerated || a > 0.5;
    before = a;
  }
  EXPECT_TRUE(accelerated) << "the test proves nothing if the plan never leaves the braking";
}

TEST_F(PfPlannerTest, AStopBehindAStandingOvEasesOffTheBrakeAsTheCarComesToRest) {
  // 6 m/s, a standing OV 20 m ahead in the ego's lane, the other lane blocked beside it: the plan stops,
  // and its deceleration falls to zero with the speed at the comfort jerk, a >= -sqrt(2 j v).
  PfKernel kernel(params, vehicle);
  PfCallInput in;
  in.x0 = egoAt(50, 1, 6.0);
  in.steps = 16;
  in.target_lane = 1;
  in.v_target_mps = 14.0;
  const PfCallResult r = runAmong(kernel, in, {ov("a", 70, 1, 0.0), ov("b", 70, 0, 0.0)}, 4);
  ASSERT_TRUE(r.ok);
  bool braked = false;
  for (int k = 0; k < in.steps; ++k) {
    const double v = r.x[k][model::kVx];
    const double a = r.u[k][model::kAccel];
    EXPECT_GE(a, -std::sqrt(2.0 * params.comfort.max_jerk_mps3 * v) - 1e-9) << k;
    braked = braked || a < -1.0;
  }
  EXPECT_TRUE(braked) << "the test proves nothing if the plan never brakes";
  EXPECT_LT(r.x[static_cast<std::size_t>(in.steps)][model::kVx], 0.3);
}

TEST_F(PfPlannerTest, MmseOfIdenticalParticlesIsThatParticle) {
  // Without input noise every particle follows the same feedback law: the MMSE trajectory (17) is the
  // deterministic rollout of that law.
  params.sigma_accel_mps2 = 0.0;
  params.sigma_steer_rate_rad_s = 0.0;
  params.particles = 50;
  PfKernel kernel(params, vehicle);
  PfCallInput in;
  in.x0 = egoAt(50, 1, 12.0);
  in.steps = 10;
  in.target_lane = 1;
  in.v_target_mps = 14.0;
  const PfCallResult r = runOnFreeRoad(kernel, in, 1);
  ASSERT_TRUE(r.ok);
  for (int k = 0; k <= 10; ++k) {
    EXPECT_NEAR(r.x[k][0], kernel.particleX(k, 0), 1e-9) << k;
    EXPECT_NEAR(r.x[k][1], kernel.particleY(k, 37), 1e-9) << k;
  }
  // Identical particles never lose effective size.
  EXPECT_NEAR(r.min_ess, 50.0, 1e-6);
}

TEST_F(PfPlannerTest, ZeroWeightWhenEveryParticleMustHitTheObstacleSet) {
  // A wall of standing OVs across both lanes 6 m ahead of an ego at 14 m/s: braking at 3.6 m/s^2 needs
  // 27 m, so every particle enters S_k and Algorithm 2 terminates (line 9).
  PfKernel kernel(params, vehicle);
  PfCallInput in;
  in.x0 = egoAt(46, 1, 14.0);
  in.steps = 16;
  in.target_lane = 1;
  in.v_target_mps = 14.0;
  EXPECT_FALSE(runAmong(kernel, in, {ov("a", 57, 0, 0.0), ov("b", 57, 1, 0.0)}, 2).ok);
}

TEST_F(PfPlannerTest, ZeroWeightWhenTheLateralMotionCannotBeStoppedOnTheRoad) {
  // Lane 0 of the east curve (radius 61.75 m, left turn) at 14 m/s, body centre 0.5 m inside the lane
  // centre, the heading turned 10 deg towards the outside: 14 sin(10 deg) = 2.43 m/s towards the edge.
  // After one step of 0.3 s the body is still inside the edge less the margin (-1.75 + 0.25 = -1.5 m):
  // without the stopping-distance term of eq. (16) this start survives its first step (12 deg does not).
  // But steering back at the 5 m/s^2 limit leaves 5 - 14^2 / 61.75 = 1.83 m/s^2 across the curve, and
  // the body would come to rest ~1.6 m further out (2.43^2 / (2 * 1.83)): every particle is lost in that
  // first step. Heading along the lane, the same start plans the whole horizon.
  PfKernel kernel(params, vehicle);
  const auto s = sets({});
  ObstacleFrenet of;
  of.build(road, s);
  const double c = vehicle.geometry.centreOffset();
  auto start = [&](double heading_offset_rad) {
    const double a = -60.0 * M_PI / 180.0;  // body centre at -60 deg around (200, 60), radius 61.25 m
    const double psi = a + M_PI / 2 + heading_offset_rad;
    model::State x;
    x << 200.0 + 61.25 * std::cos(a) - c * std::cos(psi), 60.0 + 61.25 * std::sin(a) - c * std::sin(psi), psi, 14.0,
        std::atan(vehicle.geometry.wheelbase_m / 61.75);
    return x;
  };
  PfCallInput in;
  in.steps = 1;
  in.target_lane = 0;
  in.v_target_mps = 14.0;
  std::mt19937_64 rng(3);
  in.x0 = start(-10.0 * M_PI / 180.0);
  EXPECT_FALSE(kernel.run(in, road, s, of, rng).ok);
  in.x0 = start(0.0);
  in.steps = 16;
  EXPECT_TRUE(kernel.run(in, road, s, of, rng).ok);
}

TEST_F(PfPlannerTest, FreeRoadPlanKeepsTheLaneAndApproachesNominalSpeed) {
  PfPlanner planner(params, vehicle, 1);
  const auto s = sets({});
  const PlanResult r = planner.plan(problem(egoAt(20, 1, 12.0), s));
  EXPECT_EQ(r.status, PlanStatus::kOk);
  EXPECT_EQ(r.trajectory.u.size(), 16u);  // T = T_f / T_s = 5 / 0.3 -> 16 full steps
  EXPECT_NEAR(finalOffset(r.trajectory), 3.5, 0.3);
  EXPECT_GT(r.trajectory.x.back()[model::kVx], 13.0);
  for (std::size_t k = 0; k < r.trajectory.u.size(); ++k) {
    EXPECT_LE(std::abs(r.trajectory.u[k][0]), vehicle.limits.max_accel_mps2 + 1e-9);
    EXPECT_LE(std::abs(r.trajectory.u[k][1]), vehicle.limits.max_steer_rate_rad_s + 1e-9);
  }
}

TEST_F(PfPlannerTest, ChangeLeftModeTargetsTheLeftLane) {
  // From lane 0 the CLL particles aim at lane 1's centre (d = 3.5).
  PfKernel kernel(params, vehicle);
  PfCallInput in;
  in.x0 = egoAt(20, 0, 12.0);
  in.steps = 16;
  in.mode = Mode::kChangeLeft;
  in.target_lane = 1;
  in.v_target_mps = 12.0;
  const PfCallResult r = runOnFreeRoad(kernel, in, 3);
  ASSERT_TRUE(r.ok);
  const double d_end = road.toFrenet(egoBox(r.x.back(), vehicle.geometry).centre).d;
  EXPECT_NEAR(d_end, 3.5, 0.5);
}

TEST_F(PfPlannerTest, SlowOvAheadInThePreferredLaneIsOvertakenInTheOtherLane) {
  // Inner OV at 4 m/s 15 m ahead, outer lane free: staying costs (14 - 4)^2 / 1.5^2 per step in speed,
  // the outer lane (3.5 / 2)^2 in lane preference; the plan changes right.
  PfPlanner planner(params, vehicle, 4);
  const auto s = sets({ov("slow", 45 + 15, 1, 4.0)});
  const PlanResult r = planner.plan(problem(egoAt(45, 1, 8.0), s));
  EXPECT_EQ(r.status, PlanStatus::kOk);
  EXPECT_EQ(r.mode, Mode::kChangeRight);
  EXPECT_LT(finalOffset(r.trajectory), 1.5);
}

// The cost C of one step for an ego in lane 0 at v_nom, the preferred lane 1 beside it, among `ovs`: with
// no speed error and no gap term it is T_s times the preferred lane's term alone.
class PassingCostTest : public PfPlannerTest {
 protected:
  double stageAmong(const std::vector<ObstacleState>& ovs) {
    const auto s = sets(ovs);
    ObstacleFrenet of;
    of.build(road, s);
    const TrajectoryCost cost(params, params.step_s, vehicle);
    return cost.stage(egoAt(45, 0, params.nominal_speed_mps), 0, road, of, 1, params.nominal_speed_mps);
  }
};

TEST_F(PassingCostTest, PreferredLaneWeighsLessWhileASlowerLeaderIsInIt) {
  // (3.5 / 2)^2 T_s with the preferred lane free; cost_overtake_preference times that while an OV at
  // 12 m/s leads in it 30 m ahead (reach: d_min 22 m + 3 s at 14 m/s = 64 m).
  const double free = stageAmong({});
  EXPECT_NEAR(free, params.step_s * std::pow(3.5 / params.cost_sigma_preferred_lane_m, 2), 1e-3);
  EXPECT_NEAR(stageAmong({ov("slow", 75, 1, 12.0)}), params.cost_overtake_preference * free, 1e-6);
}

TEST_F(PassingCostTest, NoPassingWithoutASlowerVehicleAheadInThePreferredLaneWithinReach) {
  const double free = stageAmong({});
  EXPECT_NEAR(stageAmong({ov("as_fast", 75, 1, 13.5)}), free, 1e-6);  // not 1 m/s slower than v_nom
  EXPECT_NEAR(stageAmong({ov("far", 45 + 80, 1, 6.0)}), free, 1e-6);  // beyond d_min + 3 s of driving
  EXPECT_NEAR(stageAmong({ov("behind", 20, 1, 6.0)}), free, 1e-6);    // passed already
  // A leader braking (predicted from its estimated deceleration): C prices the stop behind it, no pass.
  ObstacleState braking = ov("braking", 75, 1, 12.0);
  braking.accel_mps2 = -3.0;
  EXPECT_NEAR(stageAmong({braking}), free, 1e-6);
  // A box across both lanes (a stop wall) leads in every lane: there is nothing to pass.
  ObstacleState wall = ov("wall", 75, 1, 0.0);
  wall.centre.y() = 0.0;
  wall.width_m = 8.0;
  wall.length_m = 1.0;
  EXPECT_NEAR(stageAmong({wall}), free, 1e-6);
}

TEST_F(PfPlannerTest, ALeaderTwoMetresPerSecondSlowerIsPassedAndFollowedWithoutThePassingWeight) {
  // In the preferred lane at 12 m/s, 30 m behind a leader at 12 m/s, the outer lane free. Following costs
  // ((14 - 12) / 1.5)^2 = 1.8 per second; the outer lane (3.5 / 2)^2 = 3.1 at full weight, which keeps the
  // ego behind, and a quarter of that while passing, which takes it out.
  const auto s = sets({ov("leader", 45 + 30, 1, 12.0)});
  PfPlanner passing(params, vehicle, 4);
  const PlanResult r = passing.plan(problem(egoAt(45, 1, 12.0), s));
  EXPECT_EQ(r.status, PlanStatus::kOk);
  EXPECT_EQ(r.mode, Mode::kChangeRight);
  EXPECT_LT(finalOffset(r.trajectory), 1.5);

  PfParams keep = params;
  keep.cost_overtake_preference = 1.0;
  PfPlanner following(keep, vehicle, 4);
  const PlanResult f = following.plan(problem(egoAt(45, 1, 12.0), s));
  EXPECT_EQ(f.status, PlanStatus::kOk);
  EXPECT_NE(f.mode, Mode::kChangeRight);
  EXPECT_GT(finalOffset(f.trajectory), 3.0);
}

// Three lanes, the middle one (1) preferred: on the bottom straight lane i runs along y = (i - 1) 3.5 and
// its offset from the reference (lane 0) is 3.5 i.
class PfPlannerThreeLanes : public PfPlannerTest {
 protected:
  PfPlannerThreeLanes() { road = test::stadiumRoad(3); }
  model::State egoIn(double x, int lane, double v) const {
    model::State s;
    s << x - vehicle.geometry.centreOffset(), (lane - 1) * 3.5, 0.0, v, 0.0;
    return s;
  }
  static ObstacleState ovIn(const std::string& id, double x, int lane, double v) {
    return {id, Vec2(x, (lane - 1) * 3.5), 0.0, v, 4.5, 1.8};
  }
};

TEST_F(PfPlannerThreeLanes, MiddleLaneBlockedWithTheRightOneSlowGoesLeft) {
  // Slow OVs (4 m/s) 15 m ahead in the middle and the right lane, the left lane free: the plan is CLL
  // and ends in lane 2 (offset 7).
  PfPlanner planner(params, vehicle, 4);
  const auto s = sets({ovIn("mid", 60, 1, 4.0), ovIn("right", 60, 0, 4.0)});
  const PlanResult r = planner.plan(problem(egoIn(45, 1, 8.0), s));
  EXPECT_EQ(r.status, PlanStatus::kOk);
  EXPECT_EQ(r.mode, Mode::kChangeLeft);
  EXPECT_NEAR(finalOffset(r.trajectory), 7.0, 1.5);
}

TEST_F(PfPlannerThreeLanes, MiddleLaneBlockedWithTheLeftOneSlowGoesRight) {
  // The mirror image: slow OVs in the middle and the left lane, the right lane free: CLR into lane 0.
  PfPlanner planner(params, vehicle, 4);
  const auto s = sets({ovIn("mid", 60, 1, 4.0), ovIn("left", 60, 2, 4.0)});
  const PlanResult r = planner.plan(problem(egoIn(45, 1, 8.0), s));
  EXPECT_EQ(r.status, PlanStatus::kOk);
  EXPECT_EQ(r.mode, Mode::kChangeRight);
  EXPECT_NEAR(finalOffset(r.trajectory), 0.0, 1.5);
}

TEST_F(PfPlannerThreeLanes, ModeModelOffersBothLaneChangesOnlyFromTheMiddle) {
  // Eq. (7) over the lanes that exist: from lane 0 no CLR, from lane 2 no CLL, from lane 1 both.
  PfPlanner planner(params, vehicle, 1);
  const int cll = static_cast<int>(Mode::kChangeLeft), clr = static_cast<int>(Mode::kChangeRight);
  const auto p0 = planner.modeProbabilities(Mode::kStayLane, 0, true, false, false, 1);
  const auto p1 = planner.modeProbabilities(Mode::kStayLane, 1, true, true, true, 1);
  const auto p2 = planner.modeProbabilities(Mode::kStayLane, 2, false, true, false, 1);
  EXPECT_GT(p0[cll], 0.0);
  EXPECT_EQ(p0[clr], 0.0);
  EXPECT_GT(p1[cll], 0.0);
  EXPECT_DOUBLE_EQ(p1[cll], p1[clr]);  // blocked in the preferred middle lane: no side favoured
  EXPECT_EQ(p2[cll], 0.0);
  EXPECT_GT(p2[clr], p2[cll]);
  // Out of the preferred lane the way back is favoured: CLL from 0, CLR from 2.
  EXPECT_GT(p0[cll], p1[cll]);
  EXPECT_GT(p2[clr], p1[clr]);
}

TEST_F(PfPlannerTest, BlockedRoadInBothLanesFallsBack) {
  // Standing OVs in both lanes 8 m ahead of an ego at 14 m/s: nothing safe can be planned; the plan is
  // the brake-in-lane fallback, finite and full length.
  PfPlanner planner(params, vehicle, 5);
  const auto s = sets({ov("a", 70, 0, 0.0), ov("b", 70, 1, 0.0)});
  const PlanResult r = planner.plan(problem(egoAt(57.5, 1, 14.0), s));
  EXPECT_EQ(r.status, PlanStatus::kFallbackBrake);
  ASSERT_FALSE(r.trajectory.empty());
  for (const auto& x : r.trajectory.x) EXPECT_TRUE(x.allFinite());
  EXPECT_LT(r.trajectory.x.back()[model::kVx], 1e-9);
}

// Eq. (5)'s test skips the separating axes for boxes whose circumscribed circles lie apart: its verdict is the
// plain separating-axis test's, also for boxes that touch at a corner or are a hair apart.
TEST_F(PfPlannerTest, ObstacleFreeIsTheSeparatingAxisTestOnEveryBox) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> along(30.0, 60.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int overlapping = 0;
  int apart = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    model::State x = egoAt(45.0, 0, 5.0);
    x[model::kPsi] = angle(rng);
    const geometry::OrientedBox ego = egoBox(x, vehicle.geometry).inflated(0.5);
    prediction::ObstacleSets s(1, 1, 0.1);
    geometry::OrientedBox& b = s.at(0, 0);
    b.heading_rad = angle(rng);
    b.half_length_m = 1.0 + 2.0 * unit(rng);
    b.half_width_m = 0.5 + unit(rng);
    if (trial % 2 == 0) {
      b.centre = geometry::Vec2(along(rng), ego.centre.y() + 20.0 * (unit(rng) - 0.5));
    } else {
      // Along a line through the ego's centre, to the first distance at which the boxes no longer overlap (by
      // bisection): touching, within rounding.
      const double dir = angle(rng);
      const geometry::Vec2 u(std::cos(dir), std::sin(dir));
      double lo = 0.0;
      double hi = 20.0;
      for (int i = 0; i < 60; ++i) {
        const double mid = 0.5 * (lo + hi);
        b.centre = ego.centre + mid * u;
        (geometry::overlaps(ego, b) ? lo : hi) = mid;
      }
      b.centre = ego.centre + (trial % 4 == 1 ? lo : hi) * u;
    }
    const bool sat = geometry::overlaps(ego, b);
    (sat ? overlapping : apart) += 1;
    ASSERT_EQ(obstacleFree(s, 0, x, vehicle.geometry, 0.5), !sat) << "trial " << trial;
    ASSERT_EQ(obstacleFreeAt(s, 0.0, x, vehicle.geometry, 0.5), !sat) << "trial " << trial;
  }
  EXPECT_GT(overlapping, 1000);
  EXPECT_GT(apart, 1000);
}

TEST_F(PfPlannerTest, AnOvNearerThanTheMarginLetsThePlanStayButNotComeNearer) {
  // The ego stands in lane 0 with its left side 0.4 m from a car standing in lane 1, less than the 0.5 m
  // margin: a plan may stay there or move away (the margin is what the start keeps, less 2 cm), where
  // before every particle, the stop mode's too, met the inflated box at once and the plan was the brake
  // fallback.
  const double d = 3.5 - 0.4 - 1.8;  // the ego's body centre, left of lane 0's centre
  model::State x = egoAt(40.0, 0, 0.0);
  x[model::kPY] += d;
  const auto s = sets({ov("beside", 41.0, 1, 0.0)});
  const double margin = startObstacleMargin(s, x, vehicle.geometry, params.margins.obstacle_m);
  EXPECT_GT(margin, 0.3);
  EXPECT_LT(margin, 0.4 - kNearMarginSlackM + 1e-6);
  EXPECT_TRUE(obstacleFree(s, 0, x, vehicle.geometry, margin));
  EXPECT_FALSE(obstacleFree(s, 0, x, vehicle.geometry, params.margins.obstacle_m));
  // Far from it, or in contact, the margin is the margin.
  EXPECT_EQ(startObstacleMargin(sets({ov("far", 80.0, 1, 0.0)}), x, vehicle.geometry, 0.5), 0.5);
  EXPECT_EQ(startObstacleMargin(sets({ov("touching", 41.0, 0, 0.0)}), x, vehicle.geometry, 0.5), 0.5);

  PfPlanner planner(params, vehicle, 5);
  planner::PlanningProblem pb = problem(x, s);
  pb.preferred_lane = 0;
  const PlanResult r = planner.plan(pb);
  EXPECT_EQ(r.status, PlanStatus::kOk);
  ASSERT_FALSE(r.trajectory.empty());
  EXPECT_TRUE(trajectoryIsSafe(r.trajectory, road, s, 0.0, vehicle, [&] {
    SafetyMargins m = params.margins;
    m.obstacle_m = margin;
    return m;
  }()));
}

TEST_F(PfPlannerTest, SameSeedSamePlan) {
  const auto s = sets({ov("slow", 70, 1, 6.0)});
  PfPlanner a(params, vehicle, 9), b(params, vehicle, 9);
  const PlanResult ra = a.plan(problem(egoAt(45, 1, 10.0), s));
  const PlanResult rb = b.plan(problem(egoAt(45, 1, 10.0), s));
  ASSERT_EQ(ra.trajectory.x.size(), rb.trajectory.x.size());
  for (std::size_t k = 0; k < ra.trajectory.x.size(); ++k) EXPECT_EQ(ra.trajectory.x[k], rb.trajectory.x[k]);
}

// Deterministic budget: the plans, their costs and the tree are the same on 1, 2 and 3 threads, cycle after
// cycle (each call's random stream comes from the seed, the cycle and the call index; a wave's trajectories
// enter the tree in call order), and different seeds give different plans.
TEST_F(PfPlannerTest, SamePlansOnAnyNumberOfThreads) {
  const auto s = sets({ov("slow", 70, 1, 6.0), ov("beside", 40, 0, 11.0)});
  std::vector<std::vector<PlanResult>> runs;
  PfParams waves = params;
  waves.calls_per_wave = 4;  // 12 calls: 3 waves of 4
  for (int threads : {1, 2, 3}) {
    PfPlanner planner(waves, vehicle, 9);
    planner.setThreads(threads);
    ASSERT_EQ(planner.threads(), threads);
    std::vector<PlanResult> cycles;
    for (int cycle = 0; cycle < 4; ++cycle) {
      PlanningProblem p = problem(egoAt(45 + 6.0 * cycle, 1, 10.0), s);
      p.t0_s = 0.6 * cycle;
      cycles.push_back(planner.plan(p));
    }
    runs.push_back(std::move(cycles));
  }
  for (std::size_t t = 1; t < runs.size(); ++t) {
    for (std::size_t c = 0; c < runs[0].size(); ++c) {
      const PlanResult& a = runs[0][c];
      const PlanResult& b = runs[t][c];
      EXPECT_EQ(a.diag.calls, b.diag.calls) << t << " " << c;
      EXPECT_EQ(a.diag.calls_added, b.diag.calls_added) << t << " " << c;
      EXPECT_EQ(a.diag.tree_nodes, b.diag.tree_nodes) << t << " " << c;
      EXPECT_EQ(a.trajectory.cost, b.trajectory.cost) << t << " " << c;
      ASSERT_EQ(a.trajectory.x.size(), b.trajectory.x.size());
      for (std::size_t k = 0; k < a.trajectory.x.size(); ++k) EXPECT_EQ(a.trajectory.x[k], b.trajectory.x[k]);
    }
  }
  PfPlanner other(waves, vehicle, 10);
  const PlanResult r = other.plan(problem(egoAt(45, 1, 10.0), s));
  EXPECT_NE(r.trajectory.cost, runs[0][0].trajectory.cost);
}

// The anytime curve: one point per call, the best cost never rising, and the last point the plan's cost.
TEST_F(PfPlannerTest, ProgressHasOnePointPerCallEndingAtThePlansCost) {
  const auto s = sets({ov("slow", 70, 1, 6.0)});
  PfPlanner planner(params, vehicle, 3);
  const PlanResult r = planner.plan(problem(egoAt(45, 1, 10.0), s));
  ASSERT_EQ(r.status, PlanStatus::kOk);
  ASSERT_EQ(static_cast<int>(r.diag.progress.size()), r.diag.calls);
  for (std::size_t j = 1; j < r.diag.progress.size(); ++j) {
    EXPECT_LE(r.diag.progress[j].best_cost, r.diag.progress[j - 1].best_cost) << j;
    EXPECT_GE(r.diag.progress[j].elapsed_ms, r.diag.progress[j - 1].elapsed_ms) << j;
  }
  EXPECT_EQ(r.diag.progress.back().best_cost, r.trajectory.cost);
}

TEST(Tree, RerootDeletesExactlyTheNonDescendants) {
  //        0
  //      /   \
  //     1     2
  //    / \     \
  //   3   4     5
  //   |
  //   6
  Tree t;
  TreeNode n;
  n.t_s = 0;
  t.reset(n);
  auto add = [&](int parent, double time) {
    TreeNode c;
    c.parent = parent;
    c.t_s = time;
    return t.add(c);
  };
  const int n1 = add(0, 1), n2 = add(0, 2);
  const int n3 = add(n1, 3), n4 = add(n1, 4);
  add(n2, 5);
  add(n3, 6);
  EXPECT_EQ(t.reroot(n1), 3);  // 0, 2 and 5 go
  ASSERT_EQ(t.size(), 4);
  EXPECT_EQ(t.node(0).t_s, 1);
  EXPECT_EQ(t.node(0).parent, -1);
  std::vector<double> times;
  for (int i = 1; i < t.size(); ++i) times.push_back(t.node(i).t_s);
  EXPECT_EQ(times, (std::vector<double>{3, 4, 6}));
  // 6 still hangs below 3.
  EXPECT_EQ(t.node(t.node(3).parent).t_s, 3);
  (void)n4;
}

}  // namespace
}  // namespace pfdrive::planner

namespace pfdrive::planner {
namespace {

TEST(PfPresets, PaperPresetHasTableOneValues) {
  // Table I: N = 100, Delta-t = 0.6 s, delta-t = 0.1 s, T_s = 0.3 s, T_f = 5 s (T = 16.7 steps).
  const PfParams p = paperPreset();
  EXPECT_EQ(p.particles, 100);
  EXPECT_DOUBLE_EQ(p.exec_s, 0.6);
  EXPECT_DOUBLE_EQ(p.compute_s, 0.1);
  EXPECT_DOUBLE_EQ(p.step_s, 0.3);
  EXPECT_DOUBLE_EQ(p.horizon_s, 5.0);
  EXPECT_DOUBLE_EQ(p.budget.wall_s, 0.1);
}

TEST(PfPresets, FullScaleIsThePaperScaledByEighteen) {
  // Lengths x18, times kept, so speeds and accelerations x18 and angles stay.
  const PfParams paper = paperPreset();
  const PfParams full = fullScalePreset();
  EXPECT_NEAR(full.nominal_speed_mps, 18.0 * paper.nominal_speed_mps, 1e-12);
  EXPECT_NEAR(full.safety_distance_m, 18.0 * paper.safety_distance_m, 1e-12);
  EXPECT_NEAR(full.sigma_accel_mps2, 18.0 * paper.sigma_accel_mps2, 1e-12);
  EXPECT_DOUBLE_EQ(full.sigma_steer_rate_rad_s, paper.sigma_steer_rate_rad_s);
  EXPECT_DOUBLE_EQ(full.step_s, paper.step_s);
  EXPECT_DOUBLE_EQ(full.safety_headway_s, paper.safety_headway_s);
}

}  // namespace
}  // namespace pfdrive::planner
