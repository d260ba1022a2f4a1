// The closed loop with the lanekeep driver on real headless SUMO.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

constexpr double kLaneWidth = 3.5;  // lane 1 centre sits 3.5 m left of the reference (lane 0 centre)

std::string scenarioPath(const std::string& rel) { return (kSourceRoot / rel).string(); }

// 60 s of a scenario with lanekeep: no collision, no departure, the ego holds the inner lane's centre.
void expectLaneKeptWithoutCollision(const std::string& scenario, const std::string& name) {
  const RunOutput r = runPfdrive("run " + scenarioPath(scenario) + " --planner lanekeep --duration 60", name);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  EXPECT_EQ(m["lane_changes"], 0);
  EXPECT_NEAR(m["sim_time_s"].get<double>(), 60.0, 0.03);
  EXPECT_GT(m["distance_m"].get<double>(), 100.0);
  const Trace t = readTrace(r);
  // 60 s at 0.025 s: 2400 steps plus the row at t = 0.
  EXPECT_EQ(t.rows, 2401u);
  double worst = 0.0;
  for (std::size_t i = 0; i < t.rows; ++i) {
    EXPECT_EQ(t["lane"][i], 1.0) << "row " << i;
    worst = std::max(worst, std::abs(t["d_m"][i] - kLaneWidth));
  }
  // The scenarios' plant lags the steering by 0.1 s and offsets it by 0.3 deg, and the stadium's curvature
  // jumps where the straights meet the arcs; steering at 10.5 deg/s the car swings out by up to ~0.4 m
  // there. Within 0.5 m a 1.8 m car keeps 0.35 m inside its 3.5 m lane.
  EXPECT_LT(worst, 0.5);
}

TEST(ClosedLoop, TrafficJamLanekeepStaysInLaneWithoutCollision) {
  expectLaneKeptWithoutCollision("scenarios/traffic_jam.yaml", "traffic_jam");
}

TEST(ClosedLoop, OvertakingStandstillLanekeepStaysInLaneWithoutCollision) {
  expectLaneKeptWithoutCollision("scenarios/overtaking_standstill.yaml", "overtaking");
}

TEST(ClosedLoop, StopsBehindAnOvThatBrakesToStandstill) {
  const RunOutput r = runPfdrive("run " + (kTestData / "scenarios/stop_behind.yaml").string(), "stop_behind");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_GT(m["min_gap_m"].get<double>(), 1.0);
  const Trace t = readTrace(r);
  // The leader stops from 10 m/s at 3 m/s^2 from t = 10 s (standstill by ~13.3 s) and waits until 30 s;
  // the ego must be standing (< 0.2 m/s) behind it by t = 25 s and stay there until 30 s.
  for (std::size_t i = 0; i < t.rows; ++i) {
    if (t["t_s"][i] >= 25.0 && t["t_s"][i] <= 30.0) {
      EXPECT_LT(t["v_mps"][i], 0.2) << "t = " << t["t_s"][i];
      EXPECT_GT(t["gap_m"][i], 1.0) << "t = " << t["t_s"][i];
    }
  }
  // And it moves on after the leader resumes.
  EXPECT_GT(t["v_mps"][t.rows - 1], 3.0);
}

TEST(ClosedLoop, OnOneLaneThePfPlannerStopsBehindAndFollowsWithoutChangingLane) {
  // A circuit of one lane (preferred_lane not given: lane 0): the leader stops from 10 m/s at 4 m/s^2 at
  // t = 8 s and drives off at 16 s. Modes CLL and CLR have no lane to go to.
  const RunOutput r = runPfdrive("run " + (kTestData / "scenarios/one_lane_stop.yaml").string(), "one_lane_stop");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  EXPECT_EQ(m["lane_changes"], 0);
  EXPECT_GT(m["min_gap_m"].get<double>(), 2.0);
  const Trace t = readTrace(r);
  double slowest = 1e9;
  for (std::size_t i = 0; i < t.rows; ++i) {
    EXPECT_EQ(t["lane"][i], 0.0) << "t = " << t["t_s"][i];
    if (t["t_s"][i] > 10.0 && t["t_s"][i] < 20.0) slowest = std::min(slowest, t["v_mps"][i]);
  }
  EXPECT_LT(slowest, 0.5);                 // it stood behind the leader ...
  EXPECT_GT(t["v_mps"][t.rows - 1], 8.0);  // ... and follows it again
}

TEST(ClosedLoop, OvEventHappensAtItsScheduledTime) {
  const RunOutput r = runPfdrive("run " + (kTestData / "scenarios/stop_behind.yaml").string(), "event_time");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // fcd.xml's time stamps are the run's times. The stop is scheduled at t = 10 s: until then the leader
  // cruises at 10 m/s; one step later it has slowed by 3 m/s^2 * 0.025 s.
  double before = -1.0, after = -1.0, at_13_5 = -1.0;
  for (const auto& [time, v] : fcdSpeeds(r, "leader")) {
    if (std::abs(time - 10.0) < 1e-6) before = v;
    if (std::abs(time - 10.025) < 1e-6) after = v;
    if (std::abs(time - 13.5) < 1e-6) at_13_5 = v;
  }
  EXPECT_NEAR(before, 10.0, 0.05);
  EXPECT_NEAR(after, 10.0 - 3.0 * 0.025, 0.02);
  // 10 m/s at 3 m/s^2: standing after 3.33 s.
  EXPECT_NEAR(at_13_5, 0.0, 1e-6);
}

