// Oriented boxes: corners, inflation, overlap (separating axis) and distance.
#include "geometry/box.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace pfdrive::geometry {
namespace {

constexpr double kTol = 1e-12;

OrientedBox box(double x, double y, double heading, double half_length, double half_width) {
  OrientedBox b;
  b.centre = Vec2(x, y);
  b.heading_rad = heading;
  b.half_length_m = half_length;
  b.half_width_m = half_width;
  return b;
}

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_NEAR(wrapAngle(0.0), 0.0, kTol);
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, kTol);  // 270 deg = -90 deg
  EXPECT_NEAR(wrapAngle(-3 * M_PI / 2), M_PI / 2, kTol);
  EXPECT_NEAR(wrapAngle(7 * M_PI + 0.1), -M_PI + 0.1, 1e-12);  // 7 pi = pi (mod 2 pi)
  // (-pi, pi]: +pi stays, -pi becomes +pi
  EXPECT_DOUBLE_EQ(wrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrapAngle(-M_PI), M_PI);
}

TEST(OrientedBox, CornersCounterClockwiseFromFrontLeft) {
  // heading 90 deg (north), 2 x 1 half extents at (10, 0): front is +y, left is -x
  const auto c = box(10, 0, M_PI / 2, 2, 1).corners();
  EXPECT_NEAR(c[0].x(), 9.0, kTol);  // FL = (10 - 1, 0 + 2)
  EXPECT_NEAR(c[0].y(), 2.0, kTol);
  EXPECT_NEAR(c[1].x(), 9.0, kTol);  // RL = (9, -2)
  EXPECT_NEAR(c[1].y(), -2.0, kTol);
  EXPECT_NEAR(c[2].x(), 11.0, kTol);  // RR = (11, -2)
  EXPECT_NEAR(c[2].y(), -2.0, kTol);
  EXPECT_NEAR(c[3].x(), 11.0, kTol);  // FR = (11, 2)
  EXPECT_NEAR(c[3].y(), 2.0, kTol);
  // counter-clockwise: positive signed area (shoelace) = 4 * 2 = 8
  double area2 = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Vec2& p = c[i];
    const Vec2& q = c[(i + 1) % 4];
    area2 += p.x() * q.y() - p.y() * q.x();
  }
  EXPECT_NEAR(0.5 * area2, 8.0, 1e-9);
}

TEST(OrientedBox, InflatedGrowsEverySide) {
  const OrientedBox b = box(1, 2, 0.3, 2.25, 0.9).inflated(0.5);
  EXPECT_DOUBLE_EQ(b.half_length_m, 2.75);
  EXPECT_DOUBLE_EQ(b.half_width_m, 1.4);
  EXPECT_DOUBLE_EQ(b.heading_rad, 0.3);
  EXPECT_EQ(b.centre, Vec2(1, 2));
}

TEST(Overlaps, AxisAlignedSeparatedAndOverlapping) {
  const OrientedBox a = box(0, 0, 0, 2, 1);
  EXPECT_TRUE(overlaps(a, box(3, 0, 0, 2, 1)));      // x-extents [-2, 2] and [1, 5] intersect
  EXPECT_FALSE(overlaps(a, box(4.5, 0, 0, 2, 1)));   // [2.5, 6.5]: 0.5 m gap
  EXPECT_FALSE(overlaps(a, box(0, 2.5, 0, 2, 1)));   // y-extents [-1, 1] and [1.5, 3.5]
  EXPECT_TRUE(overlaps(a, box(0, 0, 0, 0.5, 0.5)));  // contained
}

TEST(Overlaps, TouchingCountsAsOverlap) {
  // [-2, 2] and [2, 6]: they share the edge x = 2
  EXPECT_TRUE(overlaps(box(0, 0, 0, 2, 1), box(4, 0, 0, 2, 1)));
  // corner to corner at (2, 1)
  EXPECT_TRUE(overlaps(box(0, 0, 0, 2, 1), box(4, 2, 0, 2, 1)));
}

