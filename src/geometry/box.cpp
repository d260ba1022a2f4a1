#include "geometry/box.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pfdrive::geometry {

double wrapAngle(double a) {
  // The common case, a within one turn of the interval, without a division.
  if (a > -M_PI && a <= M_PI) return a;
  if (a > M_PI && a <= 3.0 * M_PI) return a - 2.0 * M_PI;
  if (a > -3.0 * M_PI && a <= -M_PI) return a + 2.0 * M_PI;
  // std::remainder gives [-pi, pi]; the half-open interval keeps +pi and maps -pi onto it.
  double r = std::remainder(a, 2.0 * M_PI);
  if (r <= -M_PI) {
    r += 2.0 * M_PI;
  }
  return r;
}

std::array<Vec2, 4> OrientedBox::corners() const {
  const Vec2 f = forward() * half_length_m;
  const Vec2 l = Vec2(-std::sin(heading_rad), std::cos(heading_rad)) * half_width_m;
  return {centre + f + l, centre - f + l, centre - f - l, centre + f - l};
}

bool overlaps(const OrientedBox& a, const OrientedBox& b) { return overlaps(a, a.forward(), b, b.forward()); }

bool overlaps(const OrientedBox& a, const Vec2& fa, const OrientedBox& b, const Vec2& fb) {
  return overlapsOf<double>(a.centre.x(), a.centre.y(), fa.x(), fa.y(), a.half_length_m, a.half_width_m, b.centre.x(),
                            b.centre.y(), fb.x(), fb.y(), b.half_length_m, b.half_width_m);
}

double distance(const OrientedBox& a, const OrientedBox& b) {
  if (overlaps(a, b)) {
    return 0.0;
  }
  // For disjoint convex polygons the closest pair always involves a vertex of one of them.
  const auto ca = a.corners();
  const auto cb = b.corners();
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      best = std::min(best, pointSegmentDistance(ca[i], cb[j], cb[(j + 1) % 4]));
      best = std::min(best, pointSegmentDistance(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return best;
}

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 e = b - a;
  const double len2 = e.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * e)).norm();
}

}  // namespace pfdrive::geometry
