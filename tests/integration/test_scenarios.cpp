// The scenarios of scenarios/ beyond the paper's, shortened, with the default planner (pf + NMPC,
// deterministic budget) on real headless SUMO: each must show what it is there to test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include "eval/events.hpp"
#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

using eval::EventKind;

std::string scenario(const std::string& name) { return (kSourceRoot / "scenarios" / name).string(); }

// Lane changes of every OV, from fcd.xml (one <vehicle .../> line per vehicle and step; lane="edge_N").
int ovLaneChanges(const RunOutput& r) {
  std::ifstream in(r.out_dir / "fcd.xml");
  std::map<std::string, char> lane;
  int changes = 0;
  for (std::string line; std::getline(in, line);) {
    const auto id = line.find("<vehicle id=\"");
    const auto ln = line.find(" lane=\"");
    if (id == std::string::npos || ln == std::string::npos) continue;
    const std::string name = line.substr(id + 13, line.find('"', id + 13) - id - 13);
    const auto end = line.find('"', ln + 7);
    if (name == "ego" || end == std::string::npos || end == 0) continue;
    const char l = line[end - 1];
    const auto [it, fresh] = lane.emplace(name, l);
    if (!fresh && it->second != l) ++changes;
    it->second = l;
  }
  return changes;
}

// No contact, no departure, and at most `brake_fallbacks` cycles that found no safe branch.
void expectSafe(const RunOutput& r, int brake_fallbacks = 0) {
  const auto m = readMetrics(r);
  EXPECT_EQ(m["planner"], "pf");
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  EXPECT_LE(m["fallbacks_brake"].get<int>(), brake_fallbacks);
}

TEST(Scenarios, CutInCloseAheadIsAbsorbedWithoutCollision) {
  // cutter_a (17 m/s, outer lane) overtakes the ego and is asked from t = 6 s to change into the ego's
  // lane: SUMO does it as soon as its safe-gap rule allows, a few metres ahead of the ego.
  const RunOutput r = runPfdrive("run " + scenario("cut_in.yaml") + " --duration 30", "sc_cut_in");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // The cut-in is absorbed by plans; cutter_a's stop from 17 m/s at 3 m/s^2 that follows at 18 s, with
  // cutter_b closing in beside, may take one brake fallback, an emergency counted as a comfort exception.
  expectSafe(r, 1);
  for (const auto& e : readMetrics(r)["comfort"]["comfort_exceptions"]) {
    EXPECT_GE(e["t_start_s"].get<double>(), 18.0) << e.dump();
  }
  const std::vector<eval::TraceSample> rows = eval::readTraceSamples(r.out_dir / "trace.csv");
  // The first row with cutter_a as the leader in the ego's lane: the cut-in.
  const auto cut = std::find_if(rows.begin(), rows.end(), [](const auto& s) { return s.lead_ov == "cutter_a"; });
  ASSERT_NE(cut, rows.end()) << "cutter_a never got ahead of the ego in its lane";
  EXPECT_GT(cut->t_s, 6.0);
  EXPECT_LT(cut->t_s, 18.0);
  EXPECT_LT(cut->lead_gap_m, 10.0);  // close ahead: bumper to bumper
  EXPECT_GT(cut->lead_gap_m, 0.0);
  // The ego was at about its nominal 14 m/s and had to give way: it slowed by more than 2 m/s within
  // 5 s of the cut-in.
  double v_min = cut->v_mps;
  for (auto it = cut; it != rows.end() && it->t_s < cut->t_s + 5.0; ++it) v_min = std::min(v_min, it->v_mps);
  EXPECT_GT(cut->v_mps, 13.0);
  EXPECT_LT(v_min, cut->v_mps - 2.0);
  EXPECT_GT(readMetrics(r)["min_gap_m"].get<double>(), 0.5);
}