TEST(Overlaps, RotatedBoxesSeparatedOnlyByADiagonalAxis) {
  // A 2 x 2 square at the origin and a square rotated 45 deg at (2.3, 2.3), half side 1. Their
  // axis-aligned bounding boxes overlap (the diamond reaches down to 2.3 - sqrt(2) = 0.886 < 1 in x and
  // y), but along the diagonal the square reaches sqrt(2) = 1.414 and the diamond's near side is at
  // |(2.3, 2.3)| - 1 = 2.253: separated by its own axis.
  const OrientedBox a = box(0, 0, 0, 1, 1);
  EXPECT_FALSE(overlaps(a, box(2.3, 2.3, M_PI / 4, 1, 1)));
  // Moved in to (1.6, 1.6): the near side at 2.263 - 1 = 1.263 < 1.414: overlap.
  EXPECT_TRUE(overlaps(a, box(1.6, 1.6, M_PI / 4, 1, 1)));
  // Symmetric
  EXPECT_EQ(overlaps(box(2.3, 2.3, M_PI / 4, 1, 1), a), false);
}

TEST(Overlaps, CarsSideBySideInAdjacentLanesDoNotOverlap) {
  // two 4.5 x 1.8 cars 3.5 m apart, both heading 30 deg: the lateral gap is 3.5 - 1.8 = 1.7 m
  const double h = M_PI / 6;
  const Vec2 left(-std::sin(h), std::cos(h));
  const OrientedBox a = box(10, 5, h, 2.25, 0.9);
  OrientedBox b = a;
  b.centre += 3.5 * left;
  EXPECT_FALSE(overlaps(a, b));
  EXPECT_NEAR(distance(a, b), 1.7, 1e-12);
  b.centre = a.centre + 1.7 * left;  // 1.7 < 1.8: overlap
  EXPECT_TRUE(overlaps(a, b));
  EXPECT_EQ(distance(a, b), 0.0);
}

TEST(Distance, AxisAlignedThreeMetresApart) {
  // x-extents [-2, 2] and [5, 9]: 3 m between the facing sides
  EXPECT_NEAR(distance(box(0, 0, 0, 2, 1), box(7, 0, 0, 2, 1)), 3.0, kTol);
  // offset diagonally by 3 m in x and 4 m in y between the nearest corners: 5 m
  EXPECT_NEAR(distance(box(0, 0, 0, 2, 1), box(7, 6, 0, 2, 1)), 5.0, kTol);
}

TEST(Distance, RotatedCornerToSide) {
  // the diamond at (4, 0) rotated 45 deg with half side 1 points its corner at (4 - sqrt(2), 0) towards
  // the square's side x = 1: distance 3 - sqrt(2) = 1.5858
  EXPECT_NEAR(distance(box(0, 0, 0, 1, 1), box(4, 0, M_PI / 4, 1, 1)), 3.0 - std::sqrt(2.0), 1e-12);
  // and the other way round (the corner is the first box's)
  EXPECT_NEAR(distance(box(4, 0, M_PI / 4, 1, 1), box(0, 0, 0, 1, 1)), 3.0 - std::sqrt(2.0), 1e-12);
}

TEST(Distance, ZeroWhenOverlapping) { EXPECT_EQ(distance(box(0, 0, 0.4, 2, 1), box(1, 0.5, -0.3, 2, 1)), 0.0); }

TEST(PointSegmentDistance, InteriorEndsAndDegenerate) {
  const Vec2 a(0, 0);
  const Vec2 b(4, 0);
  EXPECT_NEAR(pointSegmentDistance(Vec2(2, 3), a, b), 3.0, kTol);    // foot inside
  EXPECT_NEAR(pointSegmentDistance(Vec2(7, 4), a, b), 5.0, kTol);    // beyond b: |(3, 4)|
  EXPECT_NEAR(pointSegmentDistance(Vec2(-3, -4), a, b), 5.0, kTol);  // before a
  EXPECT_NEAR(pointSegmentDistance(Vec2(3, 4), a, a), 5.0, kTol);    // zero-length segment
}

}  // namespace
}  // namespace pfdrive::geometry
