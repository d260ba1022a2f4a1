// SUMO's own traffic (the scenario's `sumo` key) on real headless SUMO: route files with flows and a
// vTypeDistribution drive by SUMO's models, the ego sees them within its sensing range, and demand SUMO cannot
// use is refused with exit 2, the key and SUMO's reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "eval/events.hpp"
#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

TEST(SumoDemand, TheEgoDrivesThroughAFlowAndSeesItOnlyWithinItsRange) {
  const RunOutput r = runPfdrive("run " + testData("scenarios/sumo_flows.yaml") + " -q", "sumo_flows");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  // SUMO inserted the flow's vehicles (slow.0, slow.1, ...): fcd.xml has them.
  EXPECT_FALSE(fcdRecords(r, "slow.2").empty());
  // slow.0's events: it stops from t = 10 s at 3 m/s^2 (from at most 10 m/s: standing by 13.4 s) until 20 s.
  const std::vector<FcdRecord> first = fcdRecords(r, "slow.0");
  ASSERT_FALSE(first.empty());
  bool moved_again = false;
  for (const FcdRecord& f : first) {
    if (f.time >= 14.0 && f.time <= 20.0) EXPECT_LT(f.speed, 0.01) << "t = " << f.time;
    if (f.time >= 9.0 && f.time < 10.0) EXPECT_GT(f.speed, 5.0) << "t = " << f.time;
    if (f.time > 25.0 && f.speed > 3.0) moved_again = true;
  }
  EXPECT_TRUE(moved_again);
  // The ego saw some of them, none farther than its 60 m, and at times none at all.
  const std::vector<eval::TraceSample> rows = eval::readTraceSamples(r.out_dir / "trace.csv");
  std::set<std::string> seen;
  int unseen = 0;
  for (const eval::TraceSample& row : rows) {
    if (row.nearest_ov.empty()) {
      ++unseen;
      continue;
    }
    seen.insert(row.nearest_ov);
    EXPECT_LE(std::abs(row.nearest_ds_m), 60.0) << "t = " << row.t_s << ": " << row.nearest_ov;
  }
  EXPECT_TRUE(std::any_of(seen.begin(), seen.end(), [](const std::string& id) { return id.rfind("slow.", 0) == 0; }))
      << "seen: " << seen.size();
  EXPECT_GT(unseen, 0);
  EXPECT_LT(unseen, static_cast<int>(rows.size()));
}

TEST(SumoDemand, ASumocfgBringsItsRouteFilesAndPfdriveSetsTheStep) {
  // The config names the route file relative to itself and a step of 0.1 s; the scenario's 0.025 s holds.
  const RunOutput r =
      runPfdrive("run " + testData("scenarios/sumo_flows_config.yaml") + " --duration 20 -q", "sumo_flows_config");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<FcdRecord> first = fcdRecords(r, "slow.0");
  ASSERT_GE(first.size(), 2u);
  EXPECT_NEAR(first[1].time - first[0].time, 0.025, 1e-9);
}

TEST(SumoDemand, AMissingRouteFileNamesTheKey) {
  const std::string scenario = testData("scenarios/sumo_missing_routes.yaml");
  const RunOutput r = runPfdrive("run " + scenario, "sumo_missing_routes");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lastLine(r.output).rfind("pfdrive: error: " + scenario + ": sumo.routes: file not found: ", 0), 0u)
      << r.output;
}

TEST(SumoDemand, ARouteSumoRefusesIsBadInputWithSumosReasonOnOneLine) {
  const std::string scenario = testData("scenarios/sumo_unknown_edge.yaml");
  const RunOutput r = runPfdrive("run " + scenario, "sumo_unknown_edge");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::string line = lastLine(r.output);
  EXPECT_EQ(line.rfind("pfdrive: error: " + scenario + ": sumo: SUMO cannot load ", 0), 0u) << r.output;
  EXPECT_NE(line.find("unknown_edge.rou.xml"), std::string::npos) << line;
  EXPECT_NE(line.find("The edge 'nowhere' within the route 'lost' is not known."), std::string::npos) << line;
}

}  // namespace
}  // namespace pfdrive::test
