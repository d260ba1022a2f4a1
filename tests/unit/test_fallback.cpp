// The brake fallback on the curves of the synthetic stadium of stadium.hpp (centre-line radius 60 m, lanes
// of 3.5 m: lane 0 at radius 61.75 m, lane 1 at 58.25 m on the arcs).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "planner/common/safety.hpp"
#include "stadium.hpp"

namespace pfdrive::planner {
namespace {

// A car following the centre of `lane` on the east curve (centre (200, 60)) at speed v: its body centre on
// the lane's circle at angle_deg, its rear axle on the circle of radius sqrt(r^2 - c^2) (c = 1.35 m, the
// body centre's distance ahead of it), heading along that one, steering its curvature.
model::State onEastCurve(int lane, double angle_deg, double v, const model::VehicleParams& p) {
  const double r = 61.75 - 3.5 * lane;
  const double c = p.geometry.centreOffset();
  const double r_rear = std::sqrt(r * r - c * c);
  const double a = angle_deg * M_PI / 180.0 - std::atan(c / r_rear);  // the rear axle's angle
  model::State x;
  x << 200.0 + r_rear * std::cos(a), 60.0 + r_rear * std::sin(a), a + M_PI / 2, v,
      std::atan(p.geometry.wheelbase_m / r_rear);
  return x;
}

TEST(BrakeFallback, StaysInItsLaneOnTheCurve) {
  // From 14 m/s on either lane at the start of the east curve, braking to standstill (3.6 m/s^2, 4 s)
  // at T_s = 0.3 s: the fallback steers the lane's own curvature and measures its course at the body
  // centre, so the body centre stays within 8 cm of the lane centre (5.5 cm measured: the steering is set
  // once per 0.3 s step while the speed and so the slip angle change) and every corner keeps the 0.25 m
  // margin from the road edges. (With the heading instead of the course it settled c kappa L_d = 0.25 m
  // inside the lane.)
  const road::Road road = test::stadiumRoad();
  const model::VehicleParams p;
  for (int lane : {0, 1}) {
    const model::State start = onEastCurve(lane, -80.0, 14.0, p);
    const Trajectory t = brakeInLane(road, start, 0.0, 0.3, 17, p);
    ASSERT_EQ(t.x.size(), 18u);
    EXPECT_NEAR(t.x.back()[model::kVx], 0.0, 1e-9);
    double worst_d = 0.0;
    for (const model::State& x : t.x) {
      const road::FrenetPoint f = road.toFrenet(egoBox(x, p.geometry).centre);
      worst_d = std::max(worst_d, std::abs(f.d - road.laneOffset(f.s, lane)));
      EXPECT_LE(roadViolation(road, x, p.geometry, 0.25), 0.0) << "lane " << lane;
    }
    EXPECT_LT(worst_d, 0.08) << "lane " << lane;
  }
}

TEST(BodyReach, IsTheCornersExtentOnAStraightRoadAndBowsOutOnACurve) {
  const double hl = 2.25;
  const double hw = 0.9;
  const double c = std::cos(0.2);
  const double sn = std::sin(0.2);
  double right = 0.0;
  double left = 0.0;
  bodyReach(hl, hw, c, sn, 0.0, 0.0, &right, &left);
  EXPECT_EQ(right, acrossRoadExtent(hl, hw, c, sn));
  EXPECT_EQ(left, acrossRoadExtent(hl, hw, c, sn));
  // Along a left curve of radius 10 m: both ends stand out 0.25 m to the right, the middle sits 0.25 m inside
  // the curve on the left.
  bodyReach(hl, hw, 1.0, 0.0, 0.1, 0.1, &right, &left);
  EXPECT_NEAR(right, hw + 0.253125, 1e-12);
  EXPECT_NEAR(left, hw - 0.253125, 1e-12);
  // Leaving a right turn (curving behind the centre only): the rear stands out to the left, the front does not.
  bodyReach(hl, hw, 1.0, 0.0, 0.0, -0.2, &right, &left);
  EXPECT_NEAR(left, hw + 0.50625, 1e-12);
  EXPECT_NEAR(right, hw, 1e-12);
}

TEST(BodyReach, TheBandOfEq16IsNeverLooserThanTheCornersOnACurve) {
  // Standing cars along a left curve of radius 30 m (two lanes of 3.5 m, a point every half degree), every 1 cm
  // across the road: wherever the band test of lateralMotionRecoverable lets a body stand, its four corners keep
  // the margin too (onRoad). A straight body on the curve stands out at its ends on the outside by
  // kappa l^2 / 2, 8 cm here, which the band must count.
  const double radius = 30.0;
  std::vector<road::Vec2> right_lane;
  std::vector<road::Vec2> left_lane;
  for (double deg = -90.0; deg <= 0.0 + 1e-9; deg += 0.5) {
    const double a = deg * M_PI / 180.0;
    right_lane.emplace_back((radius + 1.75) * std::cos(a), radius + (radius + 1.75) * std::sin(a));
    left_lane.emplace_back((radius - 1.75) * std::cos(a), radius + (radius - 1.75) * std::sin(a));
  }
  const road::Road road(
      {road::EdgeShape{
          "arc", 0.5 * M_PI * radius, {road::LaneShape{3.5, right_lane}, road::LaneShape{3.5, left_lane}}}},
      false);
  const model::VehicleParams p;
  const double c = p.geometry.centreOffset();
  int standing = 0;
  for (double angle_deg = -70.0; angle_deg <= -20.0; angle_deg += 12.5) {
    for (double r = radius - 4.0; r <= radius + 4.0; r += 0.01) {
      const double r_rear = std::sqrt(r * r - c * c);
      const double a = angle_deg * M_PI / 180.0 - std::atan(c / r_rear);
      model::State x;
      x << r_rear * std::cos(a), radius + r_rear * std::sin(a), a + M_PI / 2, 0.0, 0.0;
      if (!lateralMotionRecoverable(road, bodyFrenet(road, x, p.geometry), 1.0, 0.25)) continue;
      ++standing;
      EXPECT_LE(roadViolation(road, x, p.geometry, 0.25), 1e-9) << "radius " << r << ", angle " << angle_deg;
    }
  }
  EXPECT_GT(standing, 5 * 400);  // some 4.6 m of the 7 m across lets a 1.8 m car stand 0.25 m inside
}

}  // namespace
}  // namespace pfdrive::planner
