#pragma once
// Planar geometry shared by the road, the prediction, the planners and the evaluation:
// oriented rectangles, their corners, overlap (separating axis) and box-to-box distance.
#include <algorithm>
#include <array>
#include <cmath>
#include <type_traits>

#include <Eigen/Core>

#include "common/lanes.hpp"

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

// The same for box a (centre (ax, ay), unit forward (fx, fy), half extents) and box b, over a double or a SIMD batch
// of boxes a (common/lanes.hpp, the PF kernel's particles): true, or the mask, where they share a point. overlaps is
// this over a double.
template <typename V>
auto overlapsOf(const V& ax, const V& ay, const V& fx, const V& fy, double a_half_length, double a_half_width,
                double bx, double by, double bfx, double bfy, double b_half_length, double b_half_width) {
  using std::abs;
  // Separating-axis theorem: two convex polygons are disjoint iff their projections are disjoint on one of the
  // edge normals; for two rectangles those are the four box axes. Touching (equal) counts as overlap.
  const V lx = lanes::negV(fy);
  const V& ly = fx;
  const double blx = -bfy;
  const double bly = bfx;
  const V cx = bx - ax;
  const V cy = by - ay;
  const auto apart = [&](const V& ux, const V& uy) {
    const V radius_a = a_half_length * abs(fx * ux + fy * uy) + a_half_width * abs(lx * ux + ly * uy);
    const V radius_b = b_half_length * abs(bfx * ux + bfy * uy) + b_half_width * abs(blx * ux + bly * uy);
    return abs(cx * ux + cy * uy) - radius_a - radius_b > V(0.0);
  };
  if constexpr (std::is_same_v<V, double>) {
    return !(apart(fx, fy) || apart(lx, ly) || apart(bfx, bfy) || apart(blx, bly));
  } else {
    return !(apart(fx, fy) | apart(lx, ly) | apart(V(bfx), V(bfy)) | apart(V(blx), V(bly)));
  }
}
// Euclidean distance between the two boxes [m]; 0 when they overlap.
double distance(const OrientedBox& a, const OrientedBox& b);

// Distance from point p to segment [a, b] [m].
double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b);

}  // namespace pfdrive::geometry
