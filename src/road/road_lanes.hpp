#pragma once
// The road's look-ups that the PF kernel makes for every particle, over a double or a SIMD batch of points
// (common/lanes.hpp): the Frenet point of p in one cell of the reference line (Road::solveInCell), and the
// curvature at an offset (Road::curvatureAtOffset). Over a double they are those functions.
#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

#include "common/lanes.hpp"

namespace pfdrive::road {

// A segment's cell: p = a + t e + d n(t) with n(t) ~ na + t dn for t in [0, 1], s = s0 + t len.
template <typename V>
struct CellFrameOf {
  V ax, ay, ex, ey, nax, nay, dnx, dny, s0, len;
};

// The cells of the reference line, field by field (Road::cellTable): what the cell search's first test
// (Road::cellOf) and the Frenet solve read of each segment, for a batch of points in different cells.
struct CellTable {
  enum Field : int {
    kAx,  // CellFrameOf's ten fields first, in its order
    kAy,
    kEx,
    kEy,
    kNax,
    kNay,
    kDnx,
    kDny,
    kS0,
    kLen,
    kBx,  // the segment's end point b = a + e
    kBy,
    kNbx,  // the unit normal at b
    kNby,
    kDirx,  // the unit direction e / len
    kDiry,
    kFieldCount
  };
  const double* data = nullptr;  // [f * count + i]
  int count = 0;
  const double* operator[](Field f) const { return data + static_cast<std::size_t>(f) * count; }
};

template <typename V>
struct FrenetOf {
  V s, d, nx, ny;
};

// Road::cellOf from a hint accepts the hinted cell at once where it holds p and p lies within this of its segment
// [m^2].
inline constexpr double kCellHintFarSq = 10.0 * 10.0;

// A cell's fields (CellTable) for a point or a batch of them: the frame of the solve, and what the cell test reads.
template <typename V>
struct CellOf {
  CellFrameOf<V> frame;
  V bx, by, nbx, nby, dirx, diry;
};

// Where the point (px, py) lies against cell g, as Road::cellOf tests it from a hint: behind the normal line at the
// segment's start (cross(p - a, na) < 0), ahead of the one at its end (cross(p - b, nb) > 0), and farther than
// kCellHintFarSq from the segment. Over a double or a batch (then each a mask).
template <typename V>
struct CellTestOf {
  decltype(V(0.0) < V(0.0)) behind, ahead, far;
  // The cell holds the point, near enough: cellOf from this hint returns it.
  auto holds() const { return !(behind | ahead | far); }
};
template <typename V>
CellTestOf<V> cellTest(const V& px, const V& py, const CellOf<V>& g) {
  using pfdrive::lanes::clampV;
  const V qx = px - g.frame.ax;
  const V qy = py - g.frame.ay;
  const V bx = px - g.bx;
  const V by = py - g.by;
  const V u = clampV(qx * g.dirx + qy * g.diry, V(0.0), g.frame.len);
  const V ex = qx - u * g.dirx;
  const V ey = qy - u * g.diry;
  const auto behind = qx * g.frame.nay - qy * g.frame.nax < V(0.0);
  const auto ahead = bx * g.nby - by * g.nbx > V(0.0);
  const auto far = ex * ex + ey * ey > V(kCellHintFarSq);
  return {behind, ahead, far};
}

// Solves cross(q - t e, na + t dn) = 0 for t, the quadratic A t^2 + B t + C = 0, with f(0) = C >= 0 >= f(1)
// inside the cell: one root in [0, 1]. Outside (beyond the ends of an open road) t is clamped. On a closed
// road of length `length` s is wrapped below it.
template <typename V>
FrenetOf<V> solveInCellFrame(const V& px, const V& py, const CellFrameOf<V>& g, bool closed, double length) {
  using pfdrive::lanes::clampV;
  using pfdrive::lanes::maxV;
  using pfdrive::lanes::select;
  using std::copysign;
  using std::sqrt;
  const V zero(0.0);
  const V one(1.0);
  const V qx = px - g.ax;
  const V qy = py - g.ay;
  const V qa = -(g.ex * g.dny - g.ey * g.dnx);
  const V qb = (qx * g.dny - qy * g.dnx) - (g.ex * g.nay - g.ey * g.nax);
  const V qc = qx * g.nay - qy * g.nax;
  // Numerically stable roots: r1 = h / A, r2 = C / h with h = -(B + sign(B) sqrt(disc)) / 2. On a straight
  // segment A = 0 and r2 = -C / B is the plain projection.
  const V disc = maxV(zero, qb * qb - 4.0 * qa * qc);
  const V h = -0.5 * (qb + copysign(sqrt(disc), qb));
  const V r2 = qc / h;
  const V r1 = select(qa != zero, h / qa, r2);
  const V out1 = select(r1 < zero, -r1, select(r1 > one, r1 - 1.0, zero));
  const V out2 = select(r2 < zero, -r2, select(r2 > one, r2 - 1.0, zero));
  const V t = clampV(select(h != zero, select(out1 < out2, r1, r2), zero), zero, one);
  const V fx = g.ax + t * g.ex;
  const V fy = g.ay + t * g.ey;
  // The normal at t, normalised (left alone when zero).
  const V mx = g.nax + t * g.dnx;
  const V my = g.nay + t * g.dny;
  const V m2 = mx * mx + my * my;
  const V inv = 1.0 / sqrt(m2);
  const V nx = select(m2 > zero, mx * inv, mx);
  const V ny = select(m2 > zero, my * inv, my);
  V s = g.s0 + t * g.len;
  if (closed) s = select(s >= V(length), s - length, s);
  return {s, (px - fx) * nx + (py - fy) * ny, nx, ny};
}

// What Road::curvatureAtOffset reads: the smoothed curvature sampled every `step` of s, on a closed road of
// `length` or an open one.
struct CurvatureGrid {
  const double* kappa = nullptr;
  int size = 0;
  double step = 1.0;
  bool closed = false;
  double length = 0.0;
};

// Road::wrap.
template <typename V>
V wrapOf(const V& s, bool closed, double length) {
  using pfdrive::lanes::all;
  using pfdrive::lanes::clampV;
  using pfdrive::lanes::select;
  using std::fmod;
  const V len(length);
  if (!closed) return clampV(s, V(0.0), len);
  const V zero(0.0);
  if (all(s >= zero && s < len)) return s;  // what fmod gives, without its division
  V r = fmod(s, len);
  r = select(r < zero, r + length, r);
  r = select(r >= len, zero, r);  // -tiny + length rounds to length
  return select(s >= zero && s < len, s, r);
}

// Road::deltaS: signed s_to - s_from, the shortest way round on a closed road.
template <typename V>
V deltaSOf(const V& s_to, const V& s_from, bool closed, double length) {
  using pfdrive::lanes::select;
  using std::remainder;
  const V ds = s_to - s_from;
  if (!closed) return ds;
  // Both are usually within [0, length): one correction at most, no division.
  const double half = 0.5 * length;
  if constexpr (std::is_same_v<V, double>) {
    if (ds > -half && ds <= half) return ds;
    if (ds > half && ds <= length + half) return ds - length;
    if (ds > -length - half && ds <= -half) return ds + length;
    return remainder(ds, length);
  } else {
    const auto mid = ds > V(-half) && ds <= V(half);
    const auto above = ds > V(half) && ds <= V(length + half);
    const auto below = ds > V(-length - half) && ds <= V(-half);
    using pfdrive::lanes::all;
    const V near = select(mid, ds, select(above, ds - length, ds + length));
    // remainder's division only where some lane needs it.
    const auto one_round = mid || above || below;
    return all(one_round) ? near : select(one_round, near, remainder(ds, V(length)));
  }
}

// How the grid is indexed: at j = clamp(int(x), 0, last) as a double and as an index, and gathered at an index.
// This one for a double; the PF kernel's SIMD builds bring their own (planner/pf/pf_lanes_impl.hpp).
struct ScalarGridIndex {
  static std::pair<double, int> split(double x, int last) {
    const int j = std::clamp(static_cast<int>(x), 0, last);
    return {static_cast<double>(j), j};
  }
  static double gather(const double* base, int j) { return base[j]; }
  struct Near {};
  static Near near(int /*j*/, int /*count*/) { return {}; }
  static double gatherAt(const double* base, int j, Near /*plan*/) { return base[j]; }
  // base[j] and base[j + 1], for j <= last of an array of last + 2.
  static std::pair<double, double> gatherPair(const double* base, int j, int /*last*/) {
    return {base[j], base[j + 1]};
  }
};

// Road::curvatureAt and Road::curvatureAtOffset.
template <typename V, typename Index = ScalarGridIndex>
V curvatureAtOf(const V& s, const CurvatureGrid& g) {
  using pfdrive::lanes::clampV;
  const V x = wrapOf(s, g.closed, g.length) * (1.0 / g.step);
  const auto [jv, j] = Index::split(x, g.size - 2);
  const V f = clampV(x - jv, V(0.0), V(1.0));
  const auto [k0, k1] = Index::gatherPair(g.kappa, j, g.size - 2);
  return (1.0 - f) * k0 + f * k1;
}
// 1 - kappa d, the ratio of arc lengths at offset d to the reference line's, kept above a tenth.
template <typename V>
V offsetScaleOf(const V& kappa, const V& d) {
  using pfdrive::lanes::maxV;
  return maxV(V(0.1), 1.0 - kappa * d);
}
template <typename V, typename Index = ScalarGridIndex>
V curvatureAtOffsetOf(const V& s, const V& d, const CurvatureGrid& g) {
  const V kappa = curvatureAtOf<V, Index>(s, g);
  return kappa / offsetScaleOf(kappa, d);
}

}  // namespace pfdrive::road
