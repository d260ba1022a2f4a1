#pragma once
// The Frenet point of p in one cell of the road's reference line (road.cpp, Road::solveInCell), over a double
// or a SIMD batch of points (common/lanes.hpp): the PF kernel solves all its particles at once in their cells.
#include <cmath>

#include "common/lanes.hpp"

namespace pfdrive::road {

// A segment's cell: p = a + t e + d n(t) with n(t) ~ na + t dn for t in [0, 1], s = s0 + t len.
template <typename V>
struct CellFrameOf {
  V ax, ay, ex, ey, nax, nay, dnx, dny, s0, len;
};

template <typename V>
struct FrenetOf {
  V s, d, nx, ny;
};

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
  // The normal at t, normalised as Eigen's normalized() does (left alone when zero).
  const V mx = g.nax + t * g.dnx;
  const V my = g.nay + t * g.dny;
  const V m2 = mx * mx + my * my;
  const V inv = sqrt(m2);
  const V nx = select(m2 > zero, mx / inv, mx);
  const V ny = select(m2 > zero, my / inv, my);
  V s = g.s0 + t * g.len;
  if (closed) s = select(s >= V(length), s - length, s);
  return {s, (px - fx) * nx + (py - fy) * ny, nx, ny};
}

}  // namespace pfdrive::road
