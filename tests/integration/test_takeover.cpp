// Taking over a vehicle of SUMO's demand (ego.sumo_id, --ego-id) on real headless SUMO: the ego enters where
// and when SUMO departs that vehicle, drives its route under its id, and arrives.
#include <gtest/gtest.h>

#include <string>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

TEST(Takeover, TheEgoTakesOverACarOfTheFlowAndDrivesItsRouteUnderItsId) {
  const RunOutput r = runPfdrive("run " + testData("scenarios/takeover.yaml") + " -q", "takeover");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  // cars.2 stood ahead from 2 s to 30 s: the ego went round it.
  EXPECT_GE(m["lane_changes"], 1);
  // SUMO has no vehicle "ego": cars.3 is the ego, from its departure (the flow's period 7 s: at 21 s, at the
  // flow's 9 m/s) to the end of its route.
  EXPECT_TRUE(fcdRecords(r, "ego").empty());
  const std::vector<FcdRecord> ego = fcdRecords(r, "cars.3");
  ASSERT_FALSE(ego.empty());
  EXPECT_NEAR(ego.front().time, 21.0, 0.05);
  const Trace t = readTrace(r);
  EXPECT_NEAR(t["v_mps"].front(), 9.0, 1e-6);
  const EgoSpeedInSumo e = egoSpeedInSumo(r, "cars.3", 1);
  EXPECT_LE(e.max_abs_dv, 0.01) << "at t = " << e.worst_t_s;
  EXPECT_EQ(e.unmatched, 0u);
}

TEST(Takeover, EgoIdTakesOverACarOfTheOnRampAndMergesIntoSumosTraffic) {
  const RunOutput r = runPfdrive(
      "run --sumocfg " + (kSourceRoot / "scenarios/merge.sumocfg").string() + " --ego-id onramp.5 -q", "takeover_ramp");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_EQ(m["collisions_ego_at_fault"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  EXPECT_GT(m["distance_m"].get<double>(), 1100.0);  // the ramp, the merge and the road on to its end
  EXPECT_FALSE(fcdRecords(r, "onramp.5").empty());
}

TEST(Takeover, AVehicleTheDemandNeverDepartsOrAClashOfOptionsIsBadInput) {
  const std::string cfg = testData("demand/open2.sumocfg");
  const std::string out = " --out " + (freshDir("takeover_bad") / "run").string();
  const CommandOutput none =
      runShell(std::string(PFDRIVE_BINARY) + " run -q --sumocfg " + cfg + " --ego-id cars.99" + out);
  EXPECT_EQ(none.exit_code, 2) << none.text;
  // The flow ends at 120 s; its last vehicle departs at 119 s and the last leaves the road by 207 s.
  EXPECT_EQ(lastLine(none.text), "pfdrive: error: " + cfg +
                                     ": --ego-id: SUMO's demand departs no vehicle \"cars.99\" (none is left to "
                                     "depart at t = 207 s; a flow's vehicles are \"<flow id>.<n>\")");
  const CommandOutput both =
      runShell(std::string(PFDRIVE_BINARY) + " run -q --sumocfg " + cfg + " --ego-id cars.1 --ego-route in" + out);
  EXPECT_EQ(both.exit_code, 2) << both.text;
  EXPECT_EQ(lastLine(both.text), "pfdrive: error: --ego-id: give either --ego-route or --ego-id");
  const CommandOutput depart =
      runShell(std::string(PFDRIVE_BINARY) + " run -q --sumocfg " + cfg + " --ego-id cars.1 --ego-depart 5" + out);
  EXPECT_EQ(depart.exit_code, 2) << depart.text;
  EXPECT_EQ(lastLine(depart.text),
            "pfdrive: error: --ego-depart: not with --ego-id (the ego departs when SUMO departs that vehicle)");
  const CommandOutput alone = runShell(std::string(PFDRIVE_BINARY) + " run -q --ego-id cars.1" + out);
  EXPECT_EQ(alone.exit_code, 2) << alone.text;
  EXPECT_EQ(lastLine(alone.text), "pfdrive: error: --ego-id: needs --sumocfg (in a scenario: ego.sumo_id)");
}

// A standing start at the head of the on-ramp, where SUMO's flow departs its own cars: the ego enters once
// the first of them has cleared the spot, and merges from the acceleration lane.
TEST(Takeover, AnEgoRouteStartBlockedByTheFlowWaitsForItAndMerges) {
  const RunOutput r = runPfdrive(
      "run --sumocfg " + (kSourceRoot / "scenarios/merge.sumocfg").string() + " --ego-route \"ramp merge out\" -q",
      "ramp_standing");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  const std::vector<FcdRecord> ego = fcdRecords(r, "ego");
  ASSERT_FALSE(ego.empty());
  EXPECT_GT(ego.front().time, 0.0);
}

}  // namespace
}  // namespace pfdrive::test
