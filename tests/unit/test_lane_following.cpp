// The shared lane following: the lane steering law and the nearest leader in a strip, on the synthetic
// stadium of stadium.hpp (2 lanes of 3.5 m; lane 0, the reference, at radius 61.75 m on the arcs, lane 1
// at 58.25 m).
#include "planner/lane_following.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "stadium.hpp"

namespace pfdrive::planner {
namespace {

constexpr double kWheelbase = 2.7;

// A state with heading psi and steering delta (the position is not used: the body's Frenet point is given).
model::State headingAndSteer(double psi, double delta) {
  model::State x = model::State::Zero();
  x[model::kPsi] = psi;
  x[model::kDelta] = delta;
  return x;
}

TEST(LaneSteering, OnTheLaneCentreItSteersTheLanesCurvature) {
  const road::Road road = test::stadiumRoad();
  // East apex (angle 0 of the circle centred (200, 60)), body centre on each lane's centre moving north
  // along it: no offset, no course error, so delta = atan(L kappa_lane): atan(2.7 / 61.75) = 2.504 deg on
  // lane 0 and atan(2.7 / 58.25) = 2.654 deg on lane 1 (the chords make kappa 0.03 % smaller: 1e-4 rad).
  // Steering that, the car's heading is beta = atan(c tan(delta) / L) = atan(1.35 / r) to the right of the
  // body centre's course (the rear axle runs on the circle of radius sqrt(r^2 - c^2)).
  const model::VehicleGeometry g;
  for (int lane : {0, 1}) {
    const double r = 61.75 - 3.5 * lane;
    const double delta = std::atan(kWheelbase / std::sqrt(r * r - 1.35 * 1.35));
    const double beta = std::atan(1.35 * std::tan(delta) / kWheelbase);
    const road::FrenetPoint f = road.toFrenet(geometry::Vec2(200.0 + r, 60.0));
    EXPECT_NEAR(laneSteeringTarget(road, f, headingAndSteer(M_PI / 2 - beta, delta), lane, 20.0, g),
                std::atan(kWheelbase / r), 1e-4)
        << "lane " << lane;
    // Heading along the lane instead, the car sees a course error of +beta and steers less.
    EXPECT_LT(laneSteeringTarget(road, f, headingAndSteer(M_PI / 2, delta), lane, 20.0, g),
              std::atan(kWheelbase / r) - 1e-3);
  }
}

TEST(LaneSteering, PurePursuitOnAStraight) {
  const road::Road road = test::stadiumRoad();
  // Bottom straight (y = -1.75 is lane 0's centre), 1 m right of lane 1's centre (y = 1.75), heading east:
  // alpha = atan2(1, 10) = 0.09967 rad; delta = atan(2 L sin(alpha) / L_d) = atan(5.4 * 0.09950 / 10) =
  // 0.05368 rad. Turned 0.09967 rad to the left (aiming at the look-ahead point) it steers straight. To
  // 1e-5 rad: lane 1's offset is the mean d of its points, 3.5 m within a millimetre.
  const model::VehicleGeometry g;
  const road::FrenetPoint f = road.toFrenet(geometry::Vec2(100.0, 0.75));
  EXPECT_NEAR(laneSteeringTarget(road, f, headingAndSteer(0.0, 0.0), 1, 10.0, g),
              std::atan(5.4 * std::sin(std::atan2(1.0, 10.0)) / 10.0), 1e-5);
  EXPECT_NEAR(laneSteeringTarget(road, f, headingAndSteer(std::atan2(1.0, 10.0), 0.0), 1, 10.0, g), 0.0, 1e-5);
}

TEST(LaneLeader, NearestAheadWhoseBoxReachesIntoTheStrip) {
  const road::Road road = test::stadiumRoad();
  auto ov = [](double x, double y, double v) {
    prediction::ObstacleState o;
    o.centre = geometry::Vec2(x, y);
    o.speed_mps = v;
    return o;
  };
  // Ego body centre at s = 100 on lane 1 (y = 1.75); lane 1's strip is d in [1.75, 5.25].
  const double s = 100.0;
  const std::vector<prediction::ObstacleState> ovs = {
      ov(130.0, 1.75, 5.0),   // in lane 1, 30 m ahead: gap 30 - 2.25 - 2.25 = 25.5 m
      ov(120.0, -1.75, 6.0),  // lane 0: its box (d in [-0.9, 0.9]) stays out of lane 1's strip
      ov(90.0, 1.75, 7.0),    // behind
      ov(150.0, 1.75, 8.0)};  // further ahead in lane 1
  const Leader l = nearestLeader(road, s, 2.25, laneStrip(road, 1), ovs);
  EXPECT_EQ(l.index, 0);
  EXPECT_NEAR(l.gap_m, 25.5, 1e-9);
  EXPECT_EQ(l.speed_mps, 5.0);
  // The strip widened to the ego's own offset (d = 1.0, between the lanes: [-0.75, 5.25]) sees the
  // lane-0 OV, whose box reaches up to d = 0.9: 20 - 4.5 = 15.5 m.
  const Leader l2 = nearestLeader(road, s, 2.25, laneStrip(road, 1, 1.0), ovs);
  EXPECT_EQ(l2.index, 1);
  EXPECT_NEAR(l2.gap_m, 15.5, 1e-9);
  // No one ahead in the strip.
  EXPECT_EQ(nearestLeader(road, 160.0, 2.25, laneStrip(road, 1), ovs).index, -1);
}

}  // namespace
}  // namespace pfdrive::planner
