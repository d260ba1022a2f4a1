// Behaviour events from hand-made trace rows with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/errors.hpp"
#include "eval/events.hpp"
#include "support/test_dirs.hpp"

namespace pfdrive::eval {
namespace {

constexpr double kDt = 0.1;

TraceSample row(double t, int lane, double v) {
  TraceSample r;
  r.t_s = t;
  r.lane = lane;
  r.v_mps = v;
  return r;
}

EventParams params() {
  EventParams p;
  p.preferred_lane = 1;
  p.nominal_speed_mps = 14.0;
  return p;
}

TEST(Events, LaneChangesCarryTheLanesAndTheLeaderLeftBehind) {
  // Lane 1 until t = 1.0 behind "a" 12 m ahead, lane 0 until t = 2.0, lane 1 again.
  std::vector<TraceSample> rows;
  for (int i = 0; i < 30; ++i) {
    const double t = i * kDt;
    TraceSample r = row(t, t < 1.0 - 1e-9 || t >= 2.0 - 1e-9 ? 1 : 0, 14.0);
    if (r.lane == 1 && t < 1.0) {
      r.lead_ov = "a";
      r.lead_gap_m = 12.0;
      r.lead_v_mps = 14.0;
    }
    rows.push_back(r);
  }
  const std::vector<Event> e = extractEvents(rows, params());
  // Two lane changes; the second one enters the preferred lane 1, so a return follows it.
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0].kind, EventKind::kLaneChange);
  EXPECT_NEAR(e[0].t_s, 1.0, 1e-9);
  EXPECT_EQ(e[0].from_lane, 1);
  EXPECT_EQ(e[0].to_lane, 0);
  EXPECT_EQ(e[0].ov, "a");
  EXPECT_DOUBLE_EQ(e[0].gap_m, 12.0);
  EXPECT_EQ(e[1].kind, EventKind::kLaneChange);
  EXPECT_NEAR(e[1].t_s, 2.0, 1e-9);
  EXPECT_EQ(e[1].from_lane, 0);
  EXPECT_EQ(e[1].to_lane, 1);
  EXPECT_TRUE(e[1].ov.empty());
  EXPECT_EQ(e[2].kind, EventKind::kReturnedToPreferred);
  EXPECT_NEAR(e[2].t_s, 2.0, 1e-9);
}

TEST(Events, OffRoadRowsDoNotCountAsLaneChanges) {
  // 1, -1 (off the road), 1: the lane did not change; 1, -1, 0: one change, at the row of lane 0.
  const std::vector<Event> same = extractEvents({row(0.0, 1, 5), row(0.1, -1, 5), row(0.2, 1, 5)}, params());
  EXPECT_TRUE(same.empty());
  const std::vector<Event> other = extractEvents({row(0.0, 1, 5), row(0.1, -1, 5), row(0.2, 0, 5)}, params());
  ASSERT_EQ(other.size(), 1u);
  EXPECT_NEAR(other[0].t_s, 0.2, 1e-9);
}

TEST(Events, SlowedBehindNeedsASlowMatchedLeaderForTwoSeconds) {
  // The ego follows "a" at 6 m/s (nominal 14: 8 below) 14 m behind from t = 1.0 s; before that it drives
  // at 10 m/s, 4 m/s faster than "a" (not matched). Following from t = 1.0 reaches 2 s at t = 3.0:
  // one event, stamped with the episode's start and its gap.
  std::vector<TraceSample> rows;
  for (int i = 0; i <= 50; ++i) {
    const double t = i * kDt;
    TraceSample r = row(t, 1, t < 1.0 - 1e-9 ? 10.0 : 6.0);
    r.lead_ov = "a";
    r.lead_gap_m = 14.0;
    r.lead_v_mps = 6.0;
    rows.push_back(r);
  }
  const std::vector<Event> e = extractEvents(rows, params());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].kind, EventKind::kSlowedBehind);
  EXPECT_EQ(e[0].ov, "a");
  EXPECT_NEAR(e[0].t_s, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(e[0].gap_m, 14.0);

  // The same 1.9 s long: too short.
  rows.resize(30);  // t = 0 .. 2.9: following over 1.0 .. 2.9 = 1.9 s
  EXPECT_TRUE(extractEvents(rows, params()).empty());
}

