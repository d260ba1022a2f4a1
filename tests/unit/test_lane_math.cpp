// The PF kernel's sin, cos, tan and atan (common/lane_math.hpp) against libm: within 2 ulp on their ranges,
// libm's own result outside them, and the special values.
#include "common/lane_math.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

namespace pfdrive::lanes {
namespace {

// The distance of a and b in units in the last place (both finite, of one sign or zero).
double ulpsApart(double a, double b) {
  std::int64_t ia = 0;
  std::int64_t ib = 0;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return std::abs(static_cast<double>(ia - ib));
}

TEST(LaneMath, IsWithinTwoUlpOfLibmOnItsRanges) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> quarter(-cephes::kPiOver4, cephes::kPiOver4);
  std::uniform_real_distribution<double> wide(-50.0, 50.0);
  std::uniform_real_distribution<double> exponent(-20.0, 20.0);
  double worst_tan = 0.0;
  double worst_sin = 0.0;
  double worst_cos = 0.0;
  double worst_sinc = 0.0;
  double worst_atan = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = quarter(rng);
    worst_tan = std::max(worst_tan, ulpsApart(tanOf(x), std::tan(x)));
    double s = 0.0;
    double c = 0.0;
    double sinc = 0.0;
    sinCosSinc(x, &s, &c, &sinc);
    worst_sin = std::max(worst_sin, ulpsApart(s, std::sin(x)));
    worst_cos = std::max(worst_cos, ulpsApart(c, std::cos(x)));
    worst_sinc = std::max(worst_sinc, ulpsApart(sinc, std::sin(x) / x));
    // atan over every magnitude, in all three of its ranges.
    const double y = (i % 2 == 0 ? wide(rng) : std::copysign(std::exp(exponent(rng)), wide(rng)));
    worst_atan = std::max(worst_atan, ulpsApart(atanOf(y), std::atan(y)));
  }
  EXPECT_LE(worst_tan, 2.0);
  EXPECT_LE(worst_sin, 2.0);
  EXPECT_LE(worst_cos, 2.0);
  EXPECT_LE(worst_sinc, 2.0);
  EXPECT_LE(worst_atan, 2.0);
}

TEST(LaneMath, OutsideItsRangesIsLibm) {
  for (const double x : {0.8, -0.8, 1.5, -3.0, 10.0, 1e6}) {
    EXPECT_EQ(tanOf(x), std::tan(x)) << x;
    double s = 0.0;
    double c = 0.0;
    double sinc = 0.0;
    sinCosSinc(x, &s, &c, &sinc);
    EXPECT_EQ(s, std::sin(x)) << x;
    EXPECT_EQ(c, std::cos(x)) << x;
    EXPECT_EQ(sinc, std::sin(x) / x) << x;
  }
}

TEST(LaneMath, SpecialValues) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  double s = 1.0;
  double c = 0.0;
  double sinc = 0.0;
  sinCosSinc(0.0, &s, &c, &sinc);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  EXPECT_EQ(sinc, 1.0);
  sinCosSinc(nan, &s, &c, &sinc);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c) && std::isnan(sinc));
  EXPECT_EQ(tanOf(0.0), 0.0);
  EXPECT_TRUE(std::isnan(tanOf(nan)));
  EXPECT_EQ(atanOf(0.0), 0.0);
  EXPECT_DOUBLE_EQ(atanOf(kInf), M_PI / 2);
  EXPECT_DOUBLE_EQ(atanOf(-kInf), -M_PI / 2);
  EXPECT_DOUBLE_EQ(atanOf(1.0), M_PI / 4);
  EXPECT_TRUE(std::isnan(atanOf(nan)));
}

}  // namespace
}  // namespace pfdrive::lanes
