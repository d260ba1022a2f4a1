// The safety sweep's episode generator: repeatable from its seed, and every episode a valid scenario
// within the documented bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "scenario/generator.hpp"
#include "scenario/loader.hpp"

namespace pfdrive::scenario {
namespace {

constexpr double kCircuit_m = 766.0;  // about the default circuit2 net

EpisodeSpec spec(std::uint64_t seed, int index) {
  EpisodeSpec s;
  s.sweep_seed = seed;
  s.index = index;
  s.duration_s = 60.0;
  s.circuit_length_m = kCircuit_m;
  s.net = "circuit2.net.xml";
  s.route = {"bottom", "east", "top", "west"};
  return s;
}

TEST(EpisodeGenerator, SameSeedSameEpisodeOtherSeedOrIndexAnother) {
  EXPECT_EQ(generateEpisode(spec(7, 3)), generateEpisode(spec(7, 3)));
  EXPECT_NE(generateEpisode(spec(7, 3)), generateEpisode(spec(7, 4)));
  EXPECT_NE(generateEpisode(spec(7, 3)), generateEpisode(spec(8, 3)));
}

TEST(EpisodeGenerator, EveryEpisodeIsAValidScenarioWithinTheBounds) {
  const EpisodeBounds b;
  std::set<std::size_t> ov_counts;
  int stops = 0, cut_ins = 0;
  for (int i = 0; i < 300; ++i) {
    const std::string yaml = generateEpisode(spec(1, i), b);
    Scenario s;
    ASSERT_NO_THROW(s = parseScenario(yaml, "ep.yaml", "")) << yaml;
    ASSERT_NO_THROW(validateAgainstRoad(s, 2, kCircuit_m)) << yaml;
    ASSERT_GE(static_cast<int>(s.ovs.size()), b.min_ovs);
    ASSERT_LE(static_cast<int>(s.ovs.size()), b.max_ovs);
    ov_counts.insert(s.ovs.size());
    // In one lane, the vehicle behind has the minimum gap plus the headway at its speed (SUMO inserts it).
    std::vector<Placement> all = {s.ego.start};
    for (const OvSpec& ov : s.ovs) all.push_back(ov.start);
    for (const Placement& a : all) {
      for (const Placement& c : all) {
        if (&a == &c || a.lane != c.lane) continue;
        const double a_behind_c = std::fmod(c.s_m - a.s_m + kCircuit_m, kCircuit_m);
        EXPECT_GE(a_behind_c, b.min_start_gap_m + b.start_headway_s * a.speed_mps - 0.01) << yaml;
      }
    }
    for (const OvSpec& ov : s.ovs) {
      EXPECT_GE(ov.start.speed_mps, b.min_speed_mps);
      EXPECT_LE(ov.start.speed_mps, b.max_speed_mps);
      // In the ego's lane, nothing starts right ahead of it.
      if (ov.start.lane == s.ego.start.lane) EXPECT_GE(ov.start.s_m, b.ego_free_ahead_m);
      double standing_until = -1.0;
      for (const OvEvent& e : ov.events) {
        EXPECT_GE(e.t_s, b.first_event_s);
        EXPECT_LE(e.t_s, s.duration_s);
        if (e.action == EventAction::kStop) {
          ++stops;
          EXPECT_GE(e.decel_mps2, b.min_stop_decel_mps2);
          EXPECT_LE(e.decel_mps2, b.max_stop_decel_mps2);
          standing_until = s.duration_s;
        } else if (e.action == EventAction::kResume) {
          standing_until = -1.0;
        } else {
          // Nothing else happens to an OV while it stands.
          EXPECT_LT(standing_until, 0.0) << yaml;
          cut_ins += e.action == EventAction::kChangeLane ? 1 : 0;
          if (e.action == EventAction::kSetSpeed) {
            EXPECT_GE(e.speed_mps, b.min_speed_mps);
            EXPECT_LE(e.speed_mps, b.max_speed_mps);
          }
        }
      }
    }
  }
  // The draws cover the range: every OV count, and plenty of stops and cut-ins.
  EXPECT_EQ(ov_counts.size(), static_cast<std::size_t>(b.max_ovs - b.min_ovs + 1));
  EXPECT_GT(stops, 100);
  EXPECT_GT(cut_ins, 100);
}

}  // namespace
}  // namespace pfdrive::scenario
