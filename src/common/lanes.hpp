#pragma once
// Arithmetic written once for one double and for a SIMD batch of doubles (xsimd::batch<double, Arch>).
//
// min, max and clamp are std::min, std::max and std::clamp exactly (the same operand chosen on ties, signed
// zeros and NaN), so that code over doubles gives the bits it gave with the std functions. The functions of a
// batch come from xsimd and are found by argument-dependent lookup, select and sincos too; those of a double
// from <cmath> and from here:
//   using std::sqrt; using pfdrive::lanes::select; ... sqrt(x), select(c, a, b)
// in a template over V picks the right one. This header needs no xsimd: the code that instantiates a template
// over a batch includes it (planner/pf/pf_lanes_impl.hpp). Over a batch, the arithmetic has no fused multiply-add (the
// translation units that instantiate it enable no FMA), so that every instruction set gives the same bits.
#include <cmath>

namespace pfdrive::lanes {

inline double select(bool c, double a, double b) { return c ? a : b; }
// True when the condition holds in every lane (xsimd::all over a batch's mask).
inline bool all(bool c) { return c; }
// True when it holds in some lane (xsimd::any).
inline bool any(bool c) { return c; }

// How minV and maxV compute over V: by select, or by an instruction with the same choice
// (planner/pf/pf_lanes_impl.hpp specialises it for xsimd's batches).
template <typename V>
struct MinMaxOf {
  static V min(const V& a, const V& b) { return select(b < a, b, a); }
  static V max(const V& a, const V& b) { return select(a < b, b, a); }
};
template <typename V>
V minV(const V& a, const V& b) {
  return MinMaxOf<V>::min(a, b);
}
template <typename V>
V maxV(const V& a, const V& b) {
  return MinMaxOf<V>::max(a, b);
}
template <typename V>
V clampV(const V& x, const V& lo, const V& hi) {
  return select(x < lo, lo, minV(x, hi));
}
// x where it is finite, else `fallback`.
template <typename V>
V finiteOr(const V& x, const V& fallback) {
  return select((x - x) == V(0.0), x, fallback);
}

// -x, with the sign of a zero flipped as well. Over a batch, xsimd's unary minus is 0 - x for AVX-512 (+0 for
// x = 0) and a flip of the sign bit for SSE2 and AVX2 (-0): this is the sign flip for every build.
inline double negV(double x) { return -x; }
template <typename B>
B negV(const B& x) {
  return x ^ B(-0.0);
}

// (x / sigma)^2: a requirement's term of a Mahalanobis distance with a diagonal covariance (x times 1 / sigma: no
// division of each lane).
template <typename V>
V squaredOver(const V& x, double sigma) {
  const V r = x * (1.0 / sigma);
  return r * r;
}

inline void sincosV(double x, double* s, double* c) {
  *s = std::sin(x);
  *c = std::cos(x);
}
template <typename B>
void sincosV(const B& x, B* s, B* c) {
  const auto r = sincos(x);  // xsimd's, by argument-dependent lookup
  *s = r.first;
  *c = r.second;
}

// Loads and stores of `width` consecutive doubles.
template <typename V>
struct Io;
template <>
struct Io<double> {
  static constexpr int width = 1;
  static double load(const double* p) { return *p; }
  static void store(double* p, double v) { *p = v; }
};

}  // namespace pfdrive::lanes
