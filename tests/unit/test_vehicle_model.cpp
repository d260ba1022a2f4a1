// Kinematic single-track model: the discrete step and the input projection.
#include "model/vehicle_model.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace pfdrive::model {
namespace {

constexpr double kTol = 1e-12;

State makeState(double x, double y, double psi, double v, double delta) {
  State s;
  s << x, y, psi, v, delta;
  return s;
}

Input makeInput(double a, double rate) {
  Input u;
  u << a, rate;
  return u;
}

TEST(VehicleModelStep, StraightLineAtConstantSpeed) {
  // straight at 10 m/s for 0.5 s: x = 5 m, nothing else changes
  const State x = makeState(0, 0, 0, 10, 0);
  const State next = step(x, makeInput(0, 0), 0.5, VehicleParams{});
  EXPECT_NEAR(next[kPX], 5.0, kTol);
  EXPECT_NEAR(next[kPY], 0.0, kTol);
  EXPECT_NEAR(next[kPsi], 0.0, kTol);
  EXPECT_NEAR(next[kVx], 10.0, kTol);
  EXPECT_NEAR(next[kDelta], 0.0, kTol);
}

TEST(VehicleModelStep, StraightLineAlongHeading) {
  // heading 30 deg, 8 m/s for 0.25 s: 2 m along (cos 30, sin 30) = (1.7320508, 1.0) from (1, 2)
  const State x = makeState(1, 2, M_PI / 6, 8, 0);
  const State next = step(x, makeInput(0, 0), 0.25, VehicleParams{});
  EXPECT_NEAR(next[kPX], 1.0 + std::sqrt(3.0), kTol);
  EXPECT_NEAR(next[kPY], 3.0, kTol);
}

TEST(VehicleModelStep, ConstantCurvatureLandsOnTheExactCircle) {
  // delta = 0.1 rad, wheelbase L = 2.7 m: radius R = L / tan(0.1) = 26.8899 m, centre (0, R) for a car
  // at the origin heading +x. 10 m/s for 0.5 s is 5 m of arc: psi = 5 / R, and the rear axle is at
  // (R sin psi, R (1 - cos psi)), still exactly R from the centre.
  VehicleParams p;
  const double radius = p.geometry.wheelbase_m / std::tan(0.1);
  const State x = makeState(0, 0, 0, 10, 0.1);
  const State next = step(x, makeInput(0, 0), 0.5, p);
  const double psi = 5.0 / radius;
  EXPECT_NEAR(next[kPsi], psi, kTol);
  EXPECT_NEAR(next[kPX], radius * std::sin(psi), 1e-12);
  EXPECT_NEAR(next[kPY], radius * (1.0 - std::cos(psi)), 1e-12);
  EXPECT_NEAR(std::hypot(next[kPX], next[kPY] - radius), radius, 1e-12);
}

TEST(VehicleModelStep, ManyConstantCurvatureStepsStayOnTheCircle) {
  // 200 steps of 0.05 s at 12 m/s, delta = -0.2 (a right turn): centre (0, -R), every step exactly on it.
  VehicleParams p;
  const double radius = p.geometry.wheelbase_m / std::tan(0.2);
  State x = makeState(0, 0, 0, 12, -0.2);
  for (int k = 0; k < 200; ++k) {
    x = step(x, makeInput(0, 0), 0.05, p);
    ASSERT_NEAR(std::hypot(x[kPX], x[kPY] + radius), radius, 1e-9) << "step " << k;
  }
  // 200 * 0.05 s * 12 m/s = 120 m of arc: psi = -120 / R
  EXPECT_NEAR(x[kPsi], -120.0 / radius, 1e-9);
}

TEST(VehicleModelStep, AccelerationIntegratesSpeedAndDistanceExactly) {
  // v0 = 5 m/s, a = 2 m/s^2 for 0.5 s: v = 5 + 2 * 0.5 = 6 m/s, x = 5 * 0.5 + 2 * 0.5^2 / 2 = 2.75 m
  const State next = step(makeState(0, 0, 0, 5, 0), makeInput(2, 0), 0.5, VehicleParams{});
  EXPECT_NEAR(next[kVx], 6.0, kTol);
  EXPECT_NEAR(next[kPX], 2.75, kTol);
}

TEST(VehicleModelStep, SteerRateIntegratesDeltaExactly) {
  // delta0 = 0.02 rad, rate 0.1 rad/s for 0.5 s: delta = 0.02 + 0.05 = 0.07 rad
  const State next = step(makeState(0, 0, 0, 5, 0.02), makeInput(0, 0.1), 0.5, VehicleParams{});
  EXPECT_NEAR(next[kDelta], 0.07, kTol);
}

TEST(VehicleModelStep, ZeroSpeedDoesNotMove) {
  // v = 0 and a = 0: ds = 0, so no displacement or yaw whatever the steering
  const State x = makeState(3, 4, 1, 0, 0.2);
  const State next = step(x, makeInput(0, 0.1), 0.5, VehicleParams{});
  EXPECT_NEAR(next[kPX], 3.0, kTol);
  EXPECT_NEAR(next[kPY], 4.0, kTol);
  EXPECT_NEAR(next[kPsi], 1.0, kTol);
}

TEST(VehicleModelYawRate, IsSpeedTimesTanDeltaOverWheelbase) {
  // 10 m/s * tan(0.1) / 2.7 m = 0.37103 rad/s
  VehicleGeometry g;
  EXPECT_NEAR(yawRate(makeState(0, 0, 0, 10, 0.1), g), 10 * std::tan(0.1) / 2.7, kTol);
}

TEST(VehicleModelGeometry, Offsets) {
  // 4.5 m car, rear overhang 0.9 m: body centre 2.25 - 0.9 = 1.35 m ahead of the rear axle, bumper 3.6 m
  VehicleGeometry g;
  EXPECT_DOUBLE_EQ(g.centreOffset(), 1.35);
  EXPECT_DOUBLE_EQ(g.frontOffset(), 3.6);
}

// --- clampInput -------------------------------------------------------------------------------------

class ClampInput : public ::testing::Test {
 protected:
  VehicleParams p;  // defaults: 15 deg, 10.5 deg/s, +-3.6 m/s^2, 20 m/s, 5 m/s^2 lateral, L = 2.7 m
  const VehicleLimits& lim = p.limits;
  double dt = 0.5;
};

TEST_F(ClampInput, InsideTheBoxIsUnchanged) {
  const Input u = clampInput(makeState(0, 0, 0, 10, 0), makeInput(1.0, 0.1), dt, p);
  EXPECT_DOUBLE_EQ(u[kAccel], 1.0);
  EXPECT_DOUBLE_EQ(u[kSteerRate], 0.1);
}

TEST_F(ClampInput, BrakingToAStandstillEndsTheStepAtZeroOrAboveNeverBelow) {
  // The lower bound -v / dt, rounded, took v + a dt 1e-17 below 0 (and sqrt(v) to NaN) once in a few hundred
  // stops at dt = 0.3 s: braking at random decelerations from random speeds until the car stands.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> speed(0.0, 20.0);
  std::uniform_real_distribution<double> decel(-4.0, 0.0);
  for (const double step_s : {0.025, 0.1, 0.3, dt}) {
    for (int i = 0; i < 2000; ++i) {
      State x = makeState(0, 0, 0, speed(rng), 0);
      for (int k = 0; k < 400 && x[kVx] > 0.0; ++k) {
        x = step(x, clampInput(x, makeInput(decel(rng), 0), step_s, p), step_s, p);
        ASSERT_GE(x[kVx], 0.0) << "dt " << step_s << " stop " << i << " step " << k;
      }
    }
  }
}

TEST_F(ClampInput, WhereTheSteeringLimitIsFarTheRateIsTheOneItsBoundsGive) {
  // steerLimitIsFar lets clampInputOf skip the limit's atan: wherever it holds, the rate that the bounds of the
  // exact limit give is dd itself, bit for bit. Speeds, angles and rates drawn up to and past the limits, so
  // that both answers occur, near the edge too; at several step lengths.
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> speed(0.0, 25.0);
  std::uniform_real_distribution<double> angle(-0.3, 0.3);
  std::uniform_real_distribution<double> rate(-0.3, 0.3);
  for (const double step_s : {0.025, 0.1, 0.3, dt}) {
    int far = 0;
    for (int i = 0; i < 200000; ++i) {
      const double v = speed(rng);
      const double delta = angle(rng);
      const double dd = rate(rng);
      if (!steerLimitIsFar(v, delta, dd, step_s, lim, p.geometry.wheelbase_m)) continue;
      ++far;
      ASSERT_EQ(steerRateWithinLimit(v, delta, dd, step_s, lim, p.geometry.wheelbase_m), dd)
          << "v " << v << " delta " << delta << " dd " << dd << " dt " << step_s;
      // And both ends of the step are within the limit.
      const double end = std::abs(delta + dd * step_s);
      ASSERT_LE(std::max(std::abs(delta), end), steerLimit(v, p));
    }
    EXPECT_GT(far, 20000) << "dt " << step_s;
    EXPECT_LT(far, 180000) << "dt " << step_s;
  }
  // Near the limit it does not hold: 14 m/s, the limit atan(5 * 2.7 / 196) = 0.0687 rad.
  const double limit = steerLimit(14.0, p);
  EXPECT_FALSE(steerLimitIsFar(14.0, limit * (1.0 - 1e-7), 0.0, dt, lim, p.geometry.wheelbase_m));
  EXPECT_TRUE(steerLimitIsFar(14.0, 0.95 * limit, 0.0, dt, lim, p.geometry.wheelbase_m));
  EXPECT_FALSE(steerLimitIsFar(14.0, 0.0, std::nan(""), dt, lim, p.geometry.wheelbase_m));
}

TEST_F(ClampInput, AccelerationBox) {
  // mid-speed, so only the box (2) binds: a in [-3.6, 3.6]
  const State x = makeState(0, 0, 0, 10, 0);
  EXPECT_DOUBLE_EQ(clampInput(x, makeInput(9.0, 0), dt, p)[kAccel], 3.6);
  EXPECT_DOUBLE_EQ(clampInput(x, makeInput(-9.0, 0), dt, p)[kAccel], -3.6);
}

TEST_F(ClampInput, SteerRateBox) {
  // delta = 0: only |delta_dot| <= 10.5 deg/s = 0.18326 rad/s binds
  const State x = makeState(0, 0, 0, 10, 0);
  EXPECT_DOUBLE_EQ(clampInput(x, makeInput(0, 1.0), dt, p)[kSteerRate], lim.max_steer_rate_rad_s);
  EXPECT_DOUBLE_EQ(clampInput(x, makeInput(0, -1.0), dt, p)[kSteerRate], -lim.max_steer_rate_rad_s);
}

TEST_F(ClampInput, SpeedStaysNonNegativeAtTheEndOfTheStep) {
  // v = 0.5 m/s, dt = 0.5 s: a >= -0.5 / 0.5 = -1 m/s^2, so full braking stops exactly at v = 0
  const State x = makeState(0, 0, 0, 0.5, 0);
  const Input u = clampInput(x, makeInput(-3.6, 0), dt, p);
  EXPECT_DOUBLE_EQ(u[kAccel], -1.0);
  EXPECT_NEAR(step(x, u, dt, VehicleParams{})[kVx], 0.0, kTol);
}

TEST_F(ClampInput, SpeedStaysBelowTheMaximumAtTheEndOfTheStep) {
  // v = 19.5 m/s: a <= (20 - 19.5) / 0.5 = 1 m/s^2
  const State x = makeState(0, 0, 0, 19.5, 0);
  const Input u = clampInput(x, makeInput(3.6, 0), dt, p);
  EXPECT_DOUBLE_EQ(u[kAccel], 1.0);
  EXPECT_NEAR(step(x, u, dt, VehicleParams{})[kVx], 20.0, kTol);
}

TEST_F(ClampInput, SteeringAngleStaysWithinItsLimitAtTheEndOfTheStep) {
  // At 5 m/s the lateral limit allows atan(5 * 2.7 / 25) = 28 deg: the 15 deg limit binds.
  // delta = max - 0.01 rad: delta_dot <= 0.01 / 0.5 = 0.02 rad/s (< 0.18326, so the angle limit binds)
  const State x = makeState(0, 0, 0, 5, lim.max_steer_rad - 0.01);
  const Input u = clampInput(x, makeInput(0, 1.0), dt, p);
  EXPECT_NEAR(u[kSteerRate], 0.02, 1e-12);
  EXPECT_NEAR(step(x, u, dt, VehicleParams{})[kDelta], lim.max_steer_rad, 1e-12);
  // and symmetrically at -max
  const State y = makeState(0, 0, 0, 5, -lim.max_steer_rad + 0.01);
  EXPECT_NEAR(clampInput(y, makeInput(0, -1.0), dt, p)[kSteerRate], -0.02, 1e-12);
}

TEST_F(ClampInput, NonFiniteInputsBecomeZero) {
  const State x = makeState(0, 0, 0, 10, 0);
  const Input u = clampInput(x, makeInput(std::nan(""), std::nan("")), dt, p);
  EXPECT_EQ(u[kAccel], 0.0);
  EXPECT_EQ(u[kSteerRate], 0.0);
  const Input w = clampInput(x, makeInput(INFINITY, -INFINITY), dt, p);
  EXPECT_EQ(w[kAccel], 0.0);
  EXPECT_EQ(w[kSteerRate], 0.0);
}

TEST_F(ClampInput, StateOutsideTheLimitsIsSteeredBackWithinTheBox) {
  // "steered back as fast as the box allows": the box (2) still holds.
  // v = -1 m/s (below 0): the best is full acceleration, a = +3.6 (not the +2 m/s^2 that would reach
  // v = 0 in one step, which is inside the box here; take dt = 0.1 so that would need +10 m/s^2).
  const double h = 0.1;
  const Input u = clampInput(makeState(0, 0, 0, -1.0, 0), makeInput(-2.0, 0), h, p);
  EXPECT_DOUBLE_EQ(u[kAccel], lim.max_accel_mps2);
  // v = 21 m/s (above 20): full braking, -3.6
  EXPECT_DOUBLE_EQ(clampInput(makeState(0, 0, 0, 21.0, 0), makeInput(2.0, 0), h, p)[kAccel], -lim.max_decel_mps2);
  // delta = -(max + 0.1): back at +max rate (reaching -max would need 0.1 / 0.1 = 1 rad/s)
  const Input w = clampInput(makeState(0, 0, 0, 5, -lim.max_steer_rad - 0.1), makeInput(0, -1.0), h, p);
  EXPECT_DOUBLE_EQ(w[kSteerRate], lim.max_steer_rate_rad_s);
  // delta = max + 0.1: back at -max rate
  const Input z = clampInput(makeState(0, 0, 0, 5, lim.max_steer_rad + 0.1), makeInput(0, 1.0), h, p);
  EXPECT_DOUBLE_EQ(z[kSteerRate], -lim.max_steer_rate_rad_s);
}

TEST_F(ClampInput, LongRandomRolloutNeverLeavesTheLimits) {
  // 20000 steps of 0.1 s with wild random inputs (5x the box), clamped each step: every state admissible.
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> accel(-18.0, 18.0);
  std::uniform_real_distribution<double> rate(-1.0, 1.0);
  State x = makeState(0, 0, 0, 5, 0);
  for (int k = 0; k < 20000; ++k) {
    const Input u = clampInput(x, makeInput(accel(rng), rate(rng)), 0.1, p);
    ASSERT_LE(std::abs(u[kAccel]), 3.6 + 1e-12) << "step " << k;
    ASSERT_LE(std::abs(u[kSteerRate]), p.limits.max_steer_rate_rad_s + 1e-12) << "step " << k;
    x = step(x, u, 0.1, p);
    ASSERT_TRUE(isAdmissible(x, p)) << "step " << k << ": v = " << x[kVx] << ", delta = " << x[kDelta];
  }
}

TEST_F(ClampInput, LateralAccelerationLimitsTheSteeringAtSpeed) {
  // At 14 m/s, |v^2 tan(delta) / L| <= 5 m/s^2 allows delta <= atan(5 * 2.7 / 196) = 0.06877 rad: from
  // delta = 0.05 a step of 0.1 s may add at most 0.01877 / 0.1 = 0.1877 rad/s... more than the rate box
  // (0.18326), so start at 0.06: (0.06877 - 0.06) / 0.1 = 0.0877 rad/s.
  const double h = 0.1;
  const double limit = std::atan(5.0 * 2.7 / 196.0);
  EXPECT_NEAR(steerLimit(14.0, p), limit, 1e-12);
  EXPECT_NEAR(steerLimit(3.0, p), lim.max_steer_rad, 1e-12);
  const Input u = clampInput(makeState(0, 0, 0, 14, 0.06), makeInput(0, 1.0), h, p);
  EXPECT_NEAR(u[kSteerRate], (limit - 0.06) / h, 1e-9);
}

TEST(VehicleModelAdmissible, RejectsNonFiniteAndOutOfRange) {
  VehicleParams p;
  const VehicleLimits& lim = p.limits;
  EXPECT_TRUE(isAdmissible(makeState(0, 0, 0, 5, 0.1), p));
  EXPECT_FALSE(isAdmissible(makeState(0, 0, 0, -0.1, 0), p));
  EXPECT_FALSE(isAdmissible(makeState(0, 0, 0, 20.1, 0), p));
  EXPECT_FALSE(isAdmissible(makeState(0, 0, 0, 5, lim.max_steer_rad + 0.01), p));
  // 0.1 rad at 14 m/s is 196 tan(0.1) / 2.7 = 7.3 m/s^2 of lateral acceleration, beyond 5.
  EXPECT_FALSE(isAdmissible(makeState(0, 0, 0, 14, 0.1), p));
  EXPECT_FALSE(isAdmissible(makeState(std::nan(""), 0, 0, 10, 0), p));
}

}  // namespace
}  // namespace pfdrive::model
