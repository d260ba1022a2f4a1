// Bad input that reaches the net or the command line: exit 2, one line naming the file (or the flag) and
// the key, never a crash of SUMO or a run that silently does something else.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

TEST(BadInput, NetWithANanInALaneShapeIsRefusedBeforeSumoSeesAVehicle) {
  // moveToXY on such a net aborts the whole process inside libsumo (assertion !ISNAN(lanePos)).
  const RunOutput r = runPfdrive("run " + testData("scenarios/nan_shape_net.yaml"), "bad_nan_net");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(lastLine(r.output), "pfdrive: error: " + testData("scenarios/nan_shape_net.yaml") +
                                    ": net: road: lane 0 of edge 'east': point 1 of its shape is not finite")
      << r.output;
}

TEST(BadInput, NetOnWhichSumoAbortsIsRefusedAndPfdriveLivesOn) {
  // Debian's SUMO fails an assertion loading this net (found by tests/fuzz/fuzz_net.cpp): SIGABRT, exit
  // 134 with no message, before the net was first loaded in a child process.
  const RunOutput r = runPfdrive("run " + testData("scenarios/junction_abort_net.yaml"), "bad_junction_abort");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::string line = lastLine(r.output);
  EXPECT_EQ(
      line.rfind(
          "pfdrive: error: " + testData("scenarios/junction_abort_net.yaml") + ": net: SUMO cannot load the net ", 0),
      0u)
      << line;
  EXPECT_NE(line.find("it aborts"), std::string::npos) << line;
  EXPECT_NE(line.find("Assertion"), std::string::npos) << line;
}

TEST(BadInput, SumosOwnReasonIsOnPfdrivesLine) {
  // SUMO prints why it cannot load the net on stderr and throws "Process Error"-like messages.
  const RunOutput r = runPfdrive("run " + testData("scenarios/corrupt_net.yaml"), "bad_corrupt_reason");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::string line = lastLine(r.output);
  EXPECT_NE(line.find("corrupt_net.yaml: net: SUMO cannot load the net"), std::string::npos) << line;
  EXPECT_NE(line.find("At line/column"), std::string::npos) << line;
}

TEST(BadInput, ABadRunLeavesNoEarlierSuccessInItsDirectory) {
  // A good run, then a bad scenario (exit 2) and a run refused by SUMO, each into the same --out: neither
  // leaves the good run's metrics.json (status ok) beside its own partial files; other files stay.
  const RunOutput good = runPfdrive("run --planner lanekeep --duration 1", "stale_outputs");
  ASSERT_EQ(good.exit_code, 0) << good.output;
  ASSERT_TRUE(std::filesystem::exists(good.out_dir / "metrics.json"));
  std::ofstream(good.out_dir / "notes.txt") << "the user's own file\n";
  for (const std::string scenario :
       {testData("bad_scenarios/duration_zero.yaml"), testData("scenarios/corrupt_net.yaml")}) {
    const CommandOutput bad =
        runShell(std::string(PFDRIVE_BINARY) + " run " + scenario + " --out " + good.out_dir.string());
    EXPECT_EQ(bad.exit_code, 2) << bad.text;
    for (const char* f : {"metrics.json", "timing.json", "trace.csv", "plans.csv", "events.csv"}) {
      EXPECT_FALSE(std::filesystem::exists(good.out_dir / f)) << scenario << ": " << f;
    }
    EXPECT_TRUE(std::filesystem::exists(good.out_dir / "notes.txt"));
  }
}

TEST(BadInput, CommandLineIsHeldToTheScenariosRanges) {
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"--seed 2147483648", "--seed: must be an integer from 0 to 2147483647"},
      {"--seed -1", "--seed"},
      {"--duration 1e12", "--duration: must be a finite number > 0 and <= 86400 s"},
      {"--duration 0.001", "--duration: must be at least one step (step_s = 0.025 s)"},
  };
  for (const Case& c : cases) {
    const RunOutput r = runPfdrive("run " + c.args, "bad_cli");
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(lastLine(r.output).find(c.message), std::string::npos) << c.args << "\n" << r.output;
  }
}

TEST(BadInput, BenchAndSweepNeedAtLeastOneJob) {
  for (const std::string cmd : {"bench " + (kSourceRoot / "scenarios/cut_in.yaml").string(), std::string("sweep")}) {
    for (const char* jobs : {"0", "-3"}) {
      const CommandOutput c = runShell(std::string(PFDRIVE_BINARY) + " " + cmd + " --jobs " + jobs + " --out " +
                                       freshDir("bad_jobs").string());
      EXPECT_EQ(c.exit_code, 2) << cmd << " --jobs " << jobs << "\n" << c.text;
      EXPECT_NE(c.text.find("--jobs"), std::string::npos) << c.text;
    }
  }
}

}  // namespace
}  // namespace pfdrive::test