TEST(Events, SlowedBehindIgnoresFarOrFastLeaders) {
  // 40 m ahead (> 30 m), or at 13.5 m/s (not 1 m/s below the nominal 14): no event.
  std::vector<TraceSample> far, fast;
  for (int i = 0; i <= 50; ++i) {
    TraceSample r = row(i * kDt, 1, 6.0);
    r.lead_ov = "a";
    r.lead_v_mps = 6.0;
    r.lead_gap_m = 40.0;
    far.push_back(r);
    r.lead_gap_m = 14.0;
    r.v_mps = r.lead_v_mps = 13.5;
    fast.push_back(r);
  }
  EXPECT_TRUE(extractEvents(far, params()).empty());
  EXPECT_TRUE(extractEvents(fast, params()).empty());
}

TEST(Events, ShortInterruptionsDoNotSplitAFollowingEpisode) {
  // Following "a" over 0 .. 5 s except 0.5 s of mismatch at 2.0 .. 2.4 s (< follow_break_s = 1 s): one
  // episode, one event at t = 0.
  std::vector<TraceSample> rows;
  for (int i = 0; i <= 50; ++i) {
    const double t = i * kDt;
    TraceSample r = row(t, 1, t >= 2.0 - 1e-9 && t < 2.5 - 1e-9 ? 9.0 : 6.0);
    r.lead_ov = "a";
    r.lead_gap_m = 14.0;
    r.lead_v_mps = 6.0;
    rows.push_back(r);
  }
  const std::vector<Event> e = extractEvents(rows, params());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR(e[0].t_s, 0.0, 1e-9);
}

TEST(Events, PassedWhenTheNearestOvGoesFromAheadToBehind) {
  // "b" in the next lane: its centre 5.05 m ahead, falling back at 1 m/s (ds = 5.05 - t), for 10 s:
  // behind once ds < -1 m (the hysteresis), first at t = 6.1 s (ds = -1.05 m).
  std::vector<TraceSample> rows;
  for (int i = 0; i <= 100; ++i) {
    const double t = i * kDt;
    TraceSample r = row(t, 0, 10.0);
    r.nearest_ov = "b";
    r.nearest_ds_m = 5.05 - t;
    rows.push_back(r);
  }
  const std::vector<Event> e = extractEvents(rows, params());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].kind, EventKind::kPassed);
  EXPECT_EQ(e[0].ov, "b");
  EXPECT_NEAR(e[0].t_s, 6.1, 1e-9);
}

TEST(Events, NoPassFromNoiseBesideTheEgoOrFromTheFarSideOfTheRing) {
  // ds jitters +-0.5 m around 0 (inside the hysteresis): no pass. An OV half a lap away flips from
  // +390 m to -390 m (outside the 20 m window): no pass either.
  std::vector<TraceSample> jitter, ring;
  for (int i = 0; i <= 40; ++i) {
    TraceSample r = row(i * kDt, 0, 10.0);
    r.nearest_ov = "b";
    r.nearest_ds_m = i % 2 == 0 ? 0.5 : -0.5;
    jitter.push_back(r);
    r.nearest_ds_m = i < 20 ? 390.0 : -390.0;
    ring.push_back(r);
  }
  EXPECT_TRUE(extractEvents(jitter, params()).empty());
  EXPECT_TRUE(extractEvents(ring, params()).empty());
}

