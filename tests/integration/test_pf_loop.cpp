// The PF planner in closed loop with real headless SUMO (deterministic budget), shortened scenarios.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include "planner/registry.hpp"
#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

std::string scenario(const std::string& name) { return (kSourceRoot / "scenarios" / name).string(); }

TEST(PfLoop, OvertakesTheStandstillOvAndReturnsToTheInnerLane) {
  // ov_a brakes to standstill at t = 20 s in the inner lane ahead of the ego.
  const RunOutput r =
      runPfdrive("run " + scenario("overtaking_standstill.yaml") + " --planner pf --duration 60", "pf_overtaking");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  EXPECT_GE(m["lane_changes"].get<int>(), 2);
  EXPECT_EQ(m["planner"], "pf");
  EXPECT_GT(m["planner_cycles"].get<int>(), 90);  // 60 s / 0.6 s = 100 cycles
  const Trace t = readTrace(r);
  // Into the outer lane (0) and back to the inner one (1).
  bool left_inner = false, back = false;
  for (std::size_t i = 0; i < t.rows; ++i) {
    if (t["lane"][i] == 0.0) left_inner = true;
    if (left_inner && t["lane"][i] == 1.0) back = true;
  }
  EXPECT_TRUE(left_inner);
  EXPECT_TRUE(back);
  EXPECT_TRUE(std::filesystem::exists(r.out_dir / "plans.csv"));
}

TEST(PfLoop, TrafficJamMovesOnWithoutCollision) {
  const RunOutput r = runPfdrive("run " + scenario("traffic_jam.yaml") + " --planner pf --duration 60", "pf_jam");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  // lanekeep averages under 7 m/s behind the slow OVs here; the planner must not freeze.
  EXPECT_GT(m["mean_speed_mps"].get<double>(), 7.0);
  EXPECT_EQ(m["fallbacks_brake"], 0);
}

// Every planner, deterministic budget: two runs with the same scenario and seed write the same bytes,
// the second while every core is busy with a CPU hog (no decision may depend on a clock or on load).
class SameSeedSameBytes : public ::testing::TestWithParam<std::string> {};

TEST_P(SameSeedSameBytes, TraceMetricsAndPlansRepeat) {
  const std::string planner = GetParam();
  const std::string args = "run " + scenario("overtaking_standstill.yaml") + " --planner " + planner + " --duration 12";
  const RunOutput a = runPfdrive(args, "det_a_" + planner);
  RunOutput b;
  {
    const CpuHog hog;
    b = runPfdrive(args, "det_b_" + planner);
  }
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  expectSameOutputs(a, b, planner != "lanekeep" && planner != "sumo");  // lanekeep and sumo plan nothing
  // Only timing.json may differ.
  EXPECT_TRUE(std::filesystem::exists(a.out_dir / "timing.json"));
}

// The PF planner's waves of calls (4 per wave) on 1 and on 2 threads, the second run while every core is
// busy: the same bytes.
TEST(PfLoop, SameBytesOnOneAndTwoThreads) {
  std::string text = withAbsoluteNets(slurp(scenario("cut_in.yaml")));
  const std::string driver = "    name: pf\n";
  ASSERT_NE(text.find(driver), std::string::npos);
  text.replace(text.find(driver), driver.size(), driver + "    pf:\n      calls_per_wave: 4\n");
  const auto file = freshDir("threads_scenario") / "cut_in_waves.yaml";
  std::ofstream(file) << text;
  const std::string args = "run " + file.string() + " --planner pf --duration 20";
  const RunOutput a = runPfdrive(args + " --threads 1", "threads_1");
  RunOutput b;
  {
    const CpuHog hog;
    b = runPfdrive(args + " --threads 2", "threads_2");
  }
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  expectSameOutputs(a, b);
}

// The PF kernel's SIMD stages on SSE2 (every x86-64 CPU) and on the widest instruction set of this CPU: the
// same bytes, so a deterministic run repeats on machines with and without AVX2.
TEST(PfLoop, SameBytesOnSse2AndOnTheWidestInstructionSet) {
  const std::string args = "run " + scenario("cut_in.yaml") + " --planner pf --duration 20";
  const RunOutput a = runPfdrive(args, "simd_widest");
  const RunOutput b = runPfdrive(args, "simd_sse2", "env PFDRIVE_SIMD=sse2");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  expectSameOutputs(a, b);
}

TEST(PfLoop, AnUnknownInstructionSetIsBadInput) {
  const RunOutput r =
      runPfdrive("run " + scenario("cut_in.yaml") + " --duration 1", "simd_bad", "env PFDRIVE_SIMD=avx9");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("PFDRIVE_SIMD: 'avx9'"), std::string::npos) << r.output;
}

