// The shared lane following: the lane steering law (and the PF proposal's form of it), the leader test, the
// nearest leader in a strip and the IDM, on the synthetic stadium of stadium.hpp (2 lanes of 3.5 m; lane 0,
// the reference, at radius 61.75 m on the arcs, lane 1 at 58.25 m).
#include "planner/common/lane_following.hpp"

#include <cmath>
#include <optional>
#include <vector>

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

TEST(LaneSteering, TheProposalsFormAgreesWithTheLaw) {
  // The PF proposal's form (no trigonometry of s) against laneSteeringTarget, on the straight, on the east
  // arc and across the join, in both lanes and between them, with heading errors and steering of either sign:
  // the same angle to rounding.
  const road::Road road = test::stadiumRoad();
  const model::VehicleGeometry g;
  const double slip_per_tan = g.centreOffset() / g.wheelbase_m;
  int cases = 0;
  for (const geometry::Vec2& p : {geometry::Vec2(100.0, -1.75), geometry::Vec2(100.0, 0.4), geometry::Vec2(199.0, 1.75),
                                  geometry::Vec2(200.0 + 61.75 * std::cos(0.7), 60.0 + 61.75 * std::sin(0.7)),
                                  geometry::Vec2(200.0 + 57.0 * std::cos(-0.2), 60.0 + 57.0 * std::sin(-0.2))}) {
    const road::FrenetPoint f = road.toFrenet(p);
    for (double psi_err : {-0.2, 0.0, 0.05, 0.3}) {
      for (double delta : {-0.1, 0.0, 0.04}) {
        for (int lane : {0, 1}) {
          for (double lookahead : {8.0, 22.0}) {
            model::State x = model::State::Zero();
            x[model::kPsi] = road.headingAt(f.s) + psi_err;
            x[model::kDelta] = delta;
            const double fast = laneSteeringTargetFromNormal(road, f, std::cos(x[model::kPsi]),
                                                             std::sin(x[model::kPsi]), slip_per_tan * std::tan(delta),
                                                             road.laneOffset(f.s, lane), lookahead, g.wheelbase_m);
            EXPECT_NEAR(fast, laneSteeringTarget(road, f, x, lane, lookahead, g), 1e-12)
                << "s " << f.s << " d " << f.d << " psi_err " << psi_err << " delta " << delta << " lane " << lane;
            ++cases;
          }
        }
      }
    }
  }
  EXPECT_EQ(cases, 240);
}

TEST(LaneLeader, AnOvLeadsWhenItsBoxReachesIntoTheStripAndItsCentreIsAhead) {
  const road::Road road = test::stadiumRoad();
  // Ego body centre at s = 100, half length 2.25; the strip of a body at d = 3.5, half width 1, slack 0.25:
  // d in [2.25, 4.75].
  const LateralStrip strip = bodyStrip(3.5, 1.0, 0.25);
  EXPECT_EQ(strip.lo_m, 2.25);
  EXPECT_EQ(strip.hi_m, 4.75);
  // 20 m ahead, half length 2.25: gap 20 - 2.25 - 2.25 = 15.5 m.
  const std::optional<Lead> a = leads(road, 100.0, 2.25, strip, {120.0, 3.5, 2.25, 1.0});
  ASSERT_TRUE(a.has_value());
  EXPECT_NEAR(a->ahead_m, 20.0, 1e-12);
  EXPECT_NEAR(a->gap_m, 15.5, 1e-12);
  // Touching the strip counts: d = 1.25 + 1 = 2.25; 1 cm further out does not.
  EXPECT_TRUE(leads(road, 100.0, 2.25, strip, {120.0, 1.25, 2.25, 1.0}).has_value());
  EXPECT_FALSE(leads(road, 100.0, 2.25, strip, {120.0, 1.24, 2.25, 1.0}).has_value());
  // Behind, and level with the ego, is no leader; ahead the shortest way round is (across s = 0).
  EXPECT_FALSE(leads(road, 100.0, 2.25, strip, {99.0, 3.5, 2.25, 1.0}).has_value());
  EXPECT_FALSE(leads(road, 100.0, 2.25, strip, {100.0, 3.5, 2.25, 1.0}).has_value());
  const std::optional<Lead> round = leads(road, road.length() - 5.0, 2.25, strip, {5.0, 3.5, 2.25, 1.0});
  ASSERT_TRUE(round.has_value());
  EXPECT_NEAR(round->ahead_m, 10.0, 1e-9);
}

