// Run metrics on hand-made step samples with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "eval/comfort.hpp"
#include "eval/metrics.hpp"
#include "support/test_dirs.hpp"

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

// Filtered comfort (eval/comfort.hpp) at the loop's own step: 25 ms, so h = 10 steps = 0.25 s.
constexpr double kLoopDt = 0.025;

TEST(Comfort, CentredDifferencesGiveTheKnownDerivativesAndIgnoreStepChatter) {
  // 4 s at 25 ms (161 samples) of v(t) = 10 + 0.25 t^2 plus a chatter of +-0.05 m/s that flips sign every
  // step, heading psi(t) = 3.0 + 0.1 t wrapped to (-pi, pi] (it passes pi at t = 1.4 s).
  // A centred difference over 2h is exact on a quadratic, and the chatter cancels in it (samples k - n and
  // k + n have the same sign when n = 10), so:
  //   a(t) = 0.5 t on t in [0.25, 3.75] (141 samples): min 0.125, max 1.875 m/s^2;
  //   j = 0.5 m/s^3 on t in [0.5, 3.5] (121 samples);
  //   r = 0.1 rad/s throughout, yaw acceleration 0;
  //   a_lat(t) = v(t) r, largest at t = 3.75 s (k = 150, chatter +0.05): 0.1 (10 + 0.25 * 3.75^2 + 0.05)
  //     = 1.3565625 m/s^2;
  //   lateral jerk (a_lat(t+h) - a_lat(t-h)) / 2h = 0.1 a(t) = 0.05 t (the chatter cancels again), so the
  //     jerk magnitude hypot(0.5, 0.05 t) is largest at t = 3.5 s: hypot(0.5, 0.175).
  ComfortFilter f(kLoopDt);
  EXPECT_EQ(f.halfWindowSteps(), 10);
  for (int k = 0; k <= 160; ++k) {
    const double t = k * kLoopDt;
    const double chatter = (k % 2 == 0 ? 1.0 : -1.0) * 0.05;
    f.add(t, 10.0 + 0.25 * t * t + chatter, std::remainder(3.0 + 0.1 * t, 2.0 * M_PI));
  }
  const ComfortSummary& c = f.summary();
  EXPECT_NEAR(c.window_s, 0.5, 1e-12);
  EXPECT_EQ(c.accel_samples, 141);
  EXPECT_EQ(c.jerk_samples, 121);
  EXPECT_NEAR(c.lon_accel_min_mps2, 0.125, 1e-9);
  EXPECT_NEAR(c.lon_accel_max_mps2, 1.875, 1e-9);
  EXPECT_NEAR(c.lon_jerk_max_abs_mps3, 0.5, 1e-9);
  EXPECT_NEAR(c.yaw_rate_max_abs_rad_s, 0.1, 1e-9);
  EXPECT_NEAR(c.yaw_accel_max_abs_rad_s2, 0.0, 1e-9);
  EXPECT_NEAR(c.lat_accel_max_abs_mps2, 1.3565625, 1e-9);
  EXPECT_NEAR(c.jerk_max_abs_mps3, std::hypot(0.5, 0.175), 1e-9);
  EXPECT_TRUE(exceededComfortBounds(c).empty());
}

TEST(Comfort, AnAccelerationStepIsAJerkOfItsSizeOverTheWindow) {
  // Constant speed, then from t = 2 s a = 1 m/s^2 (v exact at every sample). The filtered acceleration
  // ramps from 0 to 1 over the 0.5 s centred on t = 2 s, so the jerk, its centred difference over 0.5 s,
  // peaks at (1 - 0) / 0.5 = 2 m/s^3 at t = 2 s; its magnitude is the same (straight road).
  // The step-to-step difference of the same motion would read 1 / 0.025 = 40 m/s^3.
  ComfortFilter f(kLoopDt);
  for (int k = 0; k <= 200; ++k) {
    const double t = k * kLoopDt;
    f.add(t, 10.0 + std::max(0.0, t - 2.0), 0.0);
  }
  EXPECT_NEAR(f.summary().lon_accel_max_mps2, 1.0, 1e-9);
  EXPECT_NEAR(f.summary().lon_accel_min_mps2, 0.0, 1e-9);
  EXPECT_NEAR(f.summary().lon_jerk_max_abs_mps3, 2.0, 1e-9);
  EXPECT_NEAR(f.summary().jerk_max_abs_mps3, 2.0, 1e-9);
}