TEST(ClosedLoop, EmbeddedDefaultScenarioRunsAndWritesEveryOutput) {
  const RunOutput r = runPfdrive("run --duration 5", "embedded");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("traffic_jam"), std::string::npos);
  for (const char* f : {"metrics.json", "timing.json", "trace.csv", "fcd.xml", "plans.csv", "circuit2.net.xml"}) {
    EXPECT_TRUE(std::filesystem::exists(r.out_dir / f)) << f;
  }
  const auto m = readMetrics(r);
  for (const char* key : {"scenario", "planner", "seed", "sim_time_s", "collisions", "road_departures", "min_gap_m",
                          "distance_m", "mean_speed_mps", "lane_changes", "expectations_met", "incidents"}) {
    EXPECT_TRUE(m.contains(key)) << key;
  }
  // A deterministic run keeps the wall-clock figures in timing.json, so that metrics.json repeats.
  EXPECT_FALSE(m.contains("wall_time_s"));
  std::ifstream timing_in(r.out_dir / "timing.json");
  const auto timing = nlohmann::json::parse(timing_in);
  for (const char* key : {"wall_time_s", "real_time_factor", "plan_time_ms", "nmpc_time_ms"}) {
    EXPECT_TRUE(timing.contains(key)) << key;
  }
  EXPECT_EQ(m["scenario"], "traffic_jam");
  EXPECT_EQ(m["planner"], "pf");
  EXPECT_EQ(m["controller"], "nmpc");
}

TEST(ClosedLoop, NetSurvivesEightMinutesOfLaneChangingTraffic) {
  const RunOutput r = runPfdrive("run " + (kTestData / "scenarios/lane_changing_traffic.yaml").string(), "survival");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"], "ok");
  EXPECT_NEAR(m["sim_time_s"].get<double>(), 480.0, 0.03);
}

// SUMO holds the ego's own speed at every step (what fcd.xml, the SSM device and every follower's car following
// read), also at the steps where it changes lanes or edges: there a speed from the distance SUMO finds between two
// positions on different lanes would jump.
TEST(ClosedLoop, SumoSeesTheEgosOwnSpeedAtEveryStep) {
  const RunOutput r = runPfdrive("run --planner pf --duration 60", "sumo_speed");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const EgoSpeedInSumo e = egoSpeedInSumo(r);
  EXPECT_GE(e.steps, 2400u);
  EXPECT_EQ(e.unmatched, 0u);
  EXPECT_LE(e.max_abs_dv, 0.01) << "at t = " << e.worst_t_s;
  // The minute holds both kinds of switch, at which the speed used to jump.
  EXPECT_GE(e.lane_switches, 2);
  EXPECT_GE(e.edge_switches, 2);
}

TEST(ClosedLoop, SameSeedGivesTheSameTrace) {
  const std::string args = "run " + (kTestData / "scenarios/stop_behind.yaml").string() + " --duration 15";
  const RunOutput a = runPfdrive(args, "det_a");
  const RunOutput b = runPfdrive(args, "det_b");
  ASSERT_EQ(a.exit_code, 0);
  ASSERT_EQ(b.exit_code, 0);
  EXPECT_EQ(slurp(a.out_dir / "trace.csv"), slurp(b.out_dir / "trace.csv"));
}

// Another libblas.so.3 on the library path (as Debian's alternatives or a user's LD_LIBRARY_PATH give one) is
// not loaded: the NMPC runs on the reference BLAS the build pinned, with the same bytes. One forced on the
// process (LD_PRELOAD) is named in a warning.
TEST(ClosedLoop, DeterministicRunsKeepTheReferenceBlasOverTheLibraryPathAndSayWhenOneIsForced) {
  const std::string reference = PFDRIVE_REFERENCE_BLAS;
  ASSERT_FALSE(reference.empty()) << "the build found no reference BLAS (Debian: libblas3)";
  const std::filesystem::path other = freshDir("other_blas");
  std::filesystem::copy_file(reference, other / "libblas.so.3");
  const std::string args = "run " + (kTestData / "scenarios/stop_behind.yaml").string() + " --duration 8";
  const RunOutput pinned = runPfdrive(args, "blas_pinned");
  const RunOutput path = runPfdrive(args, "blas_path", "env LD_LIBRARY_PATH=" + other.string());
  const RunOutput forced =
      runPfdrive(args, "blas_forced",
                 // A sanitized pfdrive's runtime would refuse a library loaded before it.
                 "env ASAN_OPTIONS=verify_asan_link_order=0 LD_PRELOAD=" + (other / "libblas.so.3").string());
  ASSERT_EQ(pinned.exit_code, 0) << pinned.output;
  ASSERT_EQ(path.exit_code, 0) << path.output;
  ASSERT_EQ(forced.exit_code, 0) << forced.output;
  EXPECT_EQ(pinned.output.find("not the reference libraries"), std::string::npos) << pinned.output;
  EXPECT_EQ(path.output.find("not the reference libraries"), std::string::npos) << path.output;
  EXPECT_EQ(slurp(pinned.out_dir / "metrics.json"), slurp(path.out_dir / "metrics.json"));
  EXPECT_NE(forced.output.find("the NMPC runs on BLAS " + std::filesystem::canonical(other / "libblas.so.3").string()),
            std::string::npos)
      << forced.output;
}

}  // namespace
}  // namespace pfdrive::test
