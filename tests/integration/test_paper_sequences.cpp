// The paper's scenarios (Sec. V) with the PF planner and the NMPC on real headless SUMO: the run's
// events (events.csv, extracted from trace.csv) must show the sequence of behaviours the paper describes
// for Figs. 3 and 4, in order. Shortened to the part of the run that holds the sequence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "eval/events.hpp"
#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

using eval::EventKind;

std::string scenario(const std::string& name) { return (kSourceRoot / "scenarios" / name).string(); }

// OV `id`'s speed in fcd.xml at the SUMO time step nearest to t (the trace's t = 0 is SUMO's first step).
double fcdSpeedAt(const std::vector<std::pair<double, double>>& speeds, double t) {
  double best = std::nan(""), best_dt = 1e9;
  const double t0 = speeds.empty() ? 0.0 : speeds.front().first;
  for (const auto& [time, v] : speeds) {
    if (std::abs(time - t0 - t) < best_dt) {
      best_dt = std::abs(time - t0 - t);
      best = v;
    }
  }
  return best;
}

TEST(PaperSequences, Fig3OvertakingTheStandstillOv) {
  // Sec. V-A, Fig. 3: the ego follows ov_a, ahead in the inner lane within 1 m/s of the ego's nominal speed
  // (not worth passing), which brakes to standstill at t = 20 s (3 m/s^2 from 13.5 m/s: stopped by 24.5 s).
  // The ego changes lane before reaching it, passes it while it stands, and changes back to the inner
  // (preferred) lane.
  const RunOutput r =
      runPfdrive("run " + (kSourceRoot / "tests/data/scenarios/fig3_standstill.yaml").string(), "paper_fig3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<eval::Event> e = eval::readEventsCsv(r.out_dir / "events.csv");
  const std::string listing = slurp(r.out_dir / "events.csv");
  const auto seq = eval::findInOrder(e, {{EventKind::kLaneChange, "ov_a", 1, 0},
                                         {EventKind::kPassed, "ov_a"},
                                         {EventKind::kReturnedToPreferred, "", 0, 1}});
  ASSERT_TRUE(seq.has_value()) << listing;
  const eval::Event& change = e[(*seq)[0]];
  const eval::Event& pass = e[(*seq)[1]];
  // The lane change reacts to the stop (after 20 s), with ov_a still ahead: more than 5 m bumper to bumper.
  EXPECT_GT(change.t_s, 20.0) << listing;
  EXPECT_GT(change.gap_m, 5.0) << listing;
  // ov_a stands when the ego passes it.
  EXPECT_LT(fcdSpeedAt(fcdSpeeds(r, "ov_a"), pass.t_s), 0.5) << listing;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
}

TEST(PaperSequences, AnOvThreeMetresPerSecondSlowerIsPassedWhileItDrives) {
  // overtaking_standstill: ov_a drives at 11 m/s, 3 m/s below the ego's nominal speed, until its stop at
  // t = 20 s. Following it costs ((14 - 11) / 1.5)^2 = 4 per second; the outer lane a quarter of
  // (3.5 / 2)^2 while passing: the ego passes it before it stops.
  const RunOutput r = runPfdrive("run " + scenario("overtaking_standstill.yaml") + " --duration 35", "paper_pass");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<eval::Event> e = eval::readEventsCsv(r.out_dir / "events.csv");
  const std::string listing = slurp(r.out_dir / "events.csv");
  const auto seq = eval::findInOrder(e, {{EventKind::kLaneChange, "ov_a", 1, 0}, {EventKind::kPassed, "ov_a"}});
  ASSERT_TRUE(seq.has_value()) << listing;
  EXPECT_LT(e[(*seq)[0]].t_s, 20.0) << listing;
  EXPECT_EQ(readMetrics(r)["collisions"], 0);
}

TEST(PaperSequences, Fig4TrafficJamFollowsChangesLaneOvertakesAndReturns) {
  // Sec. V-B, Fig. 4: the ego slows down behind the slow OV of the inner lane, keeping its safety
  // distance; when the OV beside it in the outer lane speeds up (ov_outer: 6 -> 10 m/s at t = 40 s) it
  // changes to the outer lane, overtakes the inner OV, and moves back to the preferred inner lane. The
  // scene is the start of the traffic jam with the outer OV beside the inner one (in traffic_jam.yaml it
  // starts 35 m further on and leaves the outer lane open at once).
  const RunOutput r =
      runPfdrive("run " + (kSourceRoot / "tests/data/scenarios/fig4_traffic_jam.yaml").string(), "paper_fig4");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<eval::Event> e = eval::readEventsCsv(r.out_dir / "events.csv");
  const std::string listing = slurp(r.out_dir / "events.csv");
  const auto seq = eval::findInOrder(e, {{EventKind::kSlowedBehind, "ov_inner"},
                                         {EventKind::kLaneChange, "ov_inner", 1, 0},
                                         {EventKind::kPassed, "ov_inner"},
                                         {EventKind::kReturnedToPreferred, "", 0, 1}});
  ASSERT_TRUE(seq.has_value()) << listing;
  const eval::Event& slowed = e[(*seq)[0]];
  const eval::Event& change = e[(*seq)[1]];
  // It followed in the inner lane (ov_inner at 6 m/s: the safety distance 8 m + 1 s * 6 m/s = 14 m
  // between the boxes along the road, give or take the plan's tracking) and left only after the outer
  // lane sped up.
  EXPECT_GT(slowed.gap_m, 8.0) << listing;
  EXPECT_GT(change.t_s, 40.0) << listing;
  EXPECT_GT(change.t_s, slowed.t_s + 2.0) << listing;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
}

}  // namespace
}  // namespace pfdrive::test