TEST(Idm, FreeRoadDesiredGapAndInteraction) {
  IdmParams p;
  p.max_accel_mps2 = 1.0;
  p.comfort_decel_mps2 = 4.0;  // 2 sqrt(a_max b) = 4
  p.desired_speed_mps = 10.0;
  p.min_gap_m = 2.0;
  p.time_headway_s = 1.5;
  const Idm idm(p);
  // At half the desired speed: 1 - 0.5^4 = 0.9375; standing (or a negative speed): a_max.
  EXPECT_DOUBLE_EQ(idm.freeRoad(5.0), 0.9375);
  EXPECT_DOUBLE_EQ(idm.freeRoad(-1.0), 1.0);
  // s* at 5 m/s behind a leader at 3 m/s: 2 + 5 * 1.5 + 5 * 2 / 4 = 12 m; never below s0 (closing away fast).
  EXPECT_DOUBLE_EQ(idm.desiredGap(5.0, 3.0), 12.0);
  EXPECT_DOUBLE_EQ(idm.desiredGap(5.0, 50.0), 2.0);
  // At a gap of 24 m: (12 / 24)^2 = 0.25, so 0.9375 - 0.25 = 0.6875; the gap counts as at least 0.1 m.
  EXPECT_DOUBLE_EQ(idm.interaction(12.0, 24.0), 0.25);
  EXPECT_DOUBLE_EQ(idm.accel(5.0, 24.0, 3.0), 0.6875);
  EXPECT_DOUBLE_EQ(idm.interaction(1.0, 0.0), 100.0);
  // Another exponent: 1 - 0.5^2 = 0.75.
  p.accel_exponent = 2.0;
  EXPECT_DOUBLE_EQ(Idm(p).freeRoad(5.0), 0.75);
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
  const Leader l = nearestLeader(road, s, 2.25, laneStrip(road, s, 1), ovs);
  EXPECT_EQ(l.index, 0);
  EXPECT_NEAR(l.gap_m, 25.5, 1e-9);
  EXPECT_EQ(l.speed_mps, 5.0);
  // The strip widened to the ego's own offset (d = 1.0, between the lanes: [-0.75, 5.25]) sees the
  // lane-0 OV, whose box reaches up to d = 0.9: 20 - 4.5 = 15.5 m.
  const Leader l2 = nearestLeader(road, s, 2.25, laneStrip(road, s, 1, 1.0), ovs);
  EXPECT_EQ(l2.index, 1);
  EXPECT_NEAR(l2.gap_m, 15.5, 1e-9);
  // No one ahead in the strip.
  EXPECT_EQ(nearestLeader(road, 160.0, 2.25, laneStrip(road, 160.0, 1), ovs).index, -1);
}

// Straight edges along x, one lane of 3.5 m at y = 0, with the given speed limits.
road::Road limitedRoad(const std::vector<std::pair<double, double>>& length_and_limit, bool closed = false) {
  std::vector<road::EdgeShape> edges;
  double x = 0.0;
  for (const auto& [length, limit] : length_and_limit) {
    road::EdgeShape e{"e" + std::to_string(edges.size()), length, {}};
    road::LaneShape lane{3.5, {geometry::Vec2(x, 0.0), geometry::Vec2(x + length, 0.0)}};
    lane.max_speed_mps = limit;
    e.lanes.push_back(lane);
    edges.push_back(e);
    x += length;
  }
  return road::Road(edges, closed);
}