TEST(Events, PassedSurvivesAnotherOvBeingNearestInBetween) {
  // "b" 3 m ahead at t = 0, then "c" is nearest for 1 s, then "b" 3 m behind at t = 1.1 s (< 2 s later).
  std::vector<TraceSample> rows;
  for (int i = 0; i <= 12; ++i) {
    TraceSample r = row(i * kDt, 0, 10.0);
    r.nearest_ov = i == 0 ? "b" : (i <= 10 ? "c" : "b");
    r.nearest_ds_m = i == 0 ? 3.0 : (i <= 10 ? 15.0 : -3.0);
    rows.push_back(r);
  }
  const std::vector<Event> e = extractEvents(rows, params());
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].ov, "b");
  EXPECT_NEAR(e[0].t_s, 1.1, 1e-9);
}

TEST(Events, FindInOrderMatchesASubsequenceAndRejectsTheWrongOrder) {
  std::vector<Event> e(4);
  e[0].kind = EventKind::kSlowedBehind;
  e[0].ov = "a";
  e[1].kind = EventKind::kLaneChange;
  e[1].from_lane = 1;
  e[1].to_lane = 0;
  e[2].kind = EventKind::kPassed;
  e[2].ov = "a";
  e[3].kind = EventKind::kReturnedToPreferred;
  const auto ok = findInOrder(
      e, {{EventKind::kSlowedBehind, "a"}, {EventKind::kLaneChange, "", 1, 0}, {EventKind::kReturnedToPreferred}});
  ASSERT_TRUE(ok.has_value());
  EXPECT_EQ(*ok, (std::vector<std::size_t>{0, 1, 3}));
  // Passing before slowing down did not happen; nor a lane change 0 -> 1; nor passing "b".
  EXPECT_FALSE(findInOrder(e, {{EventKind::kPassed}, {EventKind::kSlowedBehind}}).has_value());
  EXPECT_FALSE(findInOrder(e, {{EventKind::kLaneChange, "", 0, 1}}).has_value());
  EXPECT_FALSE(findInOrder(e, {{EventKind::kPassed, "b"}}).has_value());
  EXPECT_TRUE(findInOrder(e, {}).has_value());
}

TEST(Events, CsvRoundTripAndTraceColumns) {
  const auto dir = pfdrive::test::freshDir("unit_events");
  // A trace with the columns the extractor reads, in another order and among others, empty cells
  // included: lane 1 -> 0 at t = 0.1 behind "a".
  {
    std::ofstream t(dir / "trace.csv");
    t << "t_s,x_m,lane,v_mps,nearest_ov,nearest_ds_m,lead_ov,lead_gap_m,lead_v_mps\n"
      << "0.000,1,1,10.0,a,12.5,a,8.000,9.000\n"
      << "0.100,1,0,10.0,,,,,\n";
  }
  const std::vector<TraceSample> rows = readTraceSamples(dir / "trace.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].lead_ov, "a");
  EXPECT_DOUBLE_EQ(rows[0].nearest_ds_m, 12.5);
  EXPECT_DOUBLE_EQ(rows[0].lead_v_mps, 9.0);
  EXPECT_TRUE(rows[1].nearest_ov.empty());
  EXPECT_TRUE(std::isnan(rows[1].lead_gap_m));
  const std::vector<Event> e = extractEvents(rows, params());
  ASSERT_EQ(e.size(), 1u);
  writeEventsCsv(dir / "events.csv", e);
  const std::vector<Event> back = readEventsCsv(dir / "events.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].kind, EventKind::kLaneChange);
  EXPECT_NEAR(back[0].t_s, 0.1, 1e-9);
  EXPECT_EQ(back[0].ov, "a");
  EXPECT_EQ(back[0].from_lane, 1);
  EXPECT_EQ(back[0].to_lane, 0);
  EXPECT_DOUBLE_EQ(back[0].gap_m, 8.0);
  // A trace without the lane column is an error naming the file and the column.
  {
    std::ofstream t(dir / "bad.csv");
    t << "t_s,v_mps\n0,1\n";
  }
  try {
    readTraceSamples(dir / "bad.csv");
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("no column lane"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pfdrive::eval
