// scripts/pfdrive_plot.py (behind `pfdrive plot DIR`) on a real closed-loop run: it writes readable PNGs,
// and bad input is exit 2 naming the file, never a traceback.
#include <gtest/gtest.h>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

std::string plotCommand(const std::filesystem::path& dir) {
  return "python3 " + (kSourceRoot / "scripts/pfdrive_plot.py").string() + " " + dir.string();
}

std::vector<std::filesystem::path> snapshots(const std::filesystem::path& plots) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(plots)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("snapshot_", 0) == 0 && e.path().extension() == ".png") out.push_back(e.path());
  }
  return out;
}

// One run and one plot in one test: ctest runs every test in its own process, in parallel.
TEST(Plot, RunOfThePfPlannerGivesReadablePngs) {
  // 30 s of PF + NMPC on the overtaking scenario: the OV ahead stops at t = 20 s and the planner changes
  // lane around it, so there are events to snapshot.
  const RunOutput run =
      runPfdrive("run " + (kSourceRoot / "scenarios/overtaking_standstill.yaml").string() + " --duration 30", "plot");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const CommandOutput plot = runShell(plotCommand(run.out_dir));
  ASSERT_EQ(plot.exit_code, 0) << plot.text;
  EXPECT_EQ(plot.text.find("Traceback"), std::string::npos) << plot.text;

  const auto plots = run.out_dir / "plots";
  std::vector<std::filesystem::path> figures = snapshots(plots);
  EXPECT_GE(figures.size(), 1u) << "no snapshot_*.png";
  figures.push_back(plots / "profiles.png");
  figures.push_back(plots / "timeline.png");
  for (const auto& f : figures) {
    ASSERT_TRUE(std::filesystem::exists(f)) << f;
    const PngInfo png = readPngHeader(f);
    EXPECT_TRUE(png.valid) << f << ": no PNG signature / IHDR";
    // ~11 in at 130 dpi: at least 1000 px wide; a drawn figure, not an empty canvas, is well over 20 kB.
    EXPECT_GE(png.width, 1000u) << f;
    EXPECT_GT(std::filesystem::file_size(f), 20u * 1024u) << f;
  }
}

TEST(Plot, MissingTraceIsExitTwoNamingTheFile) {
  const auto dir = freshDir("plot_no_trace");
  const CommandOutput r = runShell(plotCommand(dir), "2>&1 >/dev/null");  // keep stderr only
  EXPECT_EQ(r.exit_code, 2) << r.text;
  EXPECT_NE(r.text.find("trace.csv"), std::string::npos) << r.text;
  EXPECT_EQ(r.text.find("Traceback"), std::string::npos) << r.text;
}

}  // namespace
}  // namespace pfdrive::test
