#pragma once
// Kinematic single-track model, referenced at the rear-axle centre (Rajamani, ch. 2; paper eq. (1)).
//
//   state  x = [pX, pY, psi, vx, delta]   (m, m, rad, m/s, rad)
//   input  u = [a, delta_dot]             (m/s^2, rad/s)
//
//   pX'    = vx cos(psi)
//   pY'    = vx sin(psi)
//   psi'   = vx tan(delta) / wheelbase
//   vx'    = a
//   delta' = delta_dot
//
// Discretised with the inputs held over dt: vx and delta are integrated exactly (they are linear in t),
// and the position moves along the circular arc of the mid-step curvature, so a straight or a constant-
// curvature step is exact. One function `step` serves the plant, the planner rollouts, the NMPC constraints
// and the OMPL propagator; it is templated on the scalar so Eigen's AutoDiff can differentiate it.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "common/lane_math.hpp"
#include "common/lanes.hpp"

namespace pfdrive::model {

inline constexpr int kStateDim = 5;
inline constexpr int kInputDim = 2;

template <typename T>
using StateT = Eigen::Matrix<T, kStateDim, 1>;
template <typename T>
using InputT = Eigen::Matrix<T, kInputDim, 1>;
using State = StateT<double>;
using Input = InputT<double>;

enum StateIndex : int { kPX = 0, kPY = 1, kPsi = 2, kVx = 3, kDelta = 4 };
enum InputIndex : int { kAccel = 0, kSteerRate = 1 };

// Geometry of the ego vehicle. The model's reference point is the rear-axle centre.
struct VehicleGeometry {
  double length_m = 4.5;  // bumper to bumper
  double width_m = 1.8;
  double wheelbase_m = 2.7;      // rear axle to front axle
  double rear_overhang_m = 0.9;  // rear bumper to rear axle

