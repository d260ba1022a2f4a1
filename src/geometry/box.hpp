#pragma once
// Planar geometry shared by the road, the prediction, the planners and the evaluation:
// oriented rectangles, their corners, overlap (separating axis) and box-to-box distance.
#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Core>

namespace pfdrive::geometry {

using Vec2 = Eigen::Vector2d;

// Wraps an angle to (-pi, pi].
double wrapAngle(double a);

// A rectangle of half-extents (half_length along heading, half_width across it) around `centre`.
struct OrientedBox {
  Vec2 centre = Vec2::Zero();
  double heading_rad = 0.0;  // world frame, counter-clockwise from +x
  double half_length_m = 0.0;
  double half_width_m = 0.0;

  // Corners counter-clockwise starting at front-left: FL, RL, RR, FR.
  std::array<Vec2, 4> corners() const;
  // The same box grown by `margin_m` on every side.
  OrientedBox inflated(double margin_m) const {
    OrientedBox b = *this;
    b.half_length_m = std::max(0.0, half_length_m + margin_m);
    b.half_width_m = std::max(0.0, half_width_m + margin_m);
    return b;
  }
  // The unit vector along its heading: (cos, sin).
  Vec2 forward() const { return {std::cos(heading_rad), std::sin(heading_rad)}; }
};

// True when the two boxes share at least one point (separating-axis test).
bool overlaps(const OrientedBox& a, const OrientedBox& b);
// The same with each box's forward() given (the PF kernel tests one particle against several OVs, and every
// particle against the same OV).
bool overlaps(const OrientedBox& a, const Vec2& a_forward, const OrientedBox& b, const Vec2& b_forward);

// Euclidean distance between the two boxes [m]; 0 when they overlap.
double distance(const OrientedBox& a, const OrientedBox& b);

// Distance from point p to segment [a, b] [m].
double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace pfdrive::geometry
