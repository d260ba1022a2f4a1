// Open routes on real headless SUMO: a route that does not close into a lap (sumo_nets/open2), which every
// planner drives to its end, where the run ends with status arrived (a success).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

const std::string kOpenRoad = testData("scenarios/open_road.yaml");
constexpr double kRouteEndS_m = 796.3;  // the reference line's length of in, curve and out

TEST(OpenRoutes, ThePfPlannerOvertakesAndArrivesAtTheEndOfTheRoute) {
  const RunOutput r = runPfdrive("run " + kOpenRoad + " -q", "open_pf");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_TRUE(m["expectations_met"].get<bool>());
  // Arrived long before duration_s (120 s): 786 m at about 14 m/s.
  EXPECT_LT(m["sim_time_s"].get<double>(), 80.0);
  EXPECT_GT(m["distance_m"].get<double>(), kRouteEndS_m - 10.0 - 5.0);
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  EXPECT_GE(m["lane_changes"].get<int>(), 2);
  // SUMO holds the ego's own speed on the open route too, across its edges and lane changes.
  const EgoSpeedInSumo e = egoSpeedInSumo(r);
  EXPECT_EQ(e.unmatched, 0u);
  EXPECT_LE(e.max_abs_dv, 0.01) << "at t = " << e.worst_t_s;
  EXPECT_GE(e.edge_switches, 2);
  EXPECT_GE(e.lane_switches, 2);
}

TEST(OpenRoutes, EveryBaselineArrivesWithoutCollisionOrDeparture) {
  for (const std::string planner : {"lanekeep", "rrt", "sst", "rrtstar"}) {
    const RunOutput r = runPfdrive("run " + kOpenRoad + " -q --planner " + planner, "open_" + planner);
    // lanekeep never overtakes: it misses min_lane_changes (exit 1) and still arrives.
    EXPECT_EQ(r.exit_code, planner == "lanekeep" ? 1 : 0) << planner << ": " << r.output;
    const auto m = readMetrics(r);
    EXPECT_EQ(m["status"], "arrived") << planner;
    EXPECT_EQ(m["collisions"], 0) << planner;
    EXPECT_EQ(m["road_departures"], 0) << planner;
    if (planner == "lanekeep") {
      // Behind the slow OV all the way: that OV reached the end first and left SUMO, which is no incident.
      EXPECT_TRUE(m["incidents"].empty()) << m["incidents"].dump();
    }
  }
}

TEST(OpenRoutes, FromAndToLetSumoFindTheRoute) {
  const RunOutput r = runPfdrive("run " + testData("scenarios/open_from_to.yaml") + " -q", "open_from_to");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_GT(m["distance_m"].get<double>(), kRouteEndS_m - 10.0 - 5.0);  // along in, curve and out
  // Backwards there is none: bad input naming the key, exit 2.
  const auto dir = freshDir("open_from_to_back");
  const std::string back = (dir / "back.yaml").string();
  std::string text = withAbsoluteNets(slurp(testData("scenarios/open_from_to.yaml")));
  text.replace(text.find("from: in\n"), 9, "from: out\n");
  text.replace(text.find("to: out\n"), 8, "to: in\n");
  std::ofstream(back) << text;
  const CommandOutput bad =
      runShell(std::string(PFDRIVE_BINARY) + " run -q " + back + " --out " + (dir / "run").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.text;
  EXPECT_EQ(lastLine(bad.text),
            "pfdrive: error: " + back + ": SUMO finds no route from \"out\" to \"in\" for a passenger car");
}

// A SUMO user's configuration, no YAML written: the config's net and flow, the ego on --ego-route.
TEST(OpenRoutes, ASumocfgAndAnEgoRouteRunWithoutAScenarioFile) {
  const std::string cfg = testData("demand/open2.sumocfg");
  const RunOutput r =
      runPfdrive("run --sumocfg " + cfg + " --ego-route \"in curve out\" --ego-depart 20 -q", "sumocfg_cli");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["scenario"], "open2");
  EXPECT_EQ(m["planner"], "pf");
  EXPECT_EQ(m["status"], "arrived");
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  // The flow ran for 20 s before the ego entered: its first vehicle is ahead, and fcd.xml has the ego from then.
  const std::vector<FcdRecord> ego = fcdRecords(r, "ego");
  ASSERT_FALSE(ego.empty());
  EXPECT_NEAR(ego.front().time, 20.0, 0.05);
  EXPECT_FALSE(fcdRecords(r, "cars.0").empty());
}

TEST(OpenRoutes, ABadEgoRouteOrConfigIsBadInputNamingIt) {
  const std::string cfg = testData("demand/open2.sumocfg");
  const CommandOutput gap = runShell(std::string(PFDRIVE_BINARY) + " run -q --sumocfg " + cfg +
                                     " --ego-route \"in out\" --out " + (freshDir("sumocfg_gap") / "run").string());
  EXPECT_EQ(gap.exit_code, 2) << gap.text;
  EXPECT_EQ(lastLine(gap.text),
            "pfdrive: error: " + cfg +
                ": --ego-route[1]: edge \"out\" does not follow \"in\" (no lane of \"in\" leads into it)");
  const CommandOutput alone = runShell(std::string(PFDRIVE_BINARY) + " run -q --ego-route in");
  EXPECT_EQ(alone.exit_code, 2) << alone.text;
  EXPECT_EQ(lastLine(alone.text), "pfdrive: error: --ego-route: needs --sumocfg");
  const std::string not_a_config = testData("demand/open2_flows.rou.xml");
  const CommandOutput no_net =
      runShell(std::string(PFDRIVE_BINARY) + " run -q --sumocfg " + not_a_config + " --ego-route in");
  EXPECT_EQ(no_net.exit_code, 2) << no_net.text;
  EXPECT_EQ(lastLine(no_net.text),
            "pfdrive: error: " + not_a_config + ": no <net-file value=\"...\"/> in the configuration");
}

}  // namespace
}  // namespace pfdrive::test
