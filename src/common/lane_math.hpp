#pragma once
// sin, cos, tan and atan written once for one double and for a SIMD batch of doubles (common/lanes.hpp), as the
// polynomial and rational kernels of Cephes (S. L. Moshier) on the ranges the PF kernel's arguments keep to: a
// steering angle of at most 45 degrees, half the heading change of one step, an arctangent's argument of at most
// tan(33 deg). On those ranges they skip the range reduction of the general functions (xsimd's and libm's)
// and its quadrant selects. A lane outside its range takes the general function instead (over a batch only when
// some lane is outside it), so that every lane's result depends on its argument alone: the same bits whatever
// the batch's width, and over a double the same bits as over a batch. Each is within 2 ulp of libm on its range
// (test_lane_math.cpp).
#include <cmath>

#include "common/lanes.hpp"

namespace pfdrive::lanes {

namespace cephes {
inline constexpr double kPiOver2 = 1.57079632679489661923;
inline constexpr double kPiOver4 = 0.78539816339744830962;
inline constexpr double kTan3PiOver8 = 2.41421356237309504880;
inline constexpr double kMoreBits = 6.123233995736765886130e-17;  // pi/2 - kPiOver2

// x + x^3 P(x^2) = sin(x) on [-pi/4, pi/4] (sin.c's sincof); 1 + x^2 P(x^2) is sin(x) / x.
template <typename V>
V sinPoly(const V& z) {
  return ((((1.58962301576546568060e-10 * z - 2.50507477628578072866e-8) * z + 2.75573136213857245213e-6) * z -
           1.98412698295895385996e-4) *
              z +
          8.33333333332211858878e-3) *
             z -
         1.66666666666666307295e-1;
}
// 1 - x^2 / 2 + x^4 Q(x^2) = cos(x) on [-pi/4, pi/4] (coscof).
template <typename V>
V cosPoly(const V& z) {
  return ((((-1.13585365213876817300e-11 * z + 2.08757008419747316778e-9) * z - 2.75573141792967388112e-7) * z +
           2.48015872888517045348e-5) *
              z -
          1.38888888888730564116e-3) *
             z +
         4.16666666666665929218e-2;
}
// tan(x) = x + x^3 P(x^2) / Q(x^2) on [-pi/4, pi/4] (tan.c).
template <typename V>
V tanRational(const V& x) {
  const V z = x * x;
  const V p = ((-1.30936939181383777646e4 * z + 1.15351664838587416140e6) * z - 1.79565251976484877988e7) * z;
  const V q = (((z + 1.36812963470692954678e4) * z - 1.32089234440210967447e6) * z + 2.50083801823357915839e7) * z -
              5.38695755929454629881e7;
  return x + x * (p / q);
}
// atan(x) = x + x^3 P(x^2) / Q(x^2) on [0, 0.66] (atan.c).
template <typename V>
V atanRational(const V& x) {
  const V z = x * x;
  const V p = (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z - 7.500855792314704667340e1) * z -
               1.228866684490136173410e2) *
                  z -
              6.485021904942025371773e1;
  const V q = ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z + 4.328810604912902668951e2) * z +
               4.853903996359136964868e2) *
                  z +
              1.945506571482613964425e2;
  return x + x * (z * p / q);
}
}  // namespace cephes

// sin(h), cos(h) and sin(h) / h (1 at h = 0).
template <typename V>
void sinCosSinc(const V& h, V* s, V* c, V* sinc) {
  using std::abs;
  using std::cos;
  using std::sin;
  const V z = h * h;
  const V sinc_poly = 1.0 + z * cephes::sinPoly(z);
  V sv = h * sinc_poly;
  V cv = 1.0 - 0.5 * z + z * z * cephes::cosPoly(z);
  V sincv = sinc_poly;
  const auto outside = !(abs(h) <= V(cephes::kPiOver4));
  if (any(outside)) {
    const V s_general = sin(h);
    sv = select(outside, s_general, sv);
    cv = select(outside, cos(h), cv);
    sincv = select(outside, s_general / h, sincv);
  }
  *s = sv;
  *c = cv;
  *sinc = sincv;
}

// tan(x).
template <typename V>
V tanOf(const V& x) {
  using std::abs;
  using std::tan;
  const V t = cephes::tanRational(x);
  const auto outside = !(abs(x) <= V(cephes::kPiOver4));
  return any(outside) ? select(outside, tan(x), t) : t;
}

// atan(x), for every x (Cephes's three ranges; the two outer ones only where some lane is in them).
template <typename V>
V atanOf(const V& x) {
  using std::abs;
  const V ax = abs(x);
  V r = cephes::atanRational(ax);
  const auto mid = ax > V(0.66);
  if (any(mid)) {
    const auto far = ax > V(cephes::kTan3PiOver8);
    const V reduced = select(far, negV(1.0 / ax), (ax - 1.0) / (ax + 1.0));
    const V base = select(far, V(cephes::kPiOver2), V(cephes::kPiOver4));
    const V more = select(far, V(cephes::kMoreBits), V(0.5 * cephes::kMoreBits));
    r = select(mid, base + (cephes::atanRational(reduced) + more), r);
  }
  return select(x < V(0.0), negV(r), r);
}

}  // namespace pfdrive::lanes
