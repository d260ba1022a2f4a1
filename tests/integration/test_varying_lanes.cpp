// Roads whose lanes vary, on real headless SUMO with SUMO's own traffic: the on-ramp merge and the lane drop
// of sumo_nets (SUMO's internal links, flows of 1 600 veh/h), and a street whose lanes for pedestrians and
// buses are no lanes of the ego's.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

std::set<std::string> egoLanesInSumo(const RunOutput& r) {
  std::set<std::string> lanes;
  for (const FcdRecord& f : fcdRecords(r, "ego")) lanes.insert(f.lane);
  return lanes;
}

TEST(VaryingLanes, ThePfPlannerMergesFromTheOnRampAndArrives) {
  const RunOutput r = runPfdrive("run " + (kSourceRoot / "scenarios/merge.yaml").string() + " -q", "merge_pf");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_EQ(m["collisions_ego_at_fault"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  EXPECT_GE(m["lane_changes"].get<int>(), 1);
  // Down the ramp, along the acceleration lane, off it into the main road's lanes before it ended.
  const std::set<std::string> lanes = egoLanesInSumo(r);
  EXPECT_TRUE(lanes.count("ramp_0") && lanes.count("merge_0")) << testing::PrintToString(lanes);
  EXPECT_TRUE(lanes.count("out_0") || lanes.count("out_1")) << testing::PrintToString(lanes);
  // SUMO holds the ego's own speed through the junctions' internal lanes as well.
  const EgoSpeedInSumo e = egoSpeedInSumo(r);
  EXPECT_EQ(e.unmatched, 0u);
  EXPECT_LE(e.max_abs_dv, 0.01) << "at t = " << e.worst_t_s;
  EXPECT_GE(e.edge_switches, 2);
  // The ego entered when SUMO's traffic had run for ego.depart_s = 60 s.
  const std::vector<FcdRecord> ego = fcdRecords(r, "ego");
  ASSERT_FALSE(ego.empty());
  EXPECT_NEAR(ego.front().time, 60.0, 0.05);
}

TEST(VaryingLanes, ThePfPlannerLeavesTheEndingLaneInTimeAndArrives) {
  const RunOutput r = runPfdrive("run " + (kSourceRoot / "scenarios/lane_drop.yaml").string() + " -q", "lane_drop_pf");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_EQ(m["collisions_ego_at_fault"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  // It started in the right lane (road lane 0, SUMO's three_0), which ends at s = 600 m: it was out of it
  // by then, and drove on in the two lanes that continue.
  const Trace t = readTrace(r);
  double last_s_in_lane0 = 0.0;
  for (std::size_t i = 0; i < t.rows; ++i) {
    if (t["lane"][i] == 0) last_s_in_lane0 = std::max(last_s_in_lane0, t["s_m"][i]);
  }
  EXPECT_GT(last_s_in_lane0, 0.0);
  EXPECT_LT(last_s_in_lane0, 600.0 - 4.0);
  const std::set<std::string> lanes = egoLanesInSumo(r);
  EXPECT_TRUE(lanes.count("two_0") || lanes.count("two_1")) << testing::PrintToString(lanes);
}

TEST(VaryingLanes, ASumocfgRunsOnTheLaneDropWithAnEgoRoute) {
  const std::string cfg = (kSourceRoot / "scenarios/lane_drop.sumocfg").string();
  const RunOutput r =
      runPfdrive("run --sumocfg " + cfg + " --ego-route \"three two\" --ego-depart 30 -q", "lane_drop_cli");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["scenario"], "lane_drop");
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_EQ(m["collisions_ego_at_fault"], 0);
  EXPECT_EQ(m["road_departures"], 0);
}

TEST(VaryingLanes, LanesClosedToCarsAreNoLanesOfTheRoad) {
  // SUMO's lane 0 is a sidewalk and lane 1 a bus lane: the ego's lanes 0 and 1 are SUMO's 2 and 3.
  const RunOutput r = runPfdrive("run " + testData("scenarios/street_bus_lane.yaml") + " -q", "street_bus_lane");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  EXPECT_GE(m["lane_changes"].get<int>(), 1);  // past the slow OV
  EXPECT_EQ(egoLanesInSumo(r), (std::set<std::string>{"street_2", "street_3"}));
  // The OV of lane 0 went into SUMO's lane 2.
  const std::vector<FcdRecord> ov = fcdRecords(r, "slow");
  ASSERT_FALSE(ov.empty());
  EXPECT_EQ(ov.front().lane, "street_2");
}

TEST(VaryingLanes, AStartOnALaneThatIsNotThereIsBadInputNamingIt) {
  const RunOutput r = runPfdrive("run " + testData("scenarios/ov_lane_ended.yaml") + " -q", "ov_lane_ended");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lastLine(r.output), "pfdrive: error: " + testData("scenarios/ov_lane_ended.yaml") +
                                    ": ovs[0].lane: lane 0 does not exist at s_m 700 (lanes 1-2 there)");
}

}  // namespace
}  // namespace pfdrive::test
