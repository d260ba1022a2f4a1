// Junctions on real SUMO: a grid that SUMO's own tools made (tests/data/junctions/make.sh), with a traffic
// light at B1, priority junctions elsewhere and random trips; the ego enters from the command line.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "integration/run_helpers.hpp"

namespace pfdrive::test {
namespace {

// trace.csv's `hold` and `hold_m` cells, and the speed, per row.
struct HoldRow {
  std::string hold;
  double hold_m = 0.0;
  double v_mps = 0.0;
};

std::vector<HoldRow> holdRows(const RunOutput& r) {
  const Trace t = readTrace(r);
  std::vector<HoldRow> rows(t.rows);
  for (std::size_t i = 0; i < t.rows; ++i) {
    rows[i] = {t.text.at("hold")[i], std::isnan(t["hold_m"][i]) ? 0.0 : t["hold_m"][i], t["v_mps"][i]};
  }
  return rows;
}

RunOutput runGrid(const std::string& route, double depart_s, int seed, const std::string& name,
                  const std::string& extra = "") {
  return runPfdrive("run --sumocfg " + testData("junctions/grid3.sumocfg") + " --ego-route \"" + route +
                        "\" --ego-depart " + std::to_string(depart_s) + " --seed " + std::to_string(seed) +
                        " --duration 200 -q " + extra,
                    name);
}

TEST(Junctions, ThePfPlannerTurnsLeftAtTheLightAndRightAtAPriorityJunctionAndArrives) {
  // Four edges: straight over A1, left at the light of B1 (a green that yields to the oncoming traffic),
  // right at the priority junction B2, with the lane changes each turn needs (only one lane turns).
  for (const int seed : {1, 2}) {
    const RunOutput r = runGrid("A0A1 A1B1 B1B2 B2C2", 20.0, seed, "junction_turns_" + std::to_string(seed));
    const auto m = readMetrics(r);
    // SUMO's cars may still run into the ego where it waits (counted, not at its fault): the only
    // expectation such a run may miss is no_collision.
    ASSERT_TRUE(r.exit_code == 0 || (r.exit_code == 1 && m["expectations_failed"].size() == 1 &&
                                     m["expectations_failed"][0].get<std::string>().starts_with("no_collision")))
        << r.output;
    EXPECT_EQ(m["status"], "arrived") << "seed " << seed;
    EXPECT_EQ(m["collisions_ego_at_fault"], 0) << "seed " << seed;
    EXPECT_EQ(m["road_departures"], 0) << "seed " << seed;
  }
}

TEST(Junctions, OnOneLaneEachWayThePfPlannerTurnsRightAndLeftAndArrives) {
  // netgenerate's default of one lane each way (grid4x1), through SUMO's random trips. Each turn's exit leaves
  // the body 0.7 m either side in its lane. The first route turns right at A1, left at B1, right at B2, left
  // at C2; on the second (left at C2, right at B2) the ego, seed 2, stood at the right turn's exit once it had
  // slowed there, until a standing particle turned its wheels before it rolled on. Seed 3 of the second stood
  // at the left turn's exit behind a car that had gone straight on through C2 long before: predicted round our
  // turn into the ego's back, until a car on a junction link that is not ours kept its own heading. On the
  // third (right at B2, left at C2), seed 2 stood at the right turn's exit, its corner within 0.03 m of the
  // margin of a lane that narrows past the junction, until slow particles steered back on a short look-ahead;
  // then at the left turn's exit, as seed 3 of the second did.
  const std::vector<std::pair<std::string, int>> runs = {
      {"A0A1 A1B1 B1B2 B2C2 C2C3", 1}, {"C1C2 C2B2 B2B3", 2}, {"C1C2 C2B2 B2B3", 3}, {"B1B2 B2C2 C2C3", 2}};
  for (const auto& [route, seed] : runs) {
    const RunOutput r =
        runPfdrive("run --sumocfg " + testData("junctions/grid4x1.sumocfg") + " --ego-route \"" + route +
                       "\" --ego-depart 30 --seed " + std::to_string(seed) + " --duration 300 -q",
                   "junction_one_lane_" + std::to_string(seed) + "_" + route.substr(0, 4));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto m = readMetrics(r);
    EXPECT_EQ(m["status"], "arrived") << route;
    EXPECT_EQ(m["collisions"], 0) << route;
    EXPECT_EQ(m["road_departures"], 0) << route;
    EXPECT_EQ(m["lane_changes"], 0) << route;
  }
}

TEST(Junctions, ARedLightHoldsTheEgoShortOfTheStopLineUntilItTurnsGreen) {
  // Entering at 20 s, the ego meets B1's light at red (its approach is green from 45 s of each 90).
  const RunOutput r = runGrid("A1B1 B1C1", 20.0, 1, "junction_red");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(readMetrics(r)["status"], "arrived");
  const std::vector<HoldRow> rows = holdRows(r);
  int red = 0;
  double slowest = 1e9;
  for (const HoldRow& row : rows) {
    if (row.hold != "red light") continue;
    ++red;
    slowest = std::min(slowest, row.v_mps);
    EXPECT_GE(row.hold_m, 0.0);  // its front never past the line while held
  }
  EXPECT_GT(red, 200);      // held for more than 5 s ...
  EXPECT_LT(slowest, 0.1);  // ... and standing
  // Without the rules it does not stop for the light.
  const RunOutput off = runPfdrive("run " + testData("junctions/grid3_no_rules.yaml") + " -q", "junction_red_off");
  ASSERT_EQ(off.exit_code, 0) << off.output;
  for (const HoldRow& row : holdRows(off)) EXPECT_TRUE(row.hold.empty());
}

// The hardest braking of any vehicle but the ego in fcd.xml, from its speeds step to step [m/s^2, <= 0].
double hardestOvBraking(const RunOutput& r) {
  double hardest = 0.0;
  for (const auto& [id, records] : fcdRecordsById(r)) {
    if (id == "ego") continue;
    for (std::size_t i = 1; i < records.size(); ++i) {
      const double dt = records[i].time - records[i - 1].time;
      if (dt > 0.0) hardest = std::min(hardest, (records[i].speed - records[i - 1].speed) / dt);
    }
  }
  return hardest;
}

TEST(Junctions, FoesOnTheEdgesBeforeAShortIncomingLaneAreYieldedTo) {
  // The ego crosses a major street whose lanes into the junction are 9 m long (junctions 30 m apart),
  // with a car every 9 s each way at 13.9 m/s. Seen on the incoming lane alone, a foe was a second from the
  // junction when it first counted: the ego pulled out in front of cars that then braked at SUMO's
  // emergency deceleration (9 m/s^2). With the foes on the lanes before it, back to 100 m, the ego waits
  // for a gap, and no car brakes harder than SUMO's ordinary 4.5 m/s^2.
  for (const int seed : {1, 2}) {
    const RunOutput r =
        runPfdrive("run --sumocfg " + testData("junctions/cross_short.sumocfg") +
                       " --ego-route \"A2B2 B2C2\" --ego-depart 20 --duration 150 -q --seed " + std::to_string(seed),
                   "junction_short_lanes_" + std::to_string(seed));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto m = readMetrics(r);
    EXPECT_EQ(m["status"], "arrived") << "seed " << seed;
    EXPECT_EQ(m["collisions"], 0) << "seed " << seed;
    EXPECT_GT(hardestOvBraking(r), -4.6) << "seed " << seed;
  }
}

}  // namespace
}  // namespace pfdrive::test
