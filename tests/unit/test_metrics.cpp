// Run metrics on hand-made step samples with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "eval/metrics.hpp"

namespace pfdrive::eval {
namespace {

constexpr double kDt = 0.1;

StepSample sample(double t, double v) {
  StepSample s;
  s.t_s = t;
  s.speed_mps = v;
  s.ds_m = v * kDt;
  s.lane = 1;
  s.min_gap_m = std::numeric_limits<double>::infinity();
  s.ttc_s = std::numeric_limits<double>::infinity();
  s.in_preferred_lane = true;
  return s;
}

TEST(Metrics, ConstantSpeedApproachHasTheTtcOfGapOverClosingSpeed) {
  // Ego at 10 m/s closes on a leader at 5 m/s from a 20 m gap: TTC(t) = (20 - 5 t) / 5 = 4 - t.
  // Over t = 0 .. 3.9 s the smallest TTC is 0.1 s, and TTC < 1.5 s for t > 2.5 s: 14 samples of 0.1 s.
  MetricsRecorder r("s", "p", 1, 10.0, kDt);
  for (int i = 0; i < 40; ++i) {
    const double t = i * kDt;
    StepSample s = sample(t, 10.0);
    const double gap = 20.0 - 5.0 * t;
    s.ttc_s = gap / (10.0 - 5.0);
    s.min_gap_m = gap;
    r.add(s);
  }
  const RunMetrics m = r.finish({}, 0.0);
  EXPECT_NEAR(m.min_ttc_s, 0.1, 1e-9);
  EXPECT_NEAR(m.time_ttc_below_1_5_s, 1.4, 1e-9);
  EXPECT_NEAR(m.min_gap_m, 0.5, 1e-9);
  // 40 samples at 10 m/s: 40 m in 3.9 s of simulated time, v_nom = 10 m/s -> progress 40 / 39.
  EXPECT_NEAR(m.progress_ratio, 40.0 / 39.0, 1e-9);
}

TEST(Metrics, CollisionsAreEpisodesNotSteps) {
  // Contact with "a" over three steps, then apart, then again: 2 collisions; SUMO saw only the first.
  MetricsRecorder r("s", "p", 1, 10.0, kDt);
  const std::vector<std::set<std::string>> contact = {{}, {"a"}, {"a"}, {"a"}, {}, {"a"}, {}};
  for (std::size_t i = 0; i < contact.size(); ++i) {
    StepSample s = sample(i * kDt, 5.0);
    s.colliding = contact[i];
    if (i == 1) s.sumo_colliding = {"a"};
    r.add(s);
  }
  const RunMetrics m = r.finish({}, 0.0);
  EXPECT_EQ(m.collisions, 2);
  EXPECT_EQ(m.sumo_collisions, 1);
}

TEST(Metrics, ComfortFromAccelerationSteps) {
  // a = 0, 0, 2, 2, -1 m/s^2 at 0.1 s: max |a| = 2, max jerk = |(-1) - 2| / 0.1 = 30 m/s^3.
  MetricsRecorder r("s", "p", 1, 10.0, kDt);
  const double a[] = {0.0, 0.0, 2.0, 2.0, -1.0};
  for (int i = 0; i < 5; ++i) {
    StepSample s = sample(i * kDt, 10.0);
    s.accel_mps2 = a[i];
    s.lat_accel_mps2 = i == 3 ? -2.5 : 0.5;
    s.steer_rate_rad_s = i == 2 ? 0.1 : 0.0;
    r.add(s);
  }
  const RunMetrics m = r.finish({}, 0.0);
  EXPECT_NEAR(m.max_long_accel_mps2, 2.0, 1e-12);
  EXPECT_NEAR(m.max_jerk_mps3, 30.0, 1e-9);
  EXPECT_NEAR(m.max_lat_accel_mps2, 2.5, 1e-12);
  EXPECT_NEAR(m.max_steer_rate_deg_s, 0.1 * 180.0 / M_PI, 1e-9);
}

TEST(Metrics, LaneKeepingErrorLeavesOutLaneChanges) {
  // 0.2 m off the lane centre all along, except 1.5 m around a lane change at t = 10 s; samples within
  // +-3 s of it do not count: the RMSE is 0.2 m. Preferred lane before the change only: 10 s.
  MetricsRecorder r("s", "p", 1, 10.0, kDt);
  for (int i = 0; i < 200; ++i) {
    const double t = i * kDt;
    StepSample s = sample(t, 10.0);
    s.lane = t < 10.0 ? 1 : 0;
    s.in_preferred_lane = s.lane == 1;
    s.lane_error_m = std::abs(t - 10.0) < 2.0 ? 1.5 : 0.2;
    r.add(s);
  }
  const RunMetrics m = r.finish({}, 0.0);
  EXPECT_EQ(m.lane_changes, 1);
  EXPECT_NEAR(m.lane_rmse_m, 0.2, 1e-9);
  EXPECT_NEAR(m.time_in_preferred_lane_s, 10.0, 1e-9);
}

TEST(Metrics, ReadsSumoSsmOutput) {
  const auto file = std::filesystem::temp_directory_path() / "pfdrive_ssm_test.xml";
  std::ofstream(file) << R"(<SSMLog>
    <conflict begin="1.0" end="5.0" ego="ego" foe="a">
        <minTTC time="2.0" position="0,0" type="2" value="2.50"/>
        <maxDRAC time="2.0" position="0,0" type="2" value="1.20"/>
        <PET time="NA" position="NA" type="NA" value="NA"/>
    </conflict>
    <conflict begin="9.0" end="12.0" ego="ego" foe="b">
        <minTTC time="10.0" position="0,0" type="2" value="1.75"/>
        <maxDRAC time="10.0" position="0,0" type="2" value="2.40"/>
        <PET time="11.0" position="0,0" type="2" value="0.80"/>
    </conflict>
</SSMLog>
)";
  const auto s = readSsm(file);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->conflicts, 2);
  EXPECT_DOUBLE_EQ(s->min_ttc_s, 1.75);
  EXPECT_DOUBLE_EQ(s->max_drac_mps2, 2.40);
  EXPECT_DOUBLE_EQ(s->min_pet_s, 0.80);
  EXPECT_FALSE(readSsm("/nonexistent/ssm.xml").has_value());
}

}  // namespace
}  // namespace pfdrive::eval
