// SUMO's own example scenarios (tools/game of sumo-tools), which no one on this project wrote: their nets and
// their demand, with the ego in the place of one of their cars or on a route of their net.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "integration/run_helpers.hpp"

namespace pfdrive::test {
namespace {

namespace fs = std::filesystem;

fs::path sumoGame() {
  const char* home = std::getenv("SUMO_HOME");
  return fs::path(home != nullptr ? home : "/usr/share/sumo") / "tools" / "game";
}

// A .sumocfg of SUMO's crossing example (game/cross): three lanes into the junction on each approach (right,
// straight on, left), one lane out. The game's lights stay red until the player switches them; here the net's
// own fixed-time program runs instead, as in any SUMO run without the game.
std::string crossConfig(const std::string& name) {
  const fs::path game = sumoGame() / "cross";
  const fs::path dir = freshDir(name + "_config");
  const fs::path cfg = dir / "cross.sumocfg";
  std::ofstream(cfg) << "<configuration>\n  <input>\n"
                     << "    <net-file value=\"" << (game / "cross.net.xml").string() << "\"/>\n"
                     << "    <route-files value=\"" << (game / "cross.rou.xml").string() << "\"/>\n"
                     << "  </input>\n</configuration>\n";
  return cfg.string();
}

TEST(SumoExamples, AtSumosCrossingThePfPlannerDrivesStraightOnThroughTheMiddleLaneAndTurns) {
  if (!fs::exists(sumoGame() / "cross" / "cross.net.xml")) GTEST_SKIP() << "sumo-tools' game examples are missing";
  // Straight on, the middle of the three lanes leads into the one lane beyond, whose start lies about as near
  // the end of the right-turn lane: the road ended the straight-on lane at the stop line, and the ego, in the
  // place of a car of the straight-on flow, stood there for the whole run. Then a left and a right turn.
  struct Case {
    std::string ego;
    int seed;
  };
  for (const Case& c :
       {Case{"--ego-id 1_horizontal.1", 2}, Case{"--ego-id 1_left.1", 1}, Case{"--ego-route \"1fi 1si 3o 3fo\"", 3}}) {
    const std::string name = "sumo_cross_" + std::to_string(c.seed);
    const RunOutput r = runPfdrive(
        "run --sumocfg " + crossConfig(name) + " " + c.ego + " --seed " + std::to_string(c.seed) + " --duration 300 -q",
        name);
    ASSERT_EQ(r.exit_code, 0) << c.ego << "\n" << r.output;
    const auto m = readMetrics(r);
    EXPECT_EQ(m["status"], "arrived") << c.ego;
    EXPECT_EQ(m["collisions_ego_at_fault"], 0) << c.ego;
    EXPECT_EQ(m["road_departures"], 0) << c.ego;
  }
}

}  // namespace
}  // namespace pfdrive::test
