// The `sumo` driver on real headless SUMO: the ego is an ordinary SUMO vehicle, driven by SUMO's own
// car-following and lane-change models, judged by the same metrics as every planner.
#include <gtest/gtest.h>

#include <string>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

TEST(SumoDriver, SumoDrivesTheEgoRoundTheSlowOvToTheEndOfTheRoad) {
  const RunOutput r = runPfdrive("run " + testData("scenarios/open_road.yaml") + " --planner sumo -q", "sumo_open");
  // It overtakes and stays in the left lane: open_road's min_lane_changes of 2 is missed (exit 1).
  ASSERT_EQ(r.exit_code, 1) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["planner"], "sumo");
  EXPECT_EQ(m["lane_changes"], 1);
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  // SUMO's speed is the trace's: nothing of pfdrive's moved it.
  const EgoSpeedInSumo e = egoSpeedInSumo(r);
  EXPECT_LE(e.max_abs_dv, 1e-3) << "at t = " << e.worst_t_s;  // the files' rounding
  EXPECT_GT(e.steps, 100u);
}

TEST(SumoDriver, ItsLaneChangeParametersAreSumos) {
  // lcSpeedGain 0: no change for speed, so it follows the slow OV (8 m/s) to the end.
  const RunOutput r = runPfdrive("run " + testData("scenarios/open_road_sumo_keeps_lane.yaml") + " -q", "sumo_keeps");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_EQ(m["lane_changes"], 0);
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_LT(m["mean_speed_mps"].get<double>(), 9.0);
}

TEST(SumoDriver, MergesFromTheOnRampInSumosTraffic) {
  const RunOutput r =
      runPfdrive("run " + (kSourceRoot / "scenarios/merge.yaml").string() + " --planner sumo -q", "sumo_merge");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_EQ(m["collisions_ego_at_fault"], 0);
  EXPECT_EQ(m["road_departures"], 0);
}

TEST(SumoDriver, AnUnknownTypeIsBadInputNamingTheKey) {
  const std::string file = testData("scenarios/sumo_driver_unknown_type.yaml");
  const RunOutput r = runPfdrive("run " + file + " -q", "sumo_unknown_type");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lastLine(r.output),
            "pfdrive: error: " + file +
                ": ego.driver.sumo.type: \"no_such_type\" is not a vType of the scenario's SUMO demand");
}

}  // namespace
}  // namespace pfdrive::test