TEST(PfLoop, ThreadsOutsideTheirRangeAreBadInput) {
  for (const char* threads : {"0", "-1", "100000"}) {
    const RunOutput r =
        runPfdrive("run " + scenario("cut_in.yaml") + " --duration 1 --threads " + threads, "threads_bad");
    EXPECT_EQ(r.exit_code, 2) << threads << ": " << r.output;
    EXPECT_NE(r.output.find("--threads"), std::string::npos) << r.output;
  }
}

// Every planner of the table (planner/registry.hpp): a name without a working factory fails here.
std::vector<std::string> everyPlanner() {
  std::vector<std::string> names;
  for (const planner::PlannerInfo& p : planner::kPlanners) names.emplace_back(p.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(EveryPlanner, SameSeedSameBytes, ::testing::ValuesIn(everyPlanner()));

}  // namespace
}  // namespace pfdrive::test

namespace pfdrive::test {
namespace {

TEST(PfLoop, NmpcTracksThePlanBetterThanFeedForwardUnderPlantMismatch) {
  // traffic_jam's plant lags steering (0.1 s) and speed (0.3 s), offsets the steering by 0.3 deg and
  // adds measurement noise; the NMPC closes the loop every 25 ms, feed-forward does not. The whole
  // 8 minutes at seeds 1 and 2 (~8 s of wall time a run). The two controllers' runs drive in different
  // traffic, so one seed's steering error is partly its traffic's: at seed 1 the NMPC's is 0.1664 against
  // 0.1663 deg, at seed 2 0.132 against 0.158 (seeds 3-5: 0.133-0.147 against 0.169-0.219). Their mean is
  // compared; the lateral error at each seed.
  const std::string args = "run " + (kSourceRoot / "scenarios/traffic_jam.yaml").string() + " --planner pf";
  double nmpc_steer = 0.0;
  double ff_steer = 0.0;
  for (const int seed : {1, 2}) {
    const std::string seeded = args + " --seed " + std::to_string(seed);
    const RunOutput nmpc = runPfdrive(seeded + " --controller nmpc", "pf_nmpc_" + std::to_string(seed));
    const RunOutput ff = runPfdrive(seeded + " --controller feedforward", "pf_ff_" + std::to_string(seed));
    ASSERT_EQ(nmpc.exit_code, 0) << nmpc.output;
    // Feed-forward may miss the scenario's expectations here (it drifts off the road): exit 1, not 2 or 3.
    ASSERT_TRUE(ff.exit_code == 0 || ff.exit_code == 1) << ff.output;
    const auto m = readMetrics(nmpc);
    const auto f = readMetrics(ff);
    EXPECT_EQ(m["controller"], "nmpc");
    EXPECT_EQ(m["collisions"], 0) << "seed " << seed;
    EXPECT_EQ(m["road_departures"], 0) << "seed " << seed;
    // Done-when bounds of the tracker: 0.5 deg of steering, 2 % of the 14 m/s nominal speed.
    EXPECT_LT(m["tracking"]["steer_rmse_deg"].get<double>(), 0.5) << "seed " << seed;
    EXPECT_LT(m["tracking"]["speed_rmse_mps"].get<double>(), 0.02 * 14.0) << "seed " << seed;
    // Against feed-forward: the NMPC keeps the car on the plan's path (lateral 0.028 against 0.030 m, seed 1).
    // Its speed error is not compared: the two runs drive in different traffic, and since the cold solve starts
    // from the plan the NMPC's may be the larger, both far inside the bound above.
    EXPECT_LT(m["tracking"]["lateral_rmse_m"].get<double>(), f["tracking"]["lateral_rmse_m"].get<double>())
        << "seed " << seed;
    nmpc_steer += m["tracking"]["steer_rmse_deg"].get<double>() / 2.0;
    ff_steer += f["tracking"]["steer_rmse_deg"].get<double>() / 2.0;
    EXPECT_TRUE(m.contains("nmpc_failures"));
    // trace.csv carries the plan's reference and the NMPC's prediction.
    const Trace t = readTrace(nmpc);
    EXPECT_TRUE(std::isfinite(t["ref_delta_rad"][t.rows / 2]));
    EXPECT_TRUE(std::isfinite(t["nmpc_v_mps"][t.rows / 2]));
  }
  EXPECT_LT(nmpc_steer, ff_steer);
}

}  // namespace
}  // namespace pfdrive::test