TEST(Comfort, EachBoundExceededFlipsComfortable) {
  // Just inside every nuPlan bound: comfortable; each value moved just past its bound alone: one entry,
  // naming that key.
  ComfortSummary inside;
  inside.lon_accel_min_mps2 = -4.04;
  inside.lon_accel_max_mps2 = 2.39;
  inside.lat_accel_max_abs_mps2 = 4.88;
  inside.lon_jerk_max_abs_mps3 = 4.12;
  inside.jerk_max_abs_mps3 = 8.36;
  inside.yaw_rate_max_abs_rad_s = 0.94;
  inside.yaw_accel_max_abs_rad_s2 = 1.92;
  EXPECT_TRUE(exceededComfortBounds(inside).empty());
  const std::vector<std::pair<double ComfortSummary::*, double>> past = {
      {&ComfortSummary::lon_accel_min_mps2, -4.06},     {&ComfortSummary::lon_accel_max_mps2, 2.41},
      {&ComfortSummary::lat_accel_max_abs_mps2, 4.90},  {&ComfortSummary::lon_jerk_max_abs_mps3, 4.14},
      {&ComfortSummary::jerk_max_abs_mps3, 8.38},       {&ComfortSummary::yaw_rate_max_abs_rad_s, 0.96},
      {&ComfortSummary::yaw_accel_max_abs_rad_s2, 1.94}};
  const std::vector<std::string> keys = {"lon_accel_min_mps2",      "lon_accel_max_mps2", "lat_accel_max_abs_mps2",
                                         "lon_jerk_max_abs_mps3",   "jerk_max_abs_mps3",  "yaw_rate_max_abs_rad_s",
                                         "yaw_accel_max_abs_rad_s2"};
  for (std::size_t i = 0; i < past.size(); ++i) {
    ComfortSummary s = inside;
    s.*(past[i].first) = past[i].second;
    const std::vector<std::string> exceeded = exceededComfortBounds(s);
    ASSERT_EQ(exceeded.size(), 1u) << keys[i];
    EXPECT_EQ(exceeded[0].rfind(keys[i] + " ", 0), 0u) << exceeded[0];
  }
}

TEST(Comfort, BrakingHarderThanTheBoundMakesTheRunUncomfortable) {
  // Braking from 20 m/s at a constant 4.0 m/s^2 for 3 s is inside nuPlan's -4.05 m/s^2; at 4.1 it is not.
  // The recorder's flag, its list and metrics.json say so.
  for (const double decel : {4.0, 4.1}) {
    MetricsRecorder r("s", "p", 1, 20.0, kLoopDt);
    for (int k = 0; k <= 120; ++k) {
      const double t = k * kLoopDt;
      StepSample s = sample(t, 20.0 - decel * t);
      r.add(s);
    }
    const RunMetrics m = r.finish({}, 0.0);
    EXPECT_NEAR(m.comfort.lon_accel_min_mps2, -decel, 1e-9);
    EXPECT_EQ(m.comfortable, decel < 4.05) << decel;
    EXPECT_EQ(m.comfort_exceeded.size(), decel < 4.05 ? 0u : 1u);
    const std::string json = toJson(m, false);
    EXPECT_NE(json.find(decel < 4.05 ? "\"comfortable\": true" : "\"comfortable\": false"), std::string::npos);
  }
}

