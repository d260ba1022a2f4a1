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

}  // namespace
}  // namespace pfdrive::planner
