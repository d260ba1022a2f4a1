// Prediction of the OVs: constant speed along the road, first-order lane keeping, boxes over time.
#include "prediction/prediction.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "stadium.hpp"

namespace pfdrive::prediction {
namespace {

using geometry::Vec2;
constexpr double kDeg = M_PI / 180.0;
// Chord sag of lane 0's 5-degree arc polygon, r (1 - cos 2.5 deg): the discretisation error of a radius.
const double kSag = 61.75 * (1.0 - std::cos(2.5 * kDeg));

ObstacleState ov(const char* id, Vec2 centre, double heading, double speed) {
  ObstacleState o;
  o.id = id;
  o.centre = centre;
  o.heading_rad = heading;
  o.speed_mps = speed;
  return o;  // 4.5 m x 1.8 m
}

class Predict : public ::testing::Test {
 protected:
  road::Road road = test::stadiumRoad();  // lane 0 at y = -1.75 on the bottom straight, lane 1 at +1.75
};

TEST(ObstacleSets, SizedOnceAndIndexedByStepThenObstacle) {
  ObstacleSets sets(5, 3, 0.2);
  EXPECT_EQ(sets.steps(), 5);
  EXPECT_EQ(sets.count(), 3);
  EXPECT_DOUBLE_EQ(sets.dt(), 0.2);
  sets.at(4, 2).half_width_m = 7.0;
  sets.speedAt(4, 2) = 3.0;
  EXPECT_EQ(sets.at(4, 2).half_width_m, 7.0);
  EXPECT_EQ(sets.at(4, 1).half_width_m, 0.0);
  EXPECT_EQ(sets.speedAt(4, 2), 3.0);
  EXPECT_EQ(ObstacleSets().steps(), 0);
}

TEST_F(Predict, StraightDrivingOvMovesAheadWithTheSameHeadingAndSize) {
  // 10 m/s on lane 0's centre of the bottom straight: after 2 s (k = 4 at dt = 0.5) it is 20 m ahead,
  // (50, -1.75) -> (70, -1.75), heading 0, box 4.5 x 1.8 (half 2.25 x 0.9), speed 10.
  const ObstacleSets sets = predict(road, {ov("a", Vec2(50, -1.75), 0.0, 10.0)}, 0.5, 5);
  ASSERT_EQ(sets.steps(), 5);
  ASSERT_EQ(sets.count(), 1);
  for (int k = 0; k < 5; ++k) {
    // x = 50 + 10 * 0.5 k
    EXPECT_NEAR(sets.at(k, 0).centre.x(), 50.0 + 5.0 * k, 1e-9) << "k = " << k;
    EXPECT_NEAR(sets.at(k, 0).centre.y(), -1.75, 1e-9);
    EXPECT_NEAR(sets.at(k, 0).heading_rad, 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(sets.at(k, 0).half_length_m, 2.25);
    EXPECT_DOUBLE_EQ(sets.at(k, 0).half_width_m, 0.9);
    EXPECT_DOUBLE_EQ(sets.speedAt(k, 0), 10.0);
  }
  EXPECT_NEAR(sets.at(4, 0).centre.x(), 70.0, 1e-9);
}

TEST_F(Predict, StepZeroIsTheGivenState) {
  // k = 0 is the measurement itself, heading included (here 3 deg off the road's)
  const ObstacleSets sets = predict(road, {ov("a", Vec2(50, -1.2), 3.0 * kDeg, 8.0)}, 0.1, 3);
  EXPECT_EQ(sets.at(0, 0).centre, Vec2(50, -1.2));
  EXPECT_DOUBLE_EQ(sets.at(0, 0).heading_rad, 3.0 * kDeg);
}

TEST_F(Predict, OffsetOvConvergesToItsLaneCentre) {
  // At (50, -0.75) the OV is d0 = 1 m left of lane 0's centre (nearest lane: 0, |1 - 0| < |1 - 3.5|).
  // tau = 1 s: d(t) = 0 + (1 - 0) exp(-t), so after t = 1 s (k = 10 at dt = 0.1) d = exp(-1) = 0.3679 m,
  // y = -1.75 + 0.3679, and x = 50 + 10 * 1 = 60.
  // Its heading is the road's (0) plus the drift angle atan2(d'(1), 10) with d'(1) = -exp(-1) / tau:
  // atan2(-0.3679, 10) = -0.03677 rad.
  const ObstacleSets sets = predict(road, {ov("a", Vec2(50, -0.75), 0.0, 10.0)}, 0.1, 11);
  EXPECT_NEAR(sets.at(10, 0).centre.y(), -1.75 + std::exp(-1.0), 1e-9);
  EXPECT_NEAR(sets.at(10, 0).centre.x(), 60.0, 1e-9);
  EXPECT_NEAR(sets.at(10, 0).heading_rad, std::atan2(-std::exp(-1.0), 10.0), 1e-12);
  // monotone approach, never overshooting
  for (int k = 1; k < 11; ++k) {
    EXPECT_LT(sets.at(k, 0).centre.y(), sets.at(k - 1, 0).centre.y());
    EXPECT_GT(sets.at(k, 0).centre.y(), -1.75);
  }
}

TEST_F(Predict, OvNearerTheLeftLaneConvergesToIt) {
  // d0 = 2.5 m (y = 0.75) is nearer lane 1 (3.5) than lane 0 (0): d(t) = 3.5 - exp(-t / 0.5) with tau =
  // 0.5 s; at t = 1 s: 3.5 - exp(-2) = 3.3647, y = -1.75 + 3.3647 (lane 1's offset is 3.5 to 1e-3, see
  // test_road's LanesAndEdges).
  PredictionParams params;
  params.lateral_time_constant_s = 0.5;
  const ObstacleSets sets = predict(road, {ov("a", Vec2(20, 0.75), 0.0, 5.0)}, 0.25, 5, params);
  EXPECT_NEAR(sets.at(4, 0).centre.y(), -1.75 + 3.5 - std::exp(-2.0), 1e-3);
  EXPECT_NEAR(sets.at(4, 0).centre.x(), 25.0, 1e-9);
}

TEST_F(Predict, OvOnTheCurveFollowsTheCurve) {
  // Lane 1 (radius 58.25 round (200, 60)) at -57.5 deg, mid-chord of the reference, 10 m/s for 4 s.
  // Its predicted centre stays on lane 1's circle (within the 0.06 m chord sag) and its heading is the
  // circle's tangent, angle + 90 deg (the lateral drift from d0 ~ 3.45 to 3.5 adds < 0.006 rad).
  const Vec2 c(200, 60);
  const double a0 = -57.5 * kDeg;
  const Vec2 start = c + 58.25 * Vec2(std::cos(a0), std::sin(a0));
  const ObstacleSets sets = predict(road, {ov("a", start, a0 + M_PI / 2, 10.0)}, 0.1, 41);
  for (int k = 0; k < 41; ++k) {
    const Vec2 r = sets.at(k, 0).centre - c;
    const double angle = std::atan2(r.y(), r.x());
    EXPECT_NEAR(r.norm(), 58.25, kSag) << "k = " << k;
    EXPECT_NEAR(geometry::wrapAngle(sets.at(k, 0).heading_rad - (angle + M_PI / 2)), 0.0, 0.01) << "k = " << k;
  }
  // The OV keeps its own speed along its lane: 40 m of arc at radius 58.25 is 40 / 58.25 rad = 39.34 deg
  // further round (the 5-degree chords make the polygon's arcs shorter by sin(2.5)/2.5deg; 0.1 deg slack).
  const Vec2 r = sets.at(40, 0).centre - c;
  EXPECT_NEAR(std::atan2(r.y(), r.x()), a0 + 40.0 / 58.25, 2e-3);
}

TEST_F(Predict, AnOvOnAJunctionLinkOfItsOwnKeepsItsHeadingThoughItIsOnOurRoad) {
  // The same start on the curve, but on a link that is not our road's (a car going straight on through a
  // junction where our road turns): it goes on along its heading at its speed, not round our curve.
  const Vec2 c(200, 60);
  const double a0 = -57.5 * kDeg;
  const Vec2 start = c + 58.25 * Vec2(std::cos(a0), std::sin(a0));
  ObstacleState o = ov("straight_on", start, a0 + M_PI / 2, 10.0);
  o.on_other_link = true;
  const ObstacleSets sets = predict(road, {o}, 0.1, 41);
  const Vec2 heading(std::cos(o.heading_rad), std::sin(o.heading_rad));
  EXPECT_NEAR((sets.at(40, 0).centre - (start + 40.0 * heading)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(sets.at(40, 0).heading_rad, o.heading_rad, 1e-12);
}

TEST_F(Predict, TimeOffsetShiftsEveryStep) {
  // Observed at 10 m/s on the bottom straight; with an offset of 0.1 s, step k is at t = 0.1 + 0.5 k:
  // k = 0 is 1 m ahead, k = 2 is 11 m ahead.
  const ObstacleSets sets = predict(road, {ov("a", Vec2(50, -1.75), 0.0, 10.0)}, 0.5, 3, {}, 0.1);
  EXPECT_NEAR(sets.at(0, 0).centre.x(), 51.0, 1e-9);
  EXPECT_NEAR(sets.at(2, 0).centre.x(), 61.0, 1e-9);
}

TEST_F(Predict, BoxesGrowWithLookAhead) {
  // growth 0.5 m/s: at t = 2 s each half extent is 1 m larger: 2.25 + 1, 0.9 + 1
  PredictionParams params;
  params.growth_mps = 0.5;
  const ObstacleSets sets = predict(road, {ov("a", Vec2(50, -1.75), 0.0, 10.0)}, 0.5, 5, params);
  EXPECT_DOUBLE_EQ(sets.at(0, 0).half_length_m, 2.25);
  EXPECT_DOUBLE_EQ(sets.at(4, 0).half_length_m, 3.25);
  EXPECT_DOUBLE_EQ(sets.at(4, 0).half_width_m, 1.9);
}

TEST_F(Predict, SeveralObstaclesAndTheClosingPoint) {
  // Two OVs: one stopped in lane 1, one at 15 m/s just before the closing point s = 0 (end of the west
  // curve, (0, -1.75)); after 1 s the second is on the bottom straight, about 15 - 0.5 = 14.5 m past it
  // (it starts ~0.5 m before s = 0, on the circle, d0 = 2 cm outside the last chord; after 1 s that
  // offset is d0 exp(-1)).
  const double a = 270.0 * kDeg - 0.5 / 61.75;  // ~0.5 m of arc before (0, -1.75)
  const Vec2 before(61.75 * std::cos(a), 60.0 + 61.75 * std::sin(a));
  const ObstacleSets sets =
      predict(road, {ov("stopped", Vec2(120, 1.75), 0.0, 0.0), ov("fast", before, a + M_PI / 2, 15.0)}, 0.5, 3);
  ASSERT_EQ(sets.count(), 2);
  EXPECT_NEAR(sets.at(2, 0).centre.x(), 120.0, 1e-9);
  EXPECT_NEAR(sets.at(2, 0).centre.y(), 1.75, 1e-3);
  EXPECT_DOUBLE_EQ(sets.speedAt(2, 0), 0.0);
  EXPECT_NEAR(sets.at(2, 1).centre.x(), 14.5, 1e-3);
  const double d0 = road.toFrenet(before).d;
  EXPECT_NEAR(d0, -0.02, 0.005);
  EXPECT_NEAR(sets.at(2, 1).centre.y(), -1.75 + d0 * std::exp(-1.0), 1e-9);
  EXPECT_NEAR(sets.at(2, 1).heading_rad, 0.0, 1e-3);
}

TEST_F(Predict, AStandingOvKeepsItsMeasuredBoxAtEveryStep) {
  // Standing 1.2 m right of lane 0's centre and turned 30 deg (one waiting at the end of an on-ramp beside
  // the road): no lateral drift towards the lane centre, no box turned across the road.
  const Vec2 centre(80.0, -2.95);
  const ObstacleSets sets = predict(road, {ov("waiting", centre, 30.0 * kDeg, 0.0)}, 0.3, 17);
  for (int k = 0; k < sets.steps(); ++k) {
    EXPECT_NEAR((sets.at(k, 0).centre - centre).norm(), 0.0, 1e-12) << "k = " << k;
    EXPECT_DOUBLE_EQ(sets.at(k, 0).heading_rad, 30.0 * kDeg);
    EXPECT_DOUBLE_EQ(sets.speedAt(k, 0), 0.0);
  }
  // One that pulls away (accelerating) does move, and turns no more than a lane change's drift from the road.
  std::vector<ObstacleState> pulling{ov("pulling", centre, 0.0, 0.0)};
  pulling[0].accel_mps2 = 1.0;
  const ObstacleSets moving = predict(road, pulling, 0.3, 17);
  EXPECT_GT(moving.at(16, 0).centre.x(), centre.x() + 5.0);
  for (int k = 1; k < moving.steps(); ++k) EXPECT_LE(std::abs(moving.at(k, 0).heading_rad), 0.35 + 1e-12);
}

TEST_F(Predict, ACarClosingOnAStandingQueueStopsBehindItsLastCar) {
  // Lane 0 of the bottom straight: a queue of two standing cars, fronts at x = 122.25 and 115.75, and a car
  // at 15 m/s 60 m behind. Alone it would be at 40 + 75 = 115 after 5 s, inside the queue's last car; behind
  // it, it stops at 4.5 + 2 m from that car's centre.
  const ObstacleSets sets =
      predict(road,
              {ov("tail", Vec2(113.5, -1.75), 0.0, 0.0), ov("closing", Vec2(40.0, -1.75), 0.0, 15.0),
               ov("head", Vec2(120.0, -1.75), 0.0, 0.0), ov("beside", Vec2(60.0, 1.75), 0.0, 15.0)},
              0.25, 21);
  for (int k = 0; k < sets.steps(); ++k) {
    EXPECT_LE(sets.at(k, 1).centre.x(), 113.5 - 6.5 + 1e-6) << "k = " << k;
    EXPECT_LE(sets.speedAt(k, 1), 15.0);
  }
  EXPECT_NEAR(sets.at(20, 1).centre.x(), 107.0, 1e-6);
  EXPECT_DOUBLE_EQ(sets.speedAt(20, 1), 0.0);
  // Before it reaches the queue it drives on at its speed; the car in the other lane is not held.
  EXPECT_NEAR(sets.at(8, 1).centre.x(), 70.0, 1e-9);
  EXPECT_NEAR(sets.at(20, 3).centre.x(), 135.0, 1e-9);
}

TEST_F(Predict, TheCarBehindTheEgoInItsLaneStaysBehindTheEgoBrakingAtItsLimit) {
  // Lane 0 of the bottom straight: the ego's centre at x = 60, 10 m/s, braking at up to 3.6 m/s^2 (at rest at
  // 60 + 13.89 after 2.78 s). A car at 15 m/s 20 m behind it, another 15 m behind that one, one beside in
  // lane 1 and one ahead at 5 m/s.
  const std::vector<ObstacleState> ovs = {
      ov("follower", Vec2(40.0, -1.75), 0.0, 15.0), ov("second", Vec2(25.0, -1.75), 0.0, 15.0),
      ov("beside", Vec2(40.0, 1.75), 0.0, 15.0), ov("ahead", Vec2(80.0, -1.75), 0.0, 5.0)};
  const EgoLeader ego{Vec2(60.0, -1.75), 10.0, 4.5, 3.6};
  const ObstacleSets sets = predict(road, ovs, 0.25, 21, {}, 0.0, ego);
  for (int k = 0; k < sets.steps(); ++k) {
    const double t = 0.25 * k;
    const double t_move = std::min(t, 10.0 / 3.6);
    const double ego_x = 60.0 + 10.0 * t_move - 0.5 * 3.6 * t_move * t_move;
    // 4.5 + 2 m behind, centre to centre; the car behind it stays as far behind it.
    EXPECT_LE(sets.at(k, 0).centre.x(), ego_x - 6.5 + 1e-6) << "k = " << k;
    EXPECT_LE(sets.at(k, 1).centre.x(), sets.at(k, 0).centre.x() - 6.5 + 1e-6) << "k = " << k;
  }
  EXPECT_NEAR(sets.at(20, 0).centre.x(), 60.0 + 100.0 / 7.2 - 6.5, 1e-6);
  EXPECT_DOUBLE_EQ(sets.speedAt(20, 0), 0.0);
  // Before it closes up it drives on at its speed; the cars beside and ahead are not held.
  EXPECT_NEAR(sets.at(1, 0).centre.x(), 43.75, 1e-9);
  EXPECT_NEAR(sets.at(20, 2).centre.x(), 115.0, 1e-9);
  EXPECT_NEAR(sets.at(20, 3).centre.x(), 105.0, 1e-9);
  // Without the ego it is predicted through it, to 6.5 m behind the car ahead.
  EXPECT_NEAR(predict(road, ovs, 0.25, 21).at(20, 0).centre.x(), 105.0 - 6.5, 1e-9);
}

TEST_F(Predict, NoObstacles) {
  const ObstacleSets sets = predict(road, {}, 0.1, 10);
  EXPECT_EQ(sets.count(), 0);
  EXPECT_EQ(sets.steps(), 10);
}

}  // namespace
}  // namespace pfdrive::prediction
