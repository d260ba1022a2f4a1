// The road: reference line, Frenet frame, lanes, boundary, wrap and simulator positions, on the synthetic
// stadium of stadium.hpp (2 lanes of 3.5 m, 200 m straights, centre-line radius 60 m, 0.2 m gaps).
#include "road/road.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "stadium.hpp"

namespace pfdrive::road {
namespace {

constexpr double kDeg = M_PI / 180.0;
// Lane 0 (the reference) has radius 60 + 1.75 = 61.75 m on the arcs; lane 1 has 60 - 1.75 = 58.25 m.
constexpr double kRefRadius = 61.75;
// Each 5-degree arc step of lane 0 is a chord of 2 r sin(2.5 deg) = 5.38695 m, a half circle A = 36 chords.
const double kChord = 2.0 * kRefRadius * std::sin(2.5 * kDeg);
const double kArc = 36.0 * kChord;
// Where the mid-chord of lane 0 sits inside the circle: r (1 - cos 2.5 deg) = 0.0588 m. That is the
// largest discretisation error of an offset measured on the arcs.
const double kSag = kRefRadius * (1.0 - std::cos(2.5 * kDeg));

// Point at `angle_deg` and radius r around the east curve's centre (200, 60).
Vec2 east(double angle_deg, double r) {
  return {200.0 + r * std::cos(angle_deg * kDeg), 60.0 + r * std::sin(angle_deg * kDeg)};
}
Vec2 west(double angle_deg, double r) {
  return {r * std::cos(angle_deg * kDeg), 60.0 + r * std::sin(angle_deg * kDeg)};
}

class Stadium : public ::testing::Test {
 protected:
  Road road = test::stadiumRoad();
  // The reference starts where lane 0 of the last edge (west curve) ends, (0, -1.75): on the bottom
  // straight s = x. The east curve starts at s = 200, the top straight at 200 + A, the west curve at
  // 400 + A; see Length below.
  double L = road.length();
};

TEST_F(Stadium, Length) {
  // Straights: 199.6 m of lane shape + two 0.2 m bridges (collinear with it) = 200 m each.
  // Curves: the 5-degree chord polygon of radius 61.75 is shorter than pi r = 193.993 m by the factor
  // sin(2.5 deg) / (2.5 deg in rad) = 0.99968, so A = 193.932 m.
  // Total 400 + 2 A = 400 + 2 pi 61.75 * 0.99968 = 787.864 m.
  const double factor = std::sin(2.5 * kDeg) / (2.5 * kDeg);
  EXPECT_NEAR(L, 400.0 + 2.0 * M_PI * kRefRadius * factor, 1e-9);
  EXPECT_NEAR(L, 400.0 + 2.0 * kArc, 1e-9);
  EXPECT_TRUE(road.closed());
  EXPECT_EQ(road.edges().size(), 4u);
}

TEST_F(Stadium, LanesAndEdges) {
  // Lane 1 is 3.5 m left of lane 0 (exactly on the straights and radially at the arc vertices). Its
  // offset is the mean over its points, and the four points where a straight meets a curve sit off the
  // reference's bisector there (the 5-degree polygon's first chord leaves the tangent at 2.5 deg): they
  // pull the mean by ~0.1 mm, so "within discretisation" is 1e-3.
  constexpr double kLaneTol = 1e-3;
  EXPECT_EQ(road.laneCount(), 2);
  EXPECT_DOUBLE_EQ(road.laneOffset(0.0, 0), 0.0);
  EXPECT_NEAR(road.laneOffset(0.0, 1), 3.5, kLaneTol);
  EXPECT_DOUBLE_EQ(road.laneWidth(0.0, 0), 3.5);
  EXPECT_DOUBLE_EQ(road.laneWidth(0.0, 1), 3.5);
  // paved strip: [0 - 1.75, 3.5 + 1.75]
  EXPECT_NEAR(road.paved(0.0).right_m, -1.75, 1e-9);
  EXPECT_NEAR(road.paved(0.0).left_m, 5.25, kLaneTol);
}

TEST_F(Stadium, LaneAtAndNearestLane) {
  // strips: lane 0 [-1.75, 1.75], lane 1 [1.75, 5.25]
  EXPECT_EQ(road.laneAt(0.0, 0.0), 0);
  EXPECT_EQ(road.laneAt(0.0, -1.7), 0);
  EXPECT_EQ(road.laneAt(0.0, 1.8), 1);
  EXPECT_EQ(road.laneAt(0.0, 5.2), 1);
  EXPECT_EQ(road.laneAt(0.0, -1.8), -1);
  EXPECT_EQ(road.laneAt(0.0, 5.3), -1);
  EXPECT_EQ(road.nearestLane(0.0, -9.0), 0);
  EXPECT_EQ(road.nearestLane(0.0, 1.7), 0);
  EXPECT_EQ(road.nearestLane(0.0, 1.8), 1);
  EXPECT_EQ(road.nearestLane(0.0, 40.0), 1);
}

TEST_F(Stadium, BoundaryAtOffset) {
  // Gamma = max(-1.75 - d, d - 5.25): -1.75 in the middle of lane 0, 0 on the edges, +1 one metre out
  // (the left edge carries lane 1's 1e-3 offset tolerance, see LanesAndEdges)
  EXPECT_NEAR(road.boundaryAt(0.0, 0.0), -1.75, 1e-9);
  EXPECT_NEAR(road.boundaryAt(0.0, -1.75), 0.0, 1e-9);
  EXPECT_NEAR(road.boundaryAt(0.0, -2.75), 1.0, 1e-9);
  EXPECT_NEAR(road.boundaryAt(0.0, 6.25), 1.0, 1e-3);
  EXPECT_NEAR(road.boundaryAt(0.0, 1.75), -3.5, 1e-3);  // the road centre: 3.5 m from both edges
}

TEST_F(Stadium, FrenetOnTheStraights) {
  // bottom straight (eastbound): s = x, d = y + 1.75 (the road centre y = 0 is d = 1.75)
  FrenetPoint f = road.toFrenet(Vec2(100, 0));
  EXPECT_NEAR(f.s, 100.0, 1e-9);
  EXPECT_NEAR(f.d, 1.75, 1e-9);
  f = road.toFrenet(Vec2(0.1, -1.75));  // on the 0.2 m bridge that opens edge 0
  EXPECT_NEAR(f.s, 0.1, 1e-9);
  EXPECT_NEAR(f.d, 0.0, 1e-9);
  // top straight (westbound, left = south): s = 200 + A + (200 - x), d = 121.75 - y
  f = road.toFrenet(Vec2(50, 120));
  EXPECT_NEAR(f.s, 200.0 + kArc + 150.0, 1e-9);
  EXPECT_NEAR(f.d, 1.75, 1e-9);
}

TEST_F(Stadium, HeadingAndCurvature) {
  // straights: heading 0 eastbound, pi westbound, no curvature
  EXPECT_NEAR(road.headingAt(100.0), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(road.headingAt(300.0 + kArc)), M_PI, 1e-12);
  // Apex of the east curve, vertex 18 at angle 0 (s = 200 + 18 chords): the heading at a vertex is the
  // mean of its chords' headings, (87.5 + 92.5) / 2 = 90 deg.
  const double s_apex = 200.0 + 18.0 * kChord;
  EXPECT_NEAR(road.headingAt(s_apex), M_PI / 2, 1e-12);
  // Curvature: 5 deg of turn per chord = (5 deg in rad) / 5.38695 m = 0.016202 / m, i.e. 1 / 61.75 up to
  // the same 0.99968 factor. Left turn: positive. It is the heading change over a 5 m window, and the
  // frame heading is not exactly linear inside a chord (atan of a blend of normals): to 1e-4 relative.
  const double kappa = 5.0 * kDeg / kChord;
  const double tol = 1e-4 * kappa;
  EXPECT_NEAR(road.curvatureAt(s_apex), kappa, tol);
  EXPECT_NEAR(road.curvatureAt(s_apex + 0.5 * kChord), kappa, tol);
  EXPECT_NEAR(road.curvatureAt(s_apex + 0.3 * kChord), kappa, tol);
  EXPECT_NEAR(road.curvatureAt(s_apex), 1.0 / kRefRadius, 1e-5);
  // the west curve too (also a left turn)
  EXPECT_NEAR(road.curvatureAt(400.0 + 1.5 * kArc), kappa, tol);
  // Straight more than half a window (2.5 m) plus a grid step (0.5 m) from a bend: exactly 0. Across a
  // junction it rises monotonically-ish within [0, kappa] (no overshoot at the 0.2 m bridges).
  EXPECT_EQ(road.curvatureAt(196.0), 0.0);
  EXPECT_EQ(road.curvatureAt(4.0), 0.0);
  EXPECT_EQ(road.curvatureAt(100.0), 0.0);
  for (double s = 190.0; s < 215.0; s += 0.05) {
    ASSERT_GE(road.curvatureAt(s), -1e-12) << "s = " << s;
    ASSERT_LE(road.curvatureAt(s), kappa + tol) << "s = " << s;
  }
  // The heading is continuous (interpolated between vertices, not a 2.5-degree step at each one). The
  // steepest part is the 0.2 m bridge into a curve, which turns from 0 to the vertex's 1.25 deg: per
  // 1 cm step 1.25 deg * 0.01 / 0.2 = 0.0625 deg.
  for (double s = 0.0; s < L; s += 0.01) {
    const double jump = geometry::wrapAngle(road.headingAt(s + 0.01) - road.headingAt(s));
    ASSERT_LE(std::abs(jump), 0.0625 * kDeg * 1.001) << "s = " << s;
  }
}

TEST_F(Stadium, LaneCurvatureIsThatOfTheOffsetLine) {
  // At the east apex the reference (lane 0) has kappa = 1 / 61.75; lane 1 sits 3.5 m inside it, radius
  // 58.25 m: kappa / (1 - kappa 3.5) = 1 / (61.75 - 3.5). Its length per metre of reference is
  // 1 - 3.5 / 61.75 = 0.94332 (to 1e-5 /m and 1e-4, as curvatureAt is to 1 / 61.75 above).
  const double s_apex = 200.0 + 18.0 * kChord;
  const double kappa = road.curvatureAt(s_apex);
  EXPECT_DOUBLE_EQ(road.laneCurvature(s_apex, 0), kappa);
  EXPECT_DOUBLE_EQ(road.laneCurvature(s_apex, 1), kappa / (1.0 - road.laneOffset(0.0, 1) * kappa));
  EXPECT_NEAR(road.laneCurvature(s_apex, 1), 1.0 / 58.25, 1e-5);
  EXPECT_NEAR(road.offsetScale(s_apex, 3.5), 1.0 - 3.5 / 61.75, 1e-4);
  // On a straight every offset line is straight and as long as the reference.
  EXPECT_EQ(road.laneCurvature(100.0, 1), 0.0);
  EXPECT_EQ(road.offsetScale(100.0, 3.5), 1.0);
  // Near the centre of curvature the scale is held at 0.1 (d = 61.75 would divide by zero).
  EXPECT_DOUBLE_EQ(road.offsetScale(s_apex, 61.75), 0.1);
  EXPECT_DOUBLE_EQ(road.curvatureAtOffset(s_apex, 61.75), kappa / 0.1);
}

TEST_F(Stadium, RoundTripOnStraightsAndCurves) {
  // world -> Frenet -> world is the identity inside the tube, including the outer side of the curves
  // (where a plain nearest-segment projection would snap a wedge of points onto each vertex).
  const Vec2 points[] = {
      Vec2(100, 0),       Vec2(10, -3),      Vec2(199.9, 4),    Vec2(0.05, 1),     // bottom straight and gaps
      Vec2(150, 120),     Vec2(199.95, 118), Vec2(3, 125),                         // top straight
      east(-87.3, 61.75), east(1.1, 58.25),  east(44.0, 66.0),  east(89.9, 55.0),  // east curve
      east(32.5, 63.0),   east(-90.0, 60.0), west(91.2, 61.75), west(180.0, 57.0), west(269.9, 64.0)};  // west curve
  for (const Vec2& p : points) {
    const FrenetPoint f = road.toFrenet(p);
    const Pose back = road.toWorld(f.s, f.d);
    EXPECT_NEAR((back.position - p).norm(), 0.0, 1e-9) << "p = " << p.transpose() << " s " << f.s << " d " << f.d;
    EXPECT_GE(f.s, 0.0);
    EXPECT_LT(f.s, L);
  }
  // Frenet -> world -> Frenet over a lap, across both lanes
  for (double s = 0.05; s < L; s += 3.7) {
    for (double d : {-1.7, 0.0, 1.75, 3.5, 5.2}) {
      const FrenetPoint f = road.toFrenet(road.toWorld(s, d).position);
      ASSERT_NEAR(road.deltaS(f.s, s), 0.0, 1e-9) << "s = " << s << ", d = " << d;
      ASSERT_NEAR(f.d, d, 1e-9) << "s = " << s << ", d = " << d;
    }
  }
}

TEST_F(Stadium, SIsContinuousAcrossVerticesAndExactOnThem) {
  // On the bisector of east vertex k (angle -90 + 5 k), s = 200 + k chords whatever the radius, and
  // d = 61.75 - r (the offset is radial at a vertex).
  for (int k : {1, 7, 18, 35}) {
    const double a = -90.0 + 5.0 * k;
    for (double r : {57.0, 58.25, 61.75, 66.0}) {
      const FrenetPoint f = road.toFrenet(east(a, r));
      EXPECT_NEAR(f.s, 200.0 + k * kChord, 1e-9) << "k " << k << " r " << r;
      EXPECT_NEAR(f.d, kRefRadius - r, 1e-9);
      // a micro-degree either side: s moves by about r * 1e-6 deg = 1.2e-6 m, not by a jump
      const double sm = road.toFrenet(east(a - 1e-6, r)).s;
      const double sp = road.toFrenet(east(a + 1e-6, r)).s;
      EXPECT_LT(f.s - sm, 2e-6);
      EXPECT_LT(sp - f.s, 2e-6);
      EXPECT_GT(sp, sm);
    }
  }
}

TEST_F(Stadium, LaneIndexAndBoundaryOnACurve) {
  // East curve at 33 deg (between vertices 24 and 25 at 30 and 35 deg).
  // Radius 58.25 is lane 1's centre: d ~ 3.5 (at mid-chord up to 0.06 m less) -> lane 1.
  EXPECT_EQ(road.laneAt(250.0, road.toFrenet(east(33.0, 58.25)).d), 1);
  EXPECT_NEAR(road.toFrenet(east(33.0, 58.25)).d, 3.5, kSag);
  // Radius 61.75 is lane 0's centre.
  EXPECT_EQ(road.laneAt(250.0, road.toFrenet(east(33.0, 61.75)).d), 0);
  // Radius 66 is off the road: the paved strip's outer edge is at 60 + 3.5 = 63.5, so 2.5 m outside:
  // d ~ 61.75 - 66 = -4.25, Gamma = -1.75 - (-4.25) = +2.5 (within the 0.06 m chord sag).
  const double d66 = road.toFrenet(east(33.0, 66.0)).d;
  EXPECT_EQ(road.laneAt(250.0, d66), -1);
  EXPECT_NEAR(road.boundary(east(33.0, 66.0)), 2.5, kSag);
  // exactly 2.5 on a vertex bisector (30 deg), where d is radial
  EXPECT_NEAR(road.boundary(east(30.0, 66.0)), 2.5, 1e-9);
  // 0.75 m outside: radius 63.5 + 0.75 = 64.25
  EXPECT_NEAR(road.boundary(east(33.0, 64.25)), 0.75, kSag);
  // inner side: radius 60 - 3.5 = 56.5 is the inner edge; 55.5 is 1 m beyond it (left edge: 1e-3)
  EXPECT_NEAR(road.boundary(east(30.0, 55.5)), 1.0, 1e-3);
  // on the road, the road centre line (radius 60) is 3.5 m from both edges
  EXPECT_NEAR(road.boundary(east(30.0, 60.0)), -3.5, 1e-3);
}

TEST_F(Stadium, WrapAndDeltaSAcrossTheClosingPoint) {
  EXPECT_NEAR(road.wrap(L + 1.0), 1.0, 1e-9);
  EXPECT_NEAR(road.wrap(-1.0), L - 1.0, 1e-9);
  EXPECT_NEAR(road.wrap(3.0 * L + 5.0), 5.0, 1e-9);
  EXPECT_EQ(road.wrap(L), 0.0);
  // the short way round: from L - 1 forward to 1 is +2 m, back is -2 m
  EXPECT_NEAR(road.deltaS(1.0, L - 1.0), 2.0, 1e-9);
  EXPECT_NEAR(road.deltaS(L - 1.0, 1.0), -2.0, 1e-9);
  EXPECT_NEAR(road.deltaS(100.0, 50.0), 50.0, 1e-9);
  EXPECT_NEAR(road.deltaS(L - 10.0, 10.0), -20.0, 1e-9);
  // Two points either side of s = 0 (the end of the west curve at (0, -1.75)): the last-but-one chord
  // of the west curve (260 -> 265 deg) has its middle (262.5 deg, where the frame normal is radial by
  // symmetry) 1.5 chords before s = 0; the bottom straight at x = 1 m is 1 m after it.
  const FrenetPoint before = road.toFrenet(west(262.5, kRefRadius));
  const FrenetPoint after = road.toFrenet(Vec2(1.0, -1.75));
  EXPECT_NEAR(before.s, L - 1.5 * kChord, 1e-9);
  EXPECT_NEAR(after.s, 1.0, 1e-9);
  EXPECT_NEAR(road.deltaS(after.s, before.s), 1.0 + 1.5 * kChord, 1e-9);
  // the closing point itself maps into [0, L), at 0 (or a rounding-error below L)
  const FrenetPoint zero = road.toFrenet(Vec2(0.0, -1.75));
  EXPECT_GE(zero.s, 0.0);
  EXPECT_LT(zero.s, L);
  EXPECT_NEAR(road.deltaS(zero.s, 0.0), 0.0, 1e-9);
  // toWorld wraps s
  EXPECT_NEAR((road.toWorld(L + 100.0, 0.0).position - Vec2(100, -1.75)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((road.toWorld(-L + 100.0, 0.0).position - Vec2(100, -1.75)).norm(), 0.0, 1e-9);
}

TEST_F(Stadium, EdgePositions) {
  // Edge ranges on the reference: bottom [0, 199.8), east [199.8, 400 + ... ) since each edge opens
  // with the 0.2 m bridge from the previous edge: east = 0.2 + A, top = 200, west = 0.2 + A, bottom 199.8.
  EXPECT_EQ(road.edgeAt(100.0), 0);
  EXPECT_EQ(road.edgeAt(199.9), 1);  // on the bridge into the east curve
  EXPECT_EQ(road.edgeAt(250.0), 1);
  EXPECT_EQ(road.edgeAt(200.0 + kArc + 100.0), 2);
  EXPECT_EQ(road.edgeAt(L - 1.0), 3);
  EXPECT_EQ(road.edgeAt(L + 100.0), 0);
  // s = 100 is 100 m into the bottom edge's 199.8 m of reference, which SUMO calls 200 m long:
  // pos = 100 / 199.8 * 200 = 100.1001 m
  EdgePosition ep = road.edgePositionAt(100.0);
  EXPECT_EQ(ep.edge, 0);
  EXPECT_NEAR(ep.pos_m, 100.0 / 199.8 * 200.0, 1e-9);
  // the east apex is 0.2 + 18 chords into an edge of 0.2 + A reference metres and 60 pi sim metres
  ep = road.edgePositionAt(200.0 + 18.0 * kChord);
  EXPECT_EQ(ep.edge, 1);
  EXPECT_NEAR(ep.pos_m, (0.2 + 18.0 * kChord) / (0.2 + kArc) * 60.0 * M_PI, 1e-9);
  // and back
  EXPECT_NEAR(road.sAt(EdgePosition{1, ep.pos_m}), 200.0 + 18.0 * kChord, 1e-9);
  EXPECT_NEAR(road.sAt(EdgePosition{0, 0.0}), 0.0, 1e-9);
  EXPECT_NEAR(road.sAt(EdgePosition{2, 0.0}), 199.8 + 0.2 + kArc, 1e-9);
  // round trip over a lap
  for (double s = 0.0; s < L; s += 1.3) {
    const EdgePosition e = road.edgePositionAt(s);
    ASSERT_GE(e.pos_m, 0.0);
    ASSERT_LE(e.pos_m, road.edges()[e.edge].length_m + 1e-9);
    ASSERT_NEAR(road.deltaS(road.sAt(e), s), 0.0, 1e-9) << "s = " << s;
  }
}

TEST_F(Stadium, HintedProjectionAgreesWithTheGlobalOneAlongALap) {
  // 1000 points round a lap, weaving across the road; the hint is carried from point to point.
  int hint = -1;  // invalid: the first call searches globally
  for (int k = 0; k < 1000; ++k) {
    const double s = 0.37 + k * L / 1000.0;
    const double d = -1.6 + 6.7 * (0.5 + 0.5 * std::sin(0.05 * k));
    const Vec2 p = road.toWorld(s, d).position;
    const FrenetPoint hinted = road.toFrenet(p, &hint);
    const FrenetPoint global = road.toFrenet(p);
    ASSERT_EQ(hinted.s, global.s) << "k = " << k;
    ASSERT_EQ(hinted.d, global.d) << "k = " << k;
    ASSERT_NEAR(road.deltaS(hinted.s, s), 0.0, 1e-9) << "k = " << k;
    ASSERT_NEAR(hinted.d, d, 1e-9) << "k = " << k;
  }
}

TEST_F(Stadium, StaleHintFallsBackToTheGlobalSearch) {
  // hint taken on the top straight, point on the bottom straight 120 m away (> 10 m): still exact
  int hint = -1;
  road.toFrenet(Vec2(100, 120), &hint);
  const int top = hint;
  const FrenetPoint f = road.toFrenet(Vec2(100, 0), &hint);
  EXPECT_NEAR(f.s, 100.0, 1e-9);
  EXPECT_NEAR(f.d, 1.75, 1e-9);
  EXPECT_NE(hint, top);
  // an out-of-range hint is ignored
  hint = 1 << 20;
  EXPECT_NEAR(road.toFrenet(Vec2(100, 0), &hint).s, 100.0, 1e-9);
}

TEST_F(Stadium, AnyHintGivesTheGlobalAnswer) {
  // Hints near (walk from the hinted cell), a few segments off (the +-8 window) or anywhere (global):
  // always the same projection. Points on the east curve at lane 1's centre and 8 m off the road.
  int start = -1;
  road.toFrenet(east(0.0, 61.75), &start);
  const int n = 78;  // segments: 2 straights + 4 bridges + 72 chords
  for (const Vec2& p : {east(12.0, 58.25), east(-40.0, 72.0), Vec2(150, -1.75), Vec2(20, 121.75)}) {
    const FrenetPoint global = road.toFrenet(p);
    for (int off = -n; off <= n; ++off) {
      int hint = ((start + off) % n + n) % n;
      const FrenetPoint f = road.toFrenet(p, &hint);
      ASSERT_EQ(f.s, global.s) << "offset " << off << " p " << p.transpose();
      ASSERT_EQ(f.d, global.d) << "offset " << off << " p " << p.transpose();
    }
  }
}

TEST(RoadOtherShapes, ThreeLanesAndOpenRoad) {
  // 3 lanes of 3 m round a 50 m radius: lane 0 at offset -3 from the centre (radius 53), lanes 1 and 2
  // at +3 and +6 from lane 0 (to 1e-3, see Stadium.LanesAndEdges).
  const Road three = test::stadiumRoad(3, 100.0, 50.0, 3.0);
  EXPECT_EQ(three.laneCount(), 3);
  EXPECT_NEAR(three.laneOffset(0.0, 1), 3.0, 1e-3);
  EXPECT_NEAR(three.laneOffset(0.0, 2), 6.0, 1e-3);
  EXPECT_NEAR(three.paved(0.0).right_m, -1.5, 1e-9);
  EXPECT_NEAR(three.paved(0.0).left_m, 7.5, 1e-3);
  EXPECT_EQ(three.laneAt(50.0, three.toFrenet(Vec2(50, 3.1)).d), 2);  // y = 3: lane 2's centre (-3 + 6)
  EXPECT_NEAR(three.length(), 200.0 + 2.0 * 36.0 * 2.0 * 53.0 * std::sin(2.5 * kDeg), 1e-9);

  // Open road: the bottom straight then the east curve, no bridge before edge 0: it starts at its first
  // point (0.2, -1.75), length 199.6 + 0.2 + A; s is clamped, deltaS is a plain difference.
  const Road full = test::stadiumRoad();
  std::vector<EdgeShape> edges(full.edges().begin(), full.edges().begin() + 2);
  const Road open(edges, false);
  EXPECT_FALSE(open.closed());
  EXPECT_NEAR(open.length(), 199.8 + kArc, 1e-9);
  EXPECT_NEAR(open.toFrenet(Vec2(100.2, -1.75)).s, 100.0, 1e-9);
  EXPECT_EQ(open.wrap(-5.0), 0.0);
  EXPECT_EQ(open.wrap(1e6), open.length());
  EXPECT_NEAR(open.deltaS(1.0, open.length() - 1.0), 2.0 - open.length(), 1e-9);
  EXPECT_EQ(open.edgeAt(open.length()), 1);
  // hinted projection on an open road (the window clamps at the ends) agrees with the global one
  int hint = 0;
  for (double s = 0.0; s <= open.length(); s += 0.9) {
    const Vec2 p = open.toWorld(s, 2.0).position;
    const FrenetPoint f = open.toFrenet(p, &hint);
    ASSERT_EQ(f.s, open.toFrenet(p).s) << "s = " << s;
    ASSERT_NEAR(f.s, s, 1e-9);
    ASSERT_NEAR(f.d, 2.0, 1e-9);
  }
  // the far end: east curve's last point (200, 121.75), where the last chord (85 -> 90 deg, tangent at
  // 87.5 + 90 deg) ends
  const Pose end = open.toWorld(open.length(), 0.0);
  EXPECT_NEAR((end.position - Vec2(200, 121.75)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(end.heading_rad, 177.5 * kDeg, 1e-9);  // the last chord's heading (no next segment)
}

TEST(RoadOtherShapes, LaneStripsLeaveNoGapWhenCentresAreNotAWidthApart) {
  // Three lanes of 3.5 m with centres 3.6 m apart (y = 0, 3.6, 7.2), on a straight: strips of
  // centre +- 1.75 m would leave d in (1.75, 1.85) and (5.35, 5.45) in no lane. They meet halfway
  // instead, at 1.8 and 5.4; the paved strip is [-1.75, 7.2 + 1.75 = 8.95].
  EdgeShape e{"a",
              50.0,
              {LaneShape{3.5, {Vec2(0, 0), Vec2(50, 0)}}, LaneShape{3.5, {Vec2(0, 3.6), Vec2(50, 3.6)}},
               LaneShape{3.5, {Vec2(0, 7.2), Vec2(50, 7.2)}}}};
  const Road road({e}, false);
  EXPECT_EQ(road.laneAt(0.0, 1.78), 0);
  EXPECT_EQ(road.laneAt(0.0, 1.8), 0);  // a shared edge: the right lane
  EXPECT_EQ(road.laneAt(0.0, 1.82), 1);
  EXPECT_EQ(road.laneAt(0.0, 5.38), 1);
  EXPECT_EQ(road.laneAt(0.0, 5.42), 2);
  EXPECT_EQ(road.laneAt(0.0, 8.9), 2);
  EXPECT_EQ(road.laneAt(0.0, -1.76), -1);
  EXPECT_EQ(road.laneAt(0.0, 8.96), -1);
  for (double d = -1.75; d <= 8.95; d += 0.001) EXPECT_GE(road.laneAt(0.0, d), 0) << "d = " << d;
}

TEST(RoadValidation, RejectsMalformedChains) {
  EXPECT_THROW(Road({}, true), std::invalid_argument);
  EdgeShape ok{"a", 10.0, {LaneShape{3.5, {Vec2(0, 0), Vec2(10, 0)}}}};
  EdgeShape no_lane{"b", 10.0, {}};
  EXPECT_THROW(Road({ok, no_lane}, false), std::invalid_argument);
  EdgeShape one_point{"d", 10.0, {LaneShape{3.5, {Vec2(10, 0)}}}};
  EXPECT_THROW(Road({ok, one_point}, false), std::invalid_argument);
  EXPECT_NO_THROW(Road({ok}, false));
}

// --- Roads whose lanes vary ------------------------------------------------------------------------------
// Straight edges along x, lanes of 3.5 m at the given y of their centres (rightmost first).
using test::straightEdge;

TEST(VaryingLanes, ALaneDropEndsTheLeftLaneAndNarrowsTheRoad) {
  // 3 lanes for 200 m, then 2 (the left one ends), 300 m.
  const Road road({straightEdge("three", 0, 200, {0, 3.5, 7}), straightEdge("two", 200, 500, {0, 3.5})}, false);
  EXPECT_EQ(road.laneCount(), 3);
  EXPECT_FALSE(road.uniform());
  EXPECT_EQ(road.firstLane(50), 0);
  EXPECT_EQ(road.lastLane(50), 2);
  EXPECT_EQ(road.lastLane(250), 1);
  EXPECT_TRUE(road.laneExists(199, 2));
  EXPECT_FALSE(road.laneExists(201, 2));
  EXPECT_NEAR(road.laneRunAhead(50, 2), 150.0, 1e-9);
  EXPECT_EQ(road.laneRunAhead(250, 2), 0.0);
  EXPECT_TRUE(std::isinf(road.laneRunAhead(50, 1)));  // to the end of the open road
  EXPECT_NEAR(road.laneOffset(50, 2), 7.0, 1e-12);
  EXPECT_NEAR(road.paved(50).left_m, 8.75, 1e-12);
  EXPECT_NEAR(road.paved(250).left_m, 5.25, 1e-12);
  EXPECT_NEAR(road.paved(250).right_m, -1.75, 1e-12);
  // A body across the end sees the narrower strip; Gamma of a point in the ended lane is positive.
  EXPECT_NEAR(road.pavedOver(197, 203).left_m, 5.25, 1e-12);
  EXPECT_NEAR(road.pavedOver(190, 195).left_m, 8.75, 1e-12);
  EXPECT_EQ(road.laneAt(250, 7.0), -1);
  EXPECT_EQ(road.laneAt(150, 7.0), 2);
  EXPECT_NEAR(road.boundary(Vec2(250, 7)), 1.75, 1e-9);
  EXPECT_LT(road.boundary(Vec2(150, 7)), 0.0);
  EXPECT_EQ(road.nearestLane(250, 7.0), 1);
  EXPECT_EQ(road.narrowestLaneWidth(2), 3.5);
}

TEST(SpeedLimits, EachLaneHasItsEdgesLimitAndNoneIsUnlimited) {
  EdgeShape fast = straightEdge("fast", 0, 200, {0, 3.5});
  EdgeShape zone = straightEdge("zone", 200, 400, {0, 3.5});
  zone.lanes[0].max_speed_mps = 8.0;
  zone.lanes[1].max_speed_mps = 9.0;
  const Road road({fast, zone}, false);
  EXPECT_TRUE(std::isinf(road.speedLimit(100, 0)));
  EXPECT_EQ(road.speedLimit(250, 0), 8.0);
  EXPECT_EQ(road.speedLimit(250, 1), 9.0);
  EXPECT_EQ(road.speedLimit(250, 5), 9.0);  // clamped to the edge's lanes
  EXPECT_EQ(road.speedLimit(200, 0), 8.0);  // from where the edge starts
  zone.lanes[1].max_speed_mps = 0.0;
  EXPECT_THROW(Road({fast, zone}, false), std::invalid_argument);
  zone.lanes[1].max_speed_mps = std::nan("");
  EXPECT_THROW(Road({fast, zone}, false), std::invalid_argument);
}

TEST(VaryingLanes, ALaneTheRouteTurnsOffEndsAtItsEdgeThoughTheNextEdgeHasOneInLine) {
  // Two lanes on three edges; the route turns left at the end of the first, so only its left lane leads on
  // (lane 0 does not continue); on the second, both do.
  std::vector<EdgeShape> edges = {straightEdge("approach", 0, 200, {0, 3.5}), straightEdge("after", 200, 400, {0, 3.5}),
                                  straightEdge("last", 400, 600, {0, 3.5})};
  edges[0].lanes[0].continues = false;
  const Road open(edges, false);
  EXPECT_FALSE(open.uniform());
  EXPECT_NEAR(open.laneRunAhead(50, 0), 150.0, 1e-9);
  EXPECT_TRUE(std::isinf(open.laneRunAhead(50, 1)));
  EXPECT_TRUE(open.laneExists(250, 0));  // the next edge's lane 0 is a lane of its own
  EXPECT_TRUE(std::isinf(open.laneRunAhead(250, 0)));
  // On a circuit of the three edges the same lane ends there every lap, and runs up to it from behind.
  std::vector<EdgeShape> ring = edges;
  ring[2].lanes = {
      LaneShape{3.5, {Vec2(400, 0), Vec2(600, 0), Vec2(600, -200), Vec2(0, -200), Vec2(0, 0)}},
      LaneShape{3.5, {Vec2(400, 3.5), Vec2(603.5, 3.5), Vec2(603.5, -203.5), Vec2(-3.5, -203.5), Vec2(-3.5, 0)}}};
  const Road closed(ring, true);
  EXPECT_FALSE(closed.uniform());
  const double lap = closed.length();
  const double end0 = closed.sAt({1, 0.0});
  EXPECT_NEAR(closed.laneRunAhead(end0 - 30.0, 0), 30.0, 1.0);
  EXPECT_NEAR(closed.laneRunAhead(end0 + 10.0, 0), lap - 10.0, 1.0);
  EXPECT_TRUE(std::isinf(closed.laneRunAhead(end0 - 30.0, 1)));
  // Every lane leading on: uniform, as before.
  edges[0].lanes[0].continues = true;
  EXPECT_TRUE(Road(edges, false).uniform());
}

TEST(VaryingLanes, ThroughAJunctionTheLinksTellWhichLaneGoesOnWhereTheGeometryCannot) {
  // Three lanes up to a junction 30 m wide, one lane beyond it, whose centre lies about as far from the end
  // of the right-turn lane 0 (y = 0) as from that of the straight-on lane 1 (y = 3.2): at y = 1.5. SUMO's
  // link leads lane 1 on; lanes 0 and 2 turn off.
  std::vector<EdgeShape> edges = {straightEdge("approach", 0, 200, {0, 3.2, 6.4}),
                                  straightEdge("beyond", 230, 400, {1.5})};
  edges[0].lanes[0].continues = false;
  edges[0].lanes[2].continues = false;
  edges[0].lanes[1].next_lanes = {0};
  const Road linked(edges, false);
  EXPECT_EQ(linked.firstLane(300), 1);
  EXPECT_EQ(linked.lastLane(300), 1);
  EXPECT_TRUE(std::isinf(linked.laneRunAhead(50, 1)));  // to the end of the route
  // By its geometry alone (no links known) lane 0 would go on, and the straight-on lane would end at the
  // junction.
  edges[0].lanes[1].next_lanes.clear();
  EXPECT_EQ(Road(edges, false).firstLane(300), 0);
}

TEST(VaryingLanes, ALaneSumoLinksNowhereOnTheRouteIsNoContinuationWhereverItEnds) {
  // Two lanes, then one lane beyond a junction whose start lies 1.7 m nearer the end of the left lane (y = 3.2)
  // than of the right one (y = 0): a partial left turn from the right lane, the one SUMO links (netgenerate's
  // random nets). The left lane turns off elsewhere.
  std::vector<EdgeShape> edges = {straightEdge("two", 0, 200, {0, 3.2}), straightEdge("one", 210, 400, {8.0})};
  edges[0].lanes[0].next_lanes = {0};
  edges[0].lanes[1].continues = false;
  const Road linked(edges, false);
  EXPECT_EQ(linked.firstLane(300), 0);
  EXPECT_EQ(linked.lastLane(300), 0);
  EXPECT_TRUE(std::isinf(linked.laneRunAhead(50, 0)));
  EXPECT_LT(linked.laneRunAhead(50, 1), 151.0);  // at the junction (s counts along the bridge)
  // By its geometry alone (no links known) the left lane goes on.
  edges[0].lanes[0].next_lanes.clear();
  edges[0].lanes[1].continues = true;
  EXPECT_EQ(Road(edges, false).firstLane(300), 1);
}

TEST(VaryingLanes, WhereTheGeometryIsClearItOutweighsTheLinks) {
  // Two lanes widen to three on the left (an OSM street): lane 1 runs straight on as lane 1, while SUMO
  // links it diagonally into lane 2 (and lane 0 into lanes 0 and 1). The lanes line up by their geometry.
  std::vector<EdgeShape> edges = {straightEdge("two", 0, 200, {0, 3.2}),
                                  straightEdge("three", 204, 400, {0, 3.2, 6.4})};
  edges[0].lanes[0].next_lanes = {0, 1};
  edges[0].lanes[1].next_lanes = {2};
  const Road road(edges, false);
  EXPECT_EQ(road.firstLane(300), 0);
  EXPECT_EQ(road.lastLane(300), 2);
  EXPECT_NEAR(road.laneOffset(300, 1), road.laneOffset(100, 1), 1e-9);
}

TEST(VaryingLanes, ATurnThroughAJunctionIsCurvedAndPavedWider) {
  // A left turn: east on edge a, then north on edge b, SUMO's junction gap of 12 m either way between.
  const EdgeShape a{"a", 100.0, {LaneShape{3.5, {Vec2(0, 0), Vec2(100, 0)}}}};
  const EdgeShape b{"b", 100.0, {LaneShape{3.5, {Vec2(112, 12), Vec2(112, 112)}}}};
  const Road road({a, b}, false);
  const double s_in = road.toFrenet(Vec2(100, 0)).s;
  const double s_out = road.toFrenet(Vec2(112, 12)).s;
  // Tangent to both lanes, close to the quarter circle of radius 12 (18.85 m), not the 17 m chord.
  EXPECT_NEAR(s_out - s_in, 0.5 * M_PI * 12.0, 0.3);
  EXPECT_NEAR(road.headingAt(0.5 * (s_in + s_out)), 0.25 * M_PI, 0.02);
  EXPECT_NEAR(road.curvatureAt(0.5 * (s_in + s_out)), 1.0 / 12.0, 0.015);
  EXPECT_NEAR(road.headingAt(s_out + 5.0), 0.5 * M_PI, 0.05);
  // Paved 1.5 m wider either side across the turn, the extra width running out over 4 m before and after it.
  EXPECT_NEAR(road.paved(0.5 * (s_in + s_out)).right_m, -3.25, 1e-9);
  EXPECT_NEAR(road.paved(50.0).right_m, -1.75, 1e-9);
  EXPECT_NEAR(road.paved(s_in - 2.0).left_m, 2.5, 1e-9);
  EXPECT_NEAR(road.paved(s_out + 1.0).right_m, -2.875, 1e-9);
  EXPECT_NEAR(road.paved(s_out + 4.0).left_m, 1.75, 1e-9);
  // Over a span, the least of it: a body reaching out of the turn has what its end there has.
  EXPECT_NEAR(road.pavedOver(s_in + 1.0, s_out - 1.0).left_m, 3.25, 1e-9);
  EXPECT_NEAR(road.pavedOver(s_in - 1.0, s_in + 1.0).left_m, 2.875, 1e-9);
  EXPECT_NEAR(road.pavedOver(s_out - 1.0, s_out + 2.0).left_m, 2.5, 1e-9);
  EXPECT_NEAR(road.pavedOver(s_in - 5.0, s_in + 1.0).left_m, 1.75, 1e-9);
  EXPECT_NEAR(road.pavedOver(s_out + 3.0, s_out + 8.0).left_m, 1.75, 1e-9);
  EXPECT_LT(road.boundary(road.toWorld(0.5 * (s_in + s_out), -2.5).position), 0.0);
  // A straight junction keeps its straight bridge and the lanes' own strip.
  const EdgeShape c{"c", 100.0, {LaneShape{3.5, {Vec2(112, 0), Vec2(212, 0)}}}};
  const Road straight_on({a, c}, false);
  EXPECT_NEAR(straight_on.paved(106.0).right_m, -1.75, 1e-9);
  EXPECT_NEAR(straight_on.length(), 212.0, 1e-9);
}

// A chain of one-lane edges, each `length` long and turning by `turn` to the next across a junction gap of
// `gap` (the gap's chord halfway round the turn); the last one leads back to the first where `turns` closes it.
std::vector<EdgeShape> turningChain(const std::vector<double>& length, const std::vector<double>& turn, double gap) {
  std::vector<EdgeShape> edges;
  Vec2 p(0, 0);
  double h = 0.0;
  for (std::size_t i = 0; i < length.size(); ++i) {
    const Vec2 u(std::cos(h), std::sin(h));
    edges.push_back(
        {"e" + std::to_string(i), length[i], {LaneShape{3.5, {p, p + 0.5 * length[i] * u, p + length[i] * u}}}});
    p += length[i] * u + gap * Vec2(std::cos(h + 0.5 * turn[i]), std::sin(h + 0.5 * turn[i]));
    h += turn[i];
  }
  return edges;
}

// junctionSlackAt and pavedOver over every junction, as the road defines them: the junctions are the turns from
// each edge's last point to the next one's first (all of this chain's turns are curved).
struct EveryJunction {
  const Road& road;
  std::vector<std::pair<double, double>> junctions;
  EveryJunction(const Road& road, const std::vector<EdgeShape>& edges, bool closed) : road(road) {
    for (std::size_t e = closed ? 0 : 1; e < edges.size(); ++e) {
      const EdgeShape& before = edges[e == 0 ? edges.size() - 1 : e - 1];
      junctions.emplace_back(road.toFrenet(before.lanes[0].centre.back()).s,
                             road.toFrenet(edges[e].lanes[0].centre.front()).s);
    }
  }
  double slackAt(double s) const {
    double slack = 0.0;
    for (const auto& [a, b] : junctions) {
      const double to_a = road.closed() ? road.deltaS(a, s) : a - s;
      const double from_b = road.closed() ? road.deltaS(s, b) : s - b;
      slack = std::max(slack, 1.5 * std::clamp(1.0 - std::max({0.0, to_a, from_b}) / 4.0, 0.0, 1.0));
    }
    return slack;
  }
  double slackOver(double s_from, double s_to) const {
    const double span = std::max(0.0, s_to - s_from);
    double least = std::min(slackAt(s_from), slackAt(s_from + span));
    auto consider = [&](double s) {
      const double into = road.closed() ? road.deltaS(s, s_from) : s - s_from;
      if (into > 0.0 && into < span) least = std::min(least, slackAt(s));
    };
    for (std::size_t j = 0; j < junctions.size(); ++j) {
      const auto& [a, b] = junctions[j];
      const double next_a = junctions[(j + 1) % junctions.size()].first;
      consider(a - 4.0);
      consider(b + 4.0);
      consider(b + 0.5 * (road.closed() ? road.deltaS(next_a, b) : next_a - b));
    }
    return least;
  }
};

TEST(VaryingLanes, TheJunctionsLookedUpByStretchGiveWhatEveryJunctionGives) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  // An open zigzag of 40 turns, edges 3 to 60 m long (aprons that overlap and gaps far longer than them), and a
  // hexagon of 6 m sides closed round the wrap.
  std::vector<double> length;
  std::vector<double> turn;
  for (int i = 0; i < 40; ++i) {
    length.push_back(3.0 + 57.0 * uni(rng));
    turn.push_back((i % 2 == 0 ? 1.0 : -1.0) * (0.5 + 1.0 * uni(rng)));
  }
  const std::vector<EdgeShape> zigzag = turningChain(length, turn, 9.0);
  const std::vector<EdgeShape> hexagon =
      turningChain(std::vector<double>(6, 6.0), std::vector<double>(6, M_PI / 3.0), 5.0);
  for (const auto& [edges, closed] : {std::pair{zigzag, false}, std::pair{hexagon, true}}) {
    const Road road(edges, closed);
    const EveryJunction every(road, edges, closed);
    ASSERT_EQ(every.junctions.size(), closed ? edges.size() : edges.size() - 1);
    int slack_seen = 0;
    for (int i = 0; i < 20000; ++i) {
      const double s = -20.0 + (road.length() + 40.0) * uni(rng);
      const double span = i % 50 == 0 ? 40.0 * uni(rng) : 6.0 * uni(rng);
      ASSERT_EQ(road.junctionSlackAt(s), every.slackAt(s)) << "s " << s;
      const double slack = every.slackOver(s, s + span);
      const Strip strip = road.pavedOver(s, s + span);
      // (The lanes' own strip is 1.75 m either side to the rounding of their geometry.)
      ASSERT_NEAR(strip.left_m, 1.75 + slack, 1e-12) << "s " << s << " span " << span;
      ASSERT_NEAR(strip.right_m, -1.75 - slack, 1e-12) << "s " << s << " span " << span;
      slack_seen += slack > 0.0 ? 1 : 0;
    }
    EXPECT_GT(slack_seen, 2000);  // the junctions' slack is tried, not only the plain road's
  }
}

TEST(VaryingLanes, AMergeNumbersTheAccelerationLaneBelowTheMainLanes) {
  // Main road of 2 lanes (y = 0, 3.5); the merge edge adds an acceleration lane on the right (y = -3.5);
  // then 2 lanes again. The main lanes line up across both junctions: road lanes 1 and 2 throughout, the
  // acceleration lane is road lane 0, and the reference (lane 1, on every edge) is y = 0.
  const Road road({straightEdge("main", 0, 300, {0, 3.5}), straightEdge("merge", 300, 500, {-3.5, 0, 3.5}),
                   straightEdge("after", 500, 800, {0, 3.5})},
                  false);
  EXPECT_EQ(road.laneCount(), 3);
  EXPECT_EQ(road.firstLane(100), 1);
  EXPECT_EQ(road.firstLane(400), 0);
  EXPECT_EQ(road.firstLane(600), 1);
  EXPECT_EQ(road.laneOffset(100, 1), 0.0);
  EXPECT_NEAR(road.laneOffset(400, 0), -3.5, 1e-12);
  EXPECT_NEAR(road.laneOffset(600, 2), 3.5, 1e-12);
  EXPECT_NEAR(road.toWorld(650, 0).position.y(), 0.0, 1e-12);
  EXPECT_NEAR(road.laneRunAhead(350, 0), 150.0, 1e-9);
  EXPECT_EQ(road.laneRunAhead(100, 0), 0.0);  // not begun yet
  // The simulator's indices: lane 0 of "main" is road lane 1.
  EXPECT_EQ(road.simLaneIndex(0, 1), 0);
  EXPECT_EQ(road.simLaneIndex(0, 0), -1);
  EXPECT_EQ(road.simLaneIndex(1, 0), 0);
  EXPECT_EQ(road.laneOfSimIndex(2, 1), 2);
  EXPECT_EQ(road.laneOfSimIndex(2, 2), -1);
}

TEST(VaryingLanes, PavedPiecesCutABodysStretchWhereTheLaneLayoutChanges) {
  const Road road({straightEdge("main", 0, 300, {0, 3.5}), straightEdge("merge", 300, 500, {-3.5, 0, 3.5}),
                   straightEdge("after", 500, 800, {0, 3.5})},
                  false);
  std::array<Road::PavedPiece, 4> pieces{};
  ASSERT_EQ(road.pavedPieces(490, 510, pieces.data(), 4), 2);
  EXPECT_NEAR(pieces[0].s_from, 490, 1e-9);
  EXPECT_NEAR(pieces[0].s_to, 500, 1e-9);
  EXPECT_NEAR(pieces[0].paved.right_m, -5.25, 1e-9);
  EXPECT_NEAR(pieces[1].s_from, 500, 1e-9);
  EXPECT_NEAR(pieces[1].s_to, 510, 1e-9);
  EXPECT_NEAR(pieces[1].paved.right_m, -1.75, 1e-9);
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(pieces[i].paved.left_m, 5.25, 1e-9);
  // Across both changes: three pieces; with room for one, the narrowest strip, pavedOver's.
  EXPECT_EQ(road.pavedPieces(290, 510, pieces.data(), 4), 3);
  ASSERT_EQ(road.pavedPieces(290, 510, pieces.data(), 1), 1);
  EXPECT_NEAR(pieces[0].s_to, 510, 1e-9);
  EXPECT_NEAR(pieces[0].paved.right_m, road.pavedOver(290, 510).right_m, 1e-12);
  EXPECT_NEAR(pieces[0].paved.left_m, road.pavedOver(290, 510).left_m, 1e-12);
  // Within one layout, one piece.
  ASSERT_EQ(road.pavedPieces(350, 360, pieces.data(), 4), 1);
  EXPECT_NEAR(pieces[0].paved.right_m, -5.25, 1e-9);
}

TEST(VaryingLanes, TheReferenceRunsParallelWhereItsLaneIsMissing) {
  // The ego's route from an on-ramp: the ramp's one lane becomes the acceleration lane, which ends. Lanes
  // 0 (ramp, acceleration lane) and 1 (the main road's right lane) each exist on two of three edges: the
  // reference follows lane 0 and goes on at its offset, 3.5 m right of lane 1, where it has ended.
  const Road road({straightEdge("ramp", 0, 300, {-3.5}), straightEdge("merge", 300, 500, {-3.5, 0, 3.5}),
                   straightEdge("after", 500, 800, {0, 3.5})},
                  false);
  EXPECT_EQ(road.laneCount(), 3);
  EXPECT_NEAR(road.length(), 800.0, 1e-9);
  for (double s = 0; s <= 800; s += 10) {
    EXPECT_NEAR(road.toWorld(s, 0).position.y(), -3.5, 1e-12) << "s = " << s;
    EXPECT_NEAR(road.headingAt(s), 0.0, 1e-12);
  }
  EXPECT_NEAR(road.laneOffset(650, 1), 3.5, 1e-12);
  EXPECT_NEAR(road.paved(650).right_m, 1.75, 1e-12);
  EXPECT_NEAR(road.boundary(Vec2(650, -3.5)), 1.75, 1e-9);  // the ended acceleration lane is off the road
}

TEST(VaryingLanes, UnusableLanesKeepTheSimulatorsIndices) {
  // A sidewalk as SUMO's lane 0 is left out: the road's lane 0 is SUMO's lane 1.
  EdgeShape e{"street",
              100.0,
              {LaneShape{3.5, {Vec2(0, 0), Vec2(100, 0)}, 1}, LaneShape{3.5, {Vec2(0, 3.5), Vec2(100, 3.5)}, 2}}};
  const Road road({e}, false);
  EXPECT_EQ(road.laneCount(), 2);
  EXPECT_EQ(road.simLaneIndex(0, 0), 1);
  EXPECT_EQ(road.simLaneIndex(0, 1), 2);
  EXPECT_EQ(road.laneOfSimIndex(0, 0), -1);
  EXPECT_EQ(road.laneOfSimIndex(0, 2), 1);
}

TEST(VaryingLanes, ASharpCornerIsRoundedSoTheFrameCoversTheRoad) {
  // Two 2-lane edges meeting at a right angle (a left turn at a junction without internal lanes). The
  // corner becomes an arc of radius 8 m (the road's 7 m width plus 1 m): curvature stays near 1/8 and the
  // frame inverts across the whole paved strip around the corner.
  EdgeShape south{
      "south", 100.0, {LaneShape{3.5, {Vec2(0, 0), Vec2(100, 0)}}, LaneShape{3.5, {Vec2(0, 3.5), Vec2(96.5, 3.5)}}}};
  EdgeShape north{"north",
                  100.0,
                  {LaneShape{3.5, {Vec2(100, 0), Vec2(100, 100)}}, LaneShape{3.5, {Vec2(96.5, 3.5), Vec2(96.5, 100)}}}};
  const Road road({south, north}, false);
  double max_kappa = 0.0;
  for (double s = 0; s <= road.length(); s += 0.25) max_kappa = std::max(max_kappa, std::abs(road.curvatureAt(s)));
  EXPECT_LT(max_kappa, 1.0 / 7.9);
  EXPECT_GT(max_kappa, 1.0 / 8.6);
  for (double s = 80; s <= 120; s += 0.5) {
    for (double d = -1.75; d <= 5.25; d += 0.5) {
      const Vec2 p = road.toWorld(s, d).position;
      const FrenetPoint f = road.toFrenet(p);
      ASSERT_NEAR(f.s, s, 1e-6) << "s " << s << " d " << d;
      ASSERT_NEAR(f.d, d, 1e-6) << "s " << s << " d " << d;
    }
  }
}

}  // namespace
}  // namespace pfdrive::road
