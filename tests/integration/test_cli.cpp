// Exit codes and messages of the command line on bad input, with real SUMO behind it.
#include <gtest/gtest.h>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

std::string data(const std::string& rel) { return (kTestData / rel).string(); }

TEST(Cli, HelpExplainsEveryRunOption) {
  const RunOutput r = runPfdrive("run --help", "help");
  EXPECT_EQ(r.exit_code, 0);
  for (const char* opt : {"--planner", "--seed", "--out", "--duration", "SCENARIO"}) {
    EXPECT_NE(r.output.find(opt), std::string::npos) << opt;
  }
}

TEST(Cli, HelpOfBenchAndSweepGivesTheCiOptionsAndTheExitCodes) {
  for (const std::string sub : {"run", "bench", "sweep"}) {
    const RunOutput r = runPfdrive(sub + " --help", "help_" + sub);
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.output.find("--junit"), std::string::npos) << sub << ": " << r.output;
    EXPECT_NE(r.output.find("Exit codes: 0 "), std::string::npos) << sub << ": " << r.output;
    for (const char* code : {"; 1 ", "; 2 bad input", "; 3 "}) {
      EXPECT_NE(r.output.find(code), std::string::npos) << sub << ": " << code << " in " << r.output;
    }
  }
  const RunOutput bench = runPfdrive("bench --help", "help_bench_score");
  EXPECT_NE(bench.output.find("--min-score"), std::string::npos) << bench.output;
  EXPECT_NE(bench.output.find("crashed"), std::string::npos) << bench.output;
}

TEST(Cli, ALongRunSaysHowFarItIsAtEveryTenthUnlessQuiet) {
  // Runs of 60 s and more: a line at t = 6, 12, ... 54 s; shorter runs and --quiet print none.
  const auto progressLines = [](const std::string& text) {
    int n = 0;
    for (std::size_t at = 0; (at = text.find(": t = ", at)) != std::string::npos; ++at) ++n;
    return n;
  };
  const RunOutput r = runPfdrive("run --planner lanekeep --duration 60", "progress");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(progressLines(r.output), 9) << r.output;
  EXPECT_NE(r.output.find("t = 30 of 60 s (50 %)"), std::string::npos) << r.output;
  EXPECT_EQ(progressLines(runPfdrive("run --planner lanekeep --duration 60 --quiet", "progress_quiet").output), 0);
  EXPECT_EQ(progressLines(runPfdrive("run --planner lanekeep --duration 30", "progress_short").output), 0);
}

TEST(Cli, MissingNetIsBadInputNamingTheFileAndKey) {
  const RunOutput r = runPfdrive("run " + data("scenarios/no_such_net.yaml"), "no_net");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no_such_net.yaml: net"), std::string::npos) << r.output;
}

TEST(Cli, CorruptNetIsBadInput) {
  const RunOutput r = runPfdrive("run " + data("scenarios/corrupt_net.yaml"), "corrupt_net");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("corrupt_net.yaml: net"), std::string::npos) << r.output;
}

TEST(Cli, PreferredLaneTheOneLaneNetLacksIsBadInput) {
  // Lane 1 does not exist on one lane; left out, preferred_lane is 0 there (OnOneLane... in test_closed_loop).
  const RunOutput r = runPfdrive("run " + data("scenarios/one_lane_net.yaml"), "one_lane");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("one_lane_net.yaml: preferred_lane: lane 1 does not exist"), std::string::npos) << r.output;
}

TEST(Cli, LaneTheNetLacksIsBadInput) {
  const RunOutput r = runPfdrive("run " + data("scenarios/lane_missing.yaml"), "lane_missing");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("lane_missing.yaml: ovs[0].lane"), std::string::npos) << r.output;
}

TEST(Cli, UnknownPlannerIsBadInput) {
  const RunOutput r = runPfdrive("run --planner teleport --duration 1", "bad_planner");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--planner"), std::string::npos) << r.output;
}

TEST(Cli, NonPositiveDurationIsBadInput) {
  const RunOutput r = runPfdrive("run --duration -3", "bad_duration");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--duration"), std::string::npos) << r.output;
}

TEST(Cli, MissedExpectationExitsOne) {
  // The stop_behind scenario cannot reach a mean speed of 30 m/s: expectation missed, exit 1.
  const auto dir = freshDir("expect_fail");
  const auto file = dir / "fast.yaml";
  std::string text = withAbsoluteNets(slurp(data("scenarios/stop_behind.yaml")));
  text += "  min_mean_speed_mps: 30\n";
  std::ofstream(file) << text;
  const RunOutput r = runPfdrive("run " + file.string() + " --duration 5", "expect_fail_run");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_EQ(readMetrics(r)["expectations_met"], false);
}

}  // namespace
}  // namespace pfdrive::test
