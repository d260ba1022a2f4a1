// Open routes on real headless SUMO: a route that does not close into a lap (sumo_nets/open2), which every
// planner drives to its end, where the run ends with status arrived (a success).
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace pfdrive::test