TEST(Comfort, AnEmergencyIsAnExceptionNotAViolation) {
  // 20 m/s; from t = 2 s to 3 s braking at 6 m/s^2 (beyond nuPlan's -4.05) flagged as a brake fallback, then
  // constant speed. The filtered values whose window reaches the flagged steps or the 1 s of recovery go
  // to the exception; outside it the run is comfortable. The same braking unflagged is not.
  for (const bool flagged : {true, false}) {
    MetricsRecorder r("s", "p", 1, 20.0, kLoopDt);
    for (int k = 0; k <= 320; ++k) {
      const double t = k * kLoopDt;
      StepSample s = sample(t, 20.0 - 6.0 * std::clamp(t - 2.0, 0.0, 1.0));
      if (flagged && t >= 2.0 && t <= 3.0) s.emergency = "brake fallback";
      r.add(s);
    }
    const RunMetrics m = r.finish({}, 0.0);
    EXPECT_LT(m.comfort_total.lon_accel_min_mps2, -5.9);
    if (!flagged) {
      EXPECT_FALSE(m.comfortable);
      EXPECT_TRUE(m.comfort_exceptions.empty());
      continue;
    }
    EXPECT_TRUE(m.comfortable) << (m.comfort_exceeded.empty() ? "" : m.comfort_exceeded.front());
    EXPECT_NEAR(m.comfort.lon_accel_min_mps2, 0.0, 1e-9);
    EXPECT_LT(m.comfort_in_exceptions.lon_accel_min_mps2, -5.9);
    ASSERT_EQ(m.comfort_exceptions.size(), 1u);
    EXPECT_NEAR(m.comfort_exceptions[0].t_start_s, 2.0, 1e-9);
    EXPECT_NEAR(m.comfort_exceptions[0].t_end_s, 3.0 + kComfortRecoveryS, 1e-9);
    EXPECT_EQ(m.comfort_exceptions[0].reason, "brake fallback");
    const std::string json = toJson(m, false);
    EXPECT_NE(json.find("\"comfort_exceptions\": 1"), std::string::npos);
    EXPECT_NE(json.find("\"reason\": \"brake fallback\""), std::string::npos);
  }
}

// A run that the score should rate perfect: no contact, on the road, progress, TTC, speed and comfort in.
RunMetrics goodRun() {
  RunMetrics m;
  m.steps = 100;
  m.progress_ratio = 1.0;
  m.steps_within_speed_limit = 100;
  m.comfortable = true;
  return m;
}

TEST(Score, APerfectRunScoresOne) {
  // 100 steps at the nominal 10 m/s, no leader, no OV: progress ratio 100 m / (10 m/s * 9.9 s) > 1, clipped
  // to 1; TTC, speed-limit and comfort terms 1; every multiplier 1: score (5 + 5 + 4 + 2) / 16 = 1.
  MetricsRecorder r("s", "p", 1, 10.0, kDt);
  for (int i = 0; i < 100; ++i) r.add(sample(i * kDt, 10.0));
  const RunMetrics m = r.finish({}, 0.0);
  EXPECT_DOUBLE_EQ(m.score_terms.progress, 1.0);
  EXPECT_DOUBLE_EQ(m.score_terms.ttc, 1.0);
  EXPECT_DOUBLE_EQ(m.score_terms.speed_limit, 1.0);
  EXPECT_DOUBLE_EQ(m.score_terms.comfort, 1.0);
  EXPECT_DOUBLE_EQ(m.score, 1.0);
  EXPECT_DOUBLE_EQ(closedLoopScore(goodRun()).score, 1.0);
  const std::string json = toJson(m, false);
  EXPECT_NE(json.find("\"score\": 1.0"), std::string::npos);
  EXPECT_NE(json.find("\"score_terms\""), std::string::npos);
}

TEST(Score, EachMultiplierZeroesTheScore) {
  RunMetrics fault = goodRun();
  fault.collisions = 1;
  fault.collisions_ego_at_fault = 1;
  EXPECT_EQ(closedLoopScore(fault).no_ego_at_fault_collision, 0);
  EXPECT_DOUBLE_EQ(closedLoopScore(fault).score, 0.0);
  // A contact the ego did not cause leaves the score alone.
  RunMetrics not_ours = goodRun();
  not_ours.collisions = 1;
  EXPECT_DOUBLE_EQ(closedLoopScore(not_ours).score, 1.0);

  RunMetrics departed = goodRun();
  departed.road_departures = 1;
  EXPECT_EQ(closedLoopScore(departed).no_road_departure, 0);
  EXPECT_DOUBLE_EQ(closedLoopScore(departed).score, 0.0);

  // Making progress: a progress ratio of at least 0.2. At 0.2 the score is (5 * 0.2 + 5 + 4 + 2) / 16 = 0.75.
  RunMetrics slow = goodRun();
  slow.progress_ratio = 0.19;
  EXPECT_EQ(closedLoopScore(slow).making_progress, 0);
  EXPECT_DOUBLE_EQ(closedLoopScore(slow).score, 0.0);
  slow.progress_ratio = 0.2;
  EXPECT_EQ(closedLoopScore(slow).making_progress, 1);
  EXPECT_NEAR(closedLoopScore(slow).score, 0.75, 1e-12);
}

