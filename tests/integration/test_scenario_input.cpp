// Scenario input that only the whole run can refuse: the file itself (a named pipe), and the checks that
// need the net (lane widths, overlaps at the start). Each is bad input: exit 2 and one line naming the
// file and the key, before the loop runs.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

TEST(ScenarioInput, ANamedPipeIsRefusedWithoutWaitingForAWriter) {
  const auto dir = freshDir("scenario_fifo");
  const auto fifo = dir / "scenario.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // A loader that opened the pipe would wait for ever: `timeout` ends it with 124.
  const RunOutput r = runPfdrive("run " + fifo.string(), "scenario_fifo_run", "timeout 20");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lastLine(r.output), "pfdrive: error: " + fifo.string() + ": not a regular file (a named pipe)") << r.output;
}

TEST(ScenarioInput, NetChecksAreBadInput) {
  struct Case {
    std::string file, message;
  };
  const std::vector<Case> cases = {
      {"scenarios/ego_overlaps_ov.yaml", "ovs[0].s_m: overlaps the ego (3 m apart on lane 1, at least 5.5 m needed)"},
      {"scenarios/ov_teleported_onto_ego.yaml",
       "ovs[0].events[0].s_m: overlaps the ego at the start (2 m apart on lane 1, at least 5.5 m needed)"},
      {"scenarios/vehicle_wider_than_lane.yaml",
       "ego.vehicle.width_m: must be <= the width of the narrowest lane (lane 0, 3.5 m), got 3.6"},
  };
  for (const Case& c : cases) {
    const RunOutput r = runPfdrive("run " + testData(c.file) + " --duration 1", "scenario_net_check");
    EXPECT_EQ(r.exit_code, 2) << c.file << "\n" << r.output;
    EXPECT_EQ(lastLine(r.output), "pfdrive: error: " + testData(c.file) + ": " + c.message) << r.output;
  }
}

}  // namespace
}  // namespace pfdrive::test