  // Distance from the reference point forward to the centre of the body box [m].
  double centreOffset() const { return 0.5 * length_m - rear_overhang_m; }
  // Distance from the reference point forward to the front bumper [m].
  double frontOffset() const { return length_m - rear_overhang_m; }
};

// Box limits of eq. (2) plus the state limits on delta and vx.
struct VehicleLimits {
  double max_steer_rad = 15.0 * M_PI / 180.0;         // |delta|
  double max_steer_rate_rad_s = 10.5 * M_PI / 180.0;  // |delta_dot|
  double max_accel_mps2 = 3.6;                        // a <= max_accel
  double max_decel_mps2 = 3.6;                        // a >= -max_decel
  double max_speed_mps = 20.0;                        // 0 <= vx <= max_speed
  // |v^2 tan(delta) / wheelbase| <= max_lat_accel: the moderate manoeuvres under which the kinematic model
  // holds (paper, Sec. II). At speed it is the binding steering limit: 5 m/s^2 at 14 m/s allows 3.9 deg.
  double max_lat_accel_mps2 = 5.0;
};

struct VehicleParams {
  VehicleGeometry geometry;
  VehicleLimits limits;
};

// sin(x)/x, smooth at 0.
template <typename T>
T sinc(const T& x) {
  using std::abs;
  using std::sin;
  if (abs(x) < T(1e-4)) {
    return T(1) - x * x / T(6);
  }
  return sin(x) / x;
}

// The distance and the heading change of one step with u = (a, dd) held over dt [s], from speed v and steering
// angle delta, with tan_of the tangent; divided by the wheelbase, or multiplied by its reciprocal where
// `by_reciprocal` (the same to rounding, without a division).
template <typename T, typename Tan>
void arcIncrement(const T& v, const T& delta, const T& a, const T& dd, double dt, double wheelbase_m, Tan tan_of, T* ds,
                  T* dpsi, bool by_reciprocal = false) {
  const T h(dt);
  const T v_mid = v + T(0.5) * h * a;
  const T delta_mid = delta + T(0.5) * h * dd;
  *ds = v_mid * h;  // exact distance for linear vx
  const T turn = *ds * tan_of(delta_mid);
  if (by_reciprocal) {
    *dpsi = turn * T(1.0 / wheelbase_m);
  } else {
    *dpsi = turn / T(wheelbase_m);
  }
}

// One step of the model, the state's components apart, with u = (a, dd) held over dt [s]: over T (double, an
// autodiff scalar) or a SIMD batch of states, whose sinc(x) and the heading's sine and cosine (sincos_of(x, &s,
// &c)) the caller brings. Pure; does not apply limits (see clampInput).
template <typename T, typename Sinc, typename SinCos>
void arcStep(T& px, T& py, T& psi, T& v, T& delta, const T& a, const T& dd, double dt, double wheelbase_m, Sinc sinc_of,
             SinCos sincos_of) {
  using std::tan;
  T ds;
  T dpsi;
  arcIncrement(
      v, delta, a, dd, dt, wheelbase_m, [](const T& x) { return tan(x); }, &ds, &dpsi);
  const T chord = ds * sinc_of(T(0.5) * dpsi);
  T sin_heading;
  T cos_heading;
  sincos_of(psi + T(0.5) * dpsi, &sin_heading, &cos_heading);
  px = px + chord * cos_heading;
  py = py + chord * sin_heading;
  psi = psi + dpsi;
  v = v + T(dt) * a;
  delta = delta + T(dt) * dd;
}

// The same step with the heading psi carried as its cosine and sine (cos_psi, sin_psi): turned by dpsi / 2 to the
// chord's direction and again to the step's end, so that no trigonometric function of psi is computed;
// common/lane_math.hpp's tan, sin and cos of the steering angle and of dpsi / 2. Over a double or a SIMD batch
// (the PF kernel's propagation, planner/pf/pf_lanes_impl.hpp). The same step as arcStep to rounding.
template <typename V>
void arcStepTurning(V& px, V& py, V& cos_psi, V& sin_psi, V& v, V& delta, const V& a, const V& dd, double dt,
                    double wheelbase_m) {
  V ds;
  V dpsi;
  arcIncrement(
      v, delta, a, dd, dt, wheelbase_m, [](const V& x) { return lanes::tanOf(x); }, &ds, &dpsi, true);
  V sin_half;
  V cos_half;
  V sinc_half;
  lanes::sinCosSinc(V(0.5) * dpsi, &sin_half, &cos_half, &sinc_half);
  const V chord = ds * sinc_half;
  const V cos_mid = cos_psi * cos_half - sin_psi * sin_half;
  const V sin_mid = sin_psi * cos_half + cos_psi * sin_half;
  px = px + chord * cos_mid;
  py = py + chord * sin_mid;
  cos_psi = cos_mid * cos_half - sin_mid * sin_half;
  sin_psi = sin_mid * cos_half + cos_mid * sin_half;
  v = v + V(dt) * a;
  delta = delta + V(dt) * dd;
}

// One step of the model with u held over dt [s]. Pure; does not apply limits (see clampInput).
template <typename T>
StateT<T> step(const StateT<T>& x, const InputT<T>& u, double dt, double wheelbase_m) {
  StateT<T> next = x;
  arcStep<T>(
      next[kPX], next[kPY], next[kPsi], next[kVx], next[kDelta], u[kAccel], u[kSteerRate], dt, wheelbase_m,
      [](const T& z) { return sinc<T>(z); },
      [](const T& z, T* s, T* c) {
        using std::cos;
        using std::sin;
        *s = sin(z);
        *c = cos(z);
      });
  return next;
}

inline State step(const State& x, const Input& u, double dt, const VehicleParams& p) {
  return step<double>(x, u, dt, p.geometry.wheelbase_m);
}

// The steering limit at speed v [rad]: max_steer, or less where the lateral-acceleration limit binds. Over a
// double or a SIMD batch (common/lanes.hpp).
template <typename V>
V steerLimitOf(const V& v, const VehicleLimits& limits, double wheelbase_m) {
  using lanes::minV;
  using lanes::select;
  const V v_sq = v * v;
  return select(v_sq <= V(1e-9), V(limits.max_steer_rad),
                minV(V(limits.max_steer_rad), lanes::atanOf(limits.max_lat_accel_mps2 * wheelbase_m / v_sq)));
}
inline double steerLimit(double v, const VehicleLimits& limits, double wheelbase_m) {
  return steerLimitOf(v, limits, wheelbase_m);
}
inline double steerLimit(double v, const VehicleParams& p) { return steerLimit(v, p.limits, p.geometry.wheelbase_m); }

// True where a steering rate dd over dt from delta, at speed v_end, keeps |delta| well below steerLimitOf(v_end)
// at both ends of the step, and |dd| <= max_steer_rate (a NaN is not): there clampInputOf's rate bounds, whatever
// the limit's last bits, hold dd, and the limit need not be computed. Without its division and atan: the reach
// z (both angles' larger, grown by far more than the rounding) is below the limit where z <= 0.5 and v^2
// tan(z) <= a_lat L, and tan(z) <= z + z^3 / 2 for 0 <= z <= 0.5.
template <typename V>
auto steerLimitIsFar(const V& v_end, const V& delta, const V& dd, double dt, const VehicleLimits& limits,
                     double wheelbase_m) {
  using lanes::maxV;
  using std::abs;
  constexpr double kGrow = 1.0 + 1e-6;
  constexpr double kAbsolute = 1e-12;
  constexpr double kShort = 1.0 - 1e-9;
  const V reach = maxV(abs(delta), abs(delta + dd * dt)) * kGrow + kAbsolute;
  const double reach_cap = std::min(0.5, limits.max_steer_rad * kShort);
  const double lateral = limits.max_lat_accel_mps2 * wheelbase_m * kShort;
  return (abs(dd) <= V(limits.max_steer_rate_rad_s)) & (reach <= V(reach_cap)) &
         (v_end * v_end * (reach + 0.5 * (reach * reach * reach)) <= V(lateral));
}

// clampInputOf's steering rate: dd (0 where it is not finite) within the rates that keep |delta| <=
// steerLimitOf(v_end) at the end of the step and |dd| <= max_steer_rate. A delta already beyond the limit is
// steered back as fast as the rate allows. Where steerLimitIsFar, dd itself.
template <typename V>
V steerRateWithinLimit(const V& v_end, const V& delta, const V& dd, double dt, const VehicleLimits& limits,
                       double wheelbase_m) {
  using lanes::clampV;
  using lanes::finiteOr;
  using lanes::maxV;
  using lanes::minV;
  const double inv_dt = 1.0 / dt;
  const V max_steer = steerLimitOf(v_end, limits, wheelbase_m);
  V rate_lo =
      minV(maxV(V(-limits.max_steer_rate_rad_s), (-max_steer - delta) * inv_dt), V(limits.max_steer_rate_rad_s));
  const V rate_hi = maxV(rate_lo, minV(V(limits.max_steer_rate_rad_s), (max_steer - delta) * inv_dt));
  rate_lo = minV(rate_lo, rate_hi);
  return clampV(finiteOr(dd, V(0.0)), rate_lo, rate_hi);
}

// Projects u onto the admissible set over one step from x: the box (2), and the rates that keep
// |delta| <= steerLimit(v) and 0 <= vx <= max_speed at the end of the step. Non-finite entries become 0.
Input clampInput(const State& x, const Input& u, double dt, const VehicleParams& p);
// The same for dt > 0, the components apart, over a double or a SIMD batch: the input (*a, *dd) from speed v and
// steering angle delta.
template <typename V>
void clampInputOf(const V& v, const V& delta, V* a, V* dd, double dt, const VehicleLimits& limits, double wheelbase_m) {
  using lanes::all;
  using lanes::clampV;
  using lanes::finiteOr;
  using lanes::maxV;
  using lanes::minV;
  const V zero(0.0);
  // Keep vx in [0, max_speed] and delta in [-max_steer, max_steer] at the end of the step. A state already
  // outside a limit is steered back as fast as the box allows: the raised lower bounds are capped at the box's
  // upper limits (else v < 0 or delta < -max would demand more than the box).
  // -v / dt shortened by an ulp or two: rounding cannot take v + a dt below 0.
  constexpr double kShorter = 1.0 - 0x1p-52;
  const double inv_dt = 1.0 / dt;
  V a_lo = minV(maxV(V(-limits.max_decel_mps2), lanes::negV(v) * (inv_dt * kShorter)), V(limits.max_accel_mps2));
  V a_hi = maxV(a_lo, minV(V(limits.max_accel_mps2), (limits.max_speed_mps - v) * inv_dt));
  // The steering limit at the speed the step ends with at the most (the tighter one).
  const V a_req = clampV(finiteOr(*a, zero), a_lo, a_hi);
  const V v_end = maxV(v, v + a_req * dt);
  if (!all(steerLimitIsFar(v_end, delta, *dd, dt, limits, wheelbase_m))) {
    *dd = steerRateWithinLimit(v_end, delta, *dd, dt, limits, wheelbase_m);
  }
  a_lo = minV(a_lo, a_hi);
  *a = clampV(finiteOr(*a, zero), a_lo, a_hi);
}

// True when every entry of x is finite and x is within the state limits (with a small tolerance).
bool isAdmissible(const State& x, const VehicleParams& p);

// Yaw rate [rad/s] of state x.
inline double yawRate(const State& x, const VehicleGeometry& g) { return x[kVx] * std::tan(x[kDelta]) / g.wheelbase_m; }

}  // namespace pfdrive::model
