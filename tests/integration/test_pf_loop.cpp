// The PF planner in closed loop with real headless SUMO (deterministic budget), shortened scenarios.
#include <gtest/gtest.h>

#include <cmath>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

std::string scenario(const std::string& name) { return (kSourceRoot / "scenarios" / name).string(); }

TEST(PfLoop, OvertakesTheStandstillOvAndReturnsToTheInnerLane) {
  // ov_a brakes to standstill at t = 20 s in the inner lane ahead of the ego.
  const RunOutput r = runPfdrive("run " + scenario("overtaking_standstill.yaml") + " --planner pf --duration 60",
                                 "pf_overtaking");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  EXPECT_GE(m["lane_changes"].get<int>(), 2);
  EXPECT_EQ(m["planner"], "pf");
  EXPECT_GT(m["planner_cycles"].get<int>(), 90);  // 60 s / 0.6 s = 100 cycles
  EXPECT_TRUE(m.contains("plan_time_ms"));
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

TEST(PfLoop, SameSeedSameBytesInDeterministicMode) {
  const std::string args = "run " + scenario("overtaking_standstill.yaml") + " --planner pf --duration 20";
  const RunOutput a = runPfdrive(args, "pf_det_a");
  const RunOutput b = runPfdrive(args, "pf_det_b");
  ASSERT_EQ(a.exit_code, 0);
  ASSERT_EQ(b.exit_code, 0);
  EXPECT_EQ(slurp(a.out_dir / "trace.csv"), slurp(b.out_dir / "trace.csv"));
  EXPECT_EQ(slurp(a.out_dir / "plans.csv"), slurp(b.out_dir / "plans.csv"));
}

}  // namespace
}  // namespace pfdrive::test
