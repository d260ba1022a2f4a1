// The lanes' speed limits (tests/data/nets/speed_zone: 250 m at 72 km/h, a 200 m zone at 30 km/h, 250 m at
// 72 km/h): every driver of ours slows down to the zone's limit before its front enters it and picks up its
// own speed after it, as SUMO's cars do; --ego-speed sets that speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "integration/run_helpers.hpp"

namespace pfdrive::test {
namespace {

constexpr double kZoneLimitMps = 8.33;

// The fastest SUMO saw the ego on the edge `edge` (fcd.xml).
double fastestOn(const RunOutput& r, const std::string& edge) {
  double v = 0.0;
  for (const FcdRecord& f : fcdRecords(r, "ego")) {
    if (f.lane.rfind(edge + "_", 0) == 0) v = std::max(v, f.speed);
  }
  return v;
}

TEST(SpeedLimits, EveryDriverKeepsToTheZonesLimitAndPicksUpItsSpeedAfterIt) {
  for (const std::string planner : {"pf", "lanekeep", "rrt"}) {
    SCOPED_TRACE(planner);
    const RunOutput r = runPfdrive("run " + testData("scenarios/speed_zone.yaml") + " --planner " + planner + " -q",
                                   "speed_zone_" + planner);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto m = readMetrics(r);
    EXPECT_EQ(m["status"], "arrived");
    EXPECT_EQ(m["road_departures"], 0);
    // At most 0.3 m/s over the zone's limit, by our judge (the lane of the ego's front) and in SUMO.
    EXPECT_LT(m["max_over_lane_limit_mps"].get<double>(), 0.3);
    EXPECT_LT(fastestOn(r, "zone"), kZoneLimitMps + 0.3);
    EXPECT_GT(fastestOn(r, "after"), 12.0);  // towards v_nom, 14 m/s
  }
}

TEST(SpeedLimits, TheEgoSpeedOfTheCommandLineHoldsWithinTheLimits) {
  const std::string run =
      "run --sumocfg " + testData("demand/speed_zone.sumocfg") + " --ego-route \"before zone after\" --planner pf";
  const RunOutput r = runPfdrive(run + " --ego-speed 19 -q", "speed_zone_cli");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(readMetrics(r)["status"], "arrived");
  EXPECT_GT(fastestOn(r, "before"), 16.0);
  EXPECT_LT(fastestOn(r, "zone"), kZoneLimitMps + 0.3);
  EXPECT_GT(fastestOn(r, "after"), 18.0);

  const RunOutput too_fast = runPfdrive(run + " --ego-speed 25 -q", "speed_zone_cli_too_fast");
  EXPECT_EQ(too_fast.exit_code, 2) << too_fast.output;
  EXPECT_EQ(lastLine(too_fast.output),
            "pfdrive: error: --ego-speed: must be above 0 and at most the ego's top speed 20 m/s, got 25");
}

}  // namespace
}  // namespace pfdrive::test