TEST(ContinuingLane, WhereEveryLaneEndsItIsTheOneNextToATurnLaneThatOpensAhead) {
  // Two lanes for 300 m; then for 40 m a third lane opens on their left, the only one that the route's left
  // turn leaves from (netgenerate's --turn-lanes); beyond the junction, one lane.
  std::vector<road::EdgeShape> edges = {test::straightEdge("approach", 0, 300, {0, 3.2}, 3.2),
                                        test::straightEdge("turn", 300, 340, {0, 3.2, 6.4}, 3.2),
                                        test::straightEdge("after", 350, 600, {6.4}, 3.2)};
  edges[0].lanes[0].next_lanes = {0};
  edges[0].lanes[1].next_lanes = {1, 2};
  edges[1].lanes[0].continues = false;
  edges[1].lanes[1].continues = false;
  edges[1].lanes[2].next_lanes = {0};
  const road::Road road(edges, false);
  ASSERT_EQ(road.lastLane(320), 2);
  ASSERT_EQ(road.lastLane(200), 1);
  constexpr double kNeed = 200.0;
  // 140 m before the end of both lanes: the left one, next to where the turn lane opens.
  EXPECT_EQ(continuingLane(road, 200.0, 0, kNeed), 1);
  EXPECT_EQ(continuingLane(road, 200.0, 1, kNeed), 1);
  // Where it has opened, the turn lane itself.
  EXPECT_EQ(continuingLane(road, 310.0, 0, kNeed), 2);
  // Far enough back, the lane wanted runs long enough.
  EXPECT_EQ(continuingLane(road, 50.0, 0, kNeed), 0);
}

TEST(SpeedLimit, TheWishWithinTheLimitHereAndTheBrakingCurveToLowerOnesAhead) {
  const road::Road road = limitedRoad({{300.0, 20.0}, {200.0, 8.0}, {300.0, 20.0}});
  // Far from the zone: the wish, or the limit where that is lower.
  EXPECT_EQ(limitedSpeed(road, 50.0, 0, 14.0, 1.0, 0.0), 14.0);
  EXPECT_EQ(limitedSpeed(road, 50.0, 0, 25.0, 1.0, 0.0), 20.0);
  // 50 m before it: sqrt(8^2 + 2 * 1 * 50) = 12.81; with a lead of 18 m, sqrt(64 + 64) = 11.31.
  EXPECT_NEAR(limitedSpeed(road, 250.0, 0, 14.0, 1.0, 0.0), std::sqrt(164.0), 1e-12);
  EXPECT_NEAR(limitedSpeed(road, 250.0, 0, 14.0, 1.0, 18.0), std::sqrt(128.0), 1e-12);
  // Within the lead of it, and in it: its limit; past it, the wish again.
  EXPECT_EQ(limitedSpeed(road, 290.0, 0, 14.0, 1.0, 18.0), 8.0);
  EXPECT_EQ(limitedSpeed(road, 400.0, 0, 14.0, 1.0, 18.0), 8.0);
  EXPECT_EQ(limitedSpeed(road, 510.0, 0, 14.0, 1.0, 18.0), 14.0);
}

TEST(SpeedLimit, OnACircuitTheZoneAheadRoundTheClosingPointCounts) {
  // Three edges round a closed chain (the last one leads back into the first): the zone is the first edge.
  std::vector<road::EdgeShape> edges;
  const std::vector<std::pair<geometry::Vec2, geometry::Vec2>> sides = {
      {{0, 0}, {300, 0}}, {{300, 0}, {300, 300}}, {{300, 300}, {0, 0}}};
  for (std::size_t i = 0; i < sides.size(); ++i) {
    road::EdgeShape e{"side" + std::to_string(i), (sides[i].second - sides[i].first).norm(), {}};
    road::LaneShape lane{3.5, {sides[i].first, sides[i].second}};
    if (i == 0) lane.max_speed_mps = 8.0;
    e.lanes.push_back(lane);
    edges.push_back(e);
  }
  const road::Road road(edges, true);
  const double s = road.length() - 40.0;  // 40 m before the closing point
  EXPECT_NEAR(limitedSpeed(road, s, 0, 14.0, 1.0, 0.0), std::sqrt(64.0 + 80.0), 0.05);
  EXPECT_EQ(limitedSpeed(road, 100.0, 0, 14.0, 1.0, 0.0), 8.0);
}

}  // namespace
}  // namespace pfdrive::planner