TEST(Score, WeightedMeanOfTheTerms) {
  // Progress 0.5, TTC >= 1.5 s on 80 of 100 steps, within the speed limit on 90, not comfortable:
  // (5 * 0.5 + 5 * 0.8 + 4 * 0.9 + 2 * 0) / 16 = 10.1 / 16 = 0.63125.
  RunMetrics m = goodRun();
  m.progress_ratio = 0.5;
  m.steps_ttc_below_1_5_s = 20;
  m.steps_within_speed_limit = 90;
  m.comfortable = false;
  const ScoreTerms st = closedLoopScore(m);
  EXPECT_DOUBLE_EQ(st.ttc, 0.8);
  EXPECT_DOUBLE_EQ(st.speed_limit, 0.9);
  EXPECT_DOUBLE_EQ(st.comfort, 0.0);
  EXPECT_NEAR(st.weighted_mean, 0.63125, 1e-12);
  EXPECT_NEAR(st.score, 0.63125, 1e-12);
}

TEST(Score, RecorderCountsSpeedLimitAndTtcSteps) {
  // Nominal 10 m/s, so the limit is 11 m/s. 100 steps: 25 at 11.5 m/s, the rest at 10 (11 itself would
  // count as within); TTC 1.0 s on 10 steps, 1.5 s (at the bound: counts as above) on 10: speed term 0.75,
  // TTC term 0.9.
  MetricsRecorder r("s", "p", 1, 10.0, kDt);
  for (int i = 0; i < 100; ++i) {
    StepSample s = sample(i * kDt, i < 25 ? 11.5 : 10.0);
    if (i >= 50 && i < 60) s.ttc_s = 1.0;
    if (i >= 60 && i < 70) s.ttc_s = 1.5;
    r.add(s);
  }
  const RunMetrics m = r.finish({}, 0.0);
  EXPECT_DOUBLE_EQ(m.speed_limit_mps, 11.0);
  EXPECT_NEAR(m.score_terms.speed_limit, 0.75, 1e-12);
  EXPECT_NEAR(m.score_terms.ttc, 0.9, 1e-12);
  EXPECT_NEAR(m.time_ttc_below_1_5_s, 1.0, 1e-9);
}

TEST(Score, ALanesLimitBelowTheNominalSpeedHoldsTheSpeedTermAndTheProgressToIt) {
  // Nominal 10 m/s; the second half of the run in a lane limited to 5 m/s. 100 steps at 5.5 m/s: within
  // the tolerance of both. 50 more at 7 m/s in the zone: over its limit by 2 m/s, within the nominal's.
  MetricsRecorder r("s", "p", 1, 10.0, kDt);
  for (int i = 0; i < 150; ++i) {
    StepSample s = sample((i + 1) * kDt, i < 100 ? 5.5 : 7.0);
    s.ds_m = s.speed_mps * kDt;
    if (i >= 50) s.lane_speed_limit_mps = 5.0;
    r.add(s);
  }
  const RunMetrics m = r.finish({}, 0.0);
  EXPECT_NEAR(m.score_terms.speed_limit, 100.0 / 150.0, 1e-12);
  EXPECT_NEAR(m.max_over_lane_limit_mps, 2.0, 1e-12);
  // Progress against 10 m/s for 50 steps and 5 m/s for 100: (50 * 5.5 + 50 * 5.5 + 50 * 7) / (50 * 10 + 100 * 5).
  EXPECT_NEAR(m.progress_ratio, (100 * 5.5 + 50 * 7.0) / (50 * 10.0 + 100 * 5.0), 1e-9);
}

TEST(Metrics, ReadsSumoSsmOutput) {
  const auto file = pfdrive::test::freshPath("ssm_test.xml");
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
