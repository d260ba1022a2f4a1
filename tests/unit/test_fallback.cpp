// The brake fallback on the curves of the synthetic stadium of stadium.hpp (centre-line radius 60 m, lanes
// of 3.5 m: lane 0 at radius 61.75 m, lane 1 at 58.25 m on the arcs).
#include <cmath>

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

}  // namespace
}  // namespace pfdrive::planner
