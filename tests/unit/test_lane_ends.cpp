// Lanes that end (planner/common/safety.hpp): eq. (16)'s lane-end check (stopsBeforeLaneEnds), by which each
// corner of the body in a lane that ends ahead must stop room_m short of the end or leave the lane sideways in
// time, and the brake fallback's choice of lane. On lane drops of hand-made geometry.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "planner/common/safety.hpp"
#include "planner/planner.hpp"
#include "prediction/prediction.hpp"
#include "road/road.hpp"
#include "stadium.hpp"

namespace pfdrive::planner {
namespace {

using road::EdgeShape;
using road::LaneShape;
using road::Vec2;

// Two lanes (reference lane 0 at y = 0, lane 1 at y = 3.5, their boundary at d = 1.75) for 300 m, then lane 0
// alone.
road::Road laneDrop() {
  const EdgeShape two{
      "two", 300.0, {LaneShape{3.5, {Vec2(0, 0), Vec2(300, 0)}}, LaneShape{3.5, {Vec2(0, 3.5), Vec2(300, 3.5)}}}};
  const EdgeShape one{"one", 300.0, {LaneShape{3.5, {Vec2(300, 0), Vec2(600, 0)}}}};
  return road::Road({two, one}, false);
}

// A car of 4.8 x 1.8 m at 5 m/s with its body centre at (s, d), heading `angle_rad` off the road.
BodyFrenet body(double s, double d, double angle_rad) {
  BodyFrenet b;
  b.s_m = s;
  b.d_m = d;
  b.half_length_m = 2.4;
  b.half_width_m = 0.9;
  b.speed_mps = 5.0;
  b.cos_rel = std::cos(angle_rad);
  b.sin_rel = std::sin(angle_rad);
  return b;
}

constexpr double kDecel = 1.8;  // half the braking limit: 5 m/s stops in 6.9 m
constexpr double kRoom = 0.5;

TEST(LaneEnds, ACornerItsHeadingTakesIntoTheNextLaneBeforeTheEndIsOutInTime) {
  const road::Road road = laneDrop();
  ASSERT_FALSE(road.uniform());
  // Pulling right at 11.5 deg, 4 m before the end: only the rear-left corner is still in lane 1, 0.61 m deep
  // with 6.2 m of lane left (less than the 7.4 m it needs to stop). On its heading it is out in 3 m.
  EXPECT_TRUE(stopsBeforeLaneEnds(road, body(296.0, 1.0, -0.2), kDecel, kRoom));
  // Straight on, the same depth: no way out but stopping, and there is no room for it.
  EXPECT_FALSE(stopsBeforeLaneEnds(road, body(296.0, 1.3, 0.0), kDecel, kRoom));
  // Turning away from the next lane (left, where there is none): held.
  EXPECT_FALSE(stopsBeforeLaneEnds(road, body(296.0, 1.0, 0.2), kDecel, kRoom));
  // Deeper in the lane at the same angle (the corner 1.9 m deep): out in 9.4 m, after the end.
  EXPECT_FALSE(stopsBeforeLaneEnds(road, body(296.0, 2.3, -0.2), kDecel, kRoom));
  // Far enough back, it can stop in the lane.
  EXPECT_TRUE(stopsBeforeLaneEnds(road, body(280.0, 3.5, 0.0), kDecel, kRoom));
}

TEST(LaneEnds, ABodyPullingOutOverTheEndOfAnAccelerationLaneIsHeldToTheRoadPartByPart) {
  // Two main lanes (y = 0, 3.5; the road's right edge at d = -1.75), with an acceleration lane on their right
  // (y = -3.5) from s = 300 to 500. A car standing at 14 deg to the road, its centre 0.5 m before the end: its
  // rear-right corner is over the acceleration lane, its front over the two lanes beyond the end.
  using test::straightEdge;
  const road::Road road({straightEdge("main", 0, 300, {0, 3.5}), straightEdge("merge", 300, 500, {-3.5, 0, 3.5}),
                         straightEdge("after", 500, 800, {0, 3.5})},
                        false);
  constexpr double kMargin = 0.2;
  constexpr double kLatAccel = 2.0;
  const double angle = 14.0 * M_PI / 180.0;
  BodyFrenet b = body(499.5, -0.6, angle);
  b.speed_mps = 0.0;
  // Its side crosses s = 500 at d = -1.40, inside the edge less the margin (-1.55); its rear corner, at
  // d = -2.05, is 3.2 m inside the acceleration lane's edge.
  EXPECT_LT(stopBandViolation(road, b, kLatAccel, kMargin), 0.0);
  // Against the narrowest strip under its length the rear corner would be 0.5 m beyond the edge.
  double lo = 0.0;
  double hi = 0.0;
  bodyStopBand(b.s_m, b.d_m, b.cos_rel, b.sin_rel, 0.0, 0.0, b.half_length_m, b.half_width_m, road.curvatureGrid(),
               kLatAccel, &lo, &hi);
  EXPECT_NEAR(bandViolation(lo, hi, road.pavedOver(499.5 - 2.4, 499.5 + 2.4), kMargin), 0.504, 1e-3);
  // 0.4 m further right the part beyond the end is over the edge (its side crosses s = 500 at d = -1.80).
  EXPECT_NEAR(stopBandViolation(road, body(499.5, -1.0, angle), kLatAccel, kMargin), 0.253, 1e-3);
  // The same on the left: a car pulling right out of the dropped left lane, mirrored.
  const road::Road drop = laneDrop();
  BodyFrenet m = body(299.5, 0.6, -angle);
  m.speed_mps = 0.0;
  EXPECT_LT(stopBandViolation(drop, m, kLatAccel, kMargin), 0.0);
  m.d_m = 1.0;
  EXPECT_NEAR(stopBandViolation(drop, m, kLatAccel, kMargin), 0.253, 1e-3);
}

TEST(LaneEnds, TheBrakeFallbackTakesALaneThatRunsOnBeforeOneThatEnds) {
  // Three lanes (y = -3.5, 0, 3.5) for 200 m, then the two left ones: the right lane ends. The ego at 12 m/s in
  // the middle lane with a car standing 20 m ahead of it there cannot stop in its lane; braking into either
  // neighbour is safe. It takes the left one, which runs on, not the right one (the first by number), which
  // ends 110 m ahead.
  const EdgeShape three{"three",
                        200.0,
                        {LaneShape{3.5, {Vec2(0, -3.5), Vec2(200, -3.5)}}, LaneShape{3.5, {Vec2(0, 0), Vec2(200, 0)}},
                         LaneShape{3.5, {Vec2(0, 3.5), Vec2(200, 3.5)}}}};
  const EdgeShape two{
      "two", 300.0, {LaneShape{3.5, {Vec2(200, 0), Vec2(500, 0)}}, LaneShape{3.5, {Vec2(200, 3.5), Vec2(500, 3.5)}}}};
  const road::Road road({three, two}, false);
  const model::VehicleParams p;
  model::State x;
  x << 90.0 - p.geometry.centreOffset(), 0.0, 0.0, 12.0, 0.0;
  const prediction::ObstacleSets sets =
      prediction::predict(road, {prediction::ObstacleState{"standing", Vec2(110.0, 0.0), 0.0, 0.0, 4.5, 1.8}}, 0.3, 18);
  PlanningProblem problem;
  problem.start = x;
  problem.road = &road;
  problem.obstacles = &sets;
  const SafetyMargins margins;
  const PlanResult r = fallbackPlan(Trajectory{}, problem, p, margins, 0.3, 17);
  ASSERT_EQ(r.status, PlanStatus::kFallbackBrake);
  ASSERT_TRUE(trajectoryIsSafe(r.trajectory, road, sets, 0.0, p, margins));
  const road::FrenetPoint end = road.toFrenet(egoBox(r.trajectory.x.back(), p.geometry).centre);
  EXPECT_EQ(road.nearestLane(end.s, end.d), 2);
}

TEST(LaneEnds, ThePreviousPlanIsNotKeptWhereItEndsTooFastToStopBeforeItsLaneEnds) {
  // The previous plan, replayed from the new start, runs straight on in lane 1, which ends at s = 300, and ends
  // with the front 2 m before the end. At 5 m/s the car cannot stop in 2 m (3.5 m at the braking limit), so
  // once the plan runs out it would leave the road: the fallback brakes now instead. At 2 m/s (0.6 m) the plan
  // is kept.
  const road::Road road = laneDrop();
  const model::VehicleParams p;
  const prediction::ObstacleSets sets = prediction::predict(road, {}, 0.3, 18);
  const SafetyMargins margins;
  for (const double v : {5.0, 2.0}) {
    constexpr int kSteps = 12;
    constexpr double kDt = 0.1;
    Trajectory committed;
    committed.t0_s = 0.0;
    committed.dt_s = kDt;
    model::State x;
    x << 298.0 - 0.5 * p.geometry.length_m - p.geometry.centreOffset() - v * kSteps * kDt, 3.5, 0.0, v, 0.0;
    committed.x.push_back(x);
    for (int k = 0; k < kSteps; ++k) {
      committed.u.push_back(model::Input::Zero());
      committed.x.push_back(model::step(committed.x.back(), committed.u.back(), kDt, p));
    }
    ASSERT_TRUE(trajectoryIsSafe(committed, road, sets, 0.0, p, margins));
    PlanningProblem problem;
    problem.start = x;
    problem.road = &road;
    problem.obstacles = &sets;
    const PlanResult r = fallbackPlan(committed, problem, p, margins, kDt, 17);
    EXPECT_EQ(r.status, v > 3.0 ? PlanStatus::kFallbackBrake : PlanStatus::kKeptCommitted) << "v = " << v;
    EXPECT_EQ(staysClearOfLaneEnds(committed, road, p, margins.road_m), v < 3.0) << "v = " << v;
  }
}

}  // namespace
}  // namespace pfdrive::planner