TEST(Scenarios, DenseTrafficWithSumoLaneChangesIsSafeAndKeepsMoving) {
  const RunOutput r = runPfdrive("run " + scenario("dense_traffic.yaml") + " --duration 60", "sc_dense");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Among 15 OVs changing lanes by themselves, a cycle may find no branch that keeps clear of all of them
  // and the lane-entry rule (seeds 1-3 over the whole scenario: 3, 0, 0 such cycles, all in the first 60 s
  // on seed 1); the brake fallback takes those cycles.
  expectSafe(r, 3);
  const auto m = readMetrics(r);
  EXPECT_GT(m["mean_speed_mps"].get<double>(), 9.0);
  EXPECT_GT(m["min_gap_m"].get<double>(), 0.3);
  // The traffic is really around the ego: it passed OVs, OVs came within 3 m of its body (beside it as
  // either passed the other), and the OVs changed lanes by themselves (SUMO's model: fcd.xml shows each
  // OV's lane).
  const std::vector<eval::Event> events = eval::readEventsCsv(r.out_dir / "events.csv");
  const auto passes =
      std::count_if(events.begin(), events.end(), [](const auto& e) { return e.kind == EventKind::kPassed; });
  EXPECT_GE(passes, 2);
  EXPECT_LT(m["min_gap_m"].get<double>(), 3.0);
  EXPECT_GE(ovLaneChanges(r), 2);
}

TEST(Scenarios, StopAndGoWaveStopsTheEgoAndItDrivesOffAgain) {
  // Both lanes' platoons brake to standstill from t = 20 s, front first, and drive off from t = 32 s.
  const RunOutput r = runPfdrive("run " + scenario("stop_and_go.yaml") + " --duration 50", "sc_stop_and_go");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectSafe(r);
  EXPECT_GT(readMetrics(r)["min_gap_m"].get<double>(), 0.5);
  const Trace t = readTrace(r);
  // Nearly stopped during the wave (t in 20..40 s), at least 7 m/s again by its end (t = 50 s).
  double v_min = 1e9, v_end = 0.0;
  for (std::size_t i = 0; i < t.rows; ++i) {
    if (t["t_s"][i] >= 20.0 && t["t_s"][i] <= 40.0) v_min = std::min(v_min, t["v_mps"][i]);
    if (t["t_s"][i] >= 45.0) v_end = std::max(v_end, t["v_mps"][i]);
  }
  EXPECT_LT(v_min, 1.0);
  EXPECT_GT(v_end, 7.0);
}

TEST(Scenarios, ThreeLanesOvertakesOnTheLeftThenOnTheRight) {
  // Middle lane preferred. mid_a is slow with right_a beside it: pass on the left (lane 2). Then
  // mid_b is slow with left_b beside it: pass on the right (lane 0). Both back to the middle.
  const RunOutput r = runPfdrive("run " + scenario("three_lane.yaml") + " --duration 90", "sc_three_lane");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  expectSafe(r);
  // Both directions in the trace's lane column: a change to a higher index (CLL) and to a lower one (CLR).
  const Trace t = readTrace(r);
  bool left = false, right = false;
  for (std::size_t i = 1; i < t.rows; ++i) {
    if (t["lane"][i] < 0 || t["lane"][i - 1] < 0) continue;
    left = left || t["lane"][i] > t["lane"][i - 1];
    right = right || t["lane"][i] < t["lane"][i - 1];
  }
  EXPECT_TRUE(left);
  EXPECT_TRUE(right);
  // And in the order of the design, each OV passed from the side lane.
  const std::vector<eval::Event> events = eval::readEventsCsv(r.out_dir / "events.csv");
  const auto seq = eval::findInOrder(events, {{EventKind::kLaneChange, "", 1, 2},
                                              {EventKind::kPassed, "mid_a"},
                                              {EventKind::kReturnedToPreferred, "", 2, 1},
                                              {EventKind::kLaneChange, "", 1, 0},
                                              {EventKind::kPassed, "mid_b"},
                                              {EventKind::kReturnedToPreferred, "", 0, 1}});
  EXPECT_TRUE(seq.has_value()) << slurp(r.out_dir / "events.csv");
}

}  // namespace
}  // namespace pfdrive::test
