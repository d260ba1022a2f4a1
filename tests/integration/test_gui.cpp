// `pfdrive run --gui`: the same run in sumo-gui under Xvfb, with the live view drawn and a screenshot of it;
// and the errors when no display can be had, which must come quickly, never as a hang.
#include <gtest/gtest.h>

#include <chrono>
#include <sstream>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

const std::string kScenario = (kSourceRoot / "scenarios/traffic_jam.yaml").string();

bool haveCommand(const std::string& name) { return runShell("command -v " + name, ">/dev/null 2>&1").exit_code == 0; }

// Pixels of the screenshot in the plan's green (0, 200, 0) and in the particles' blue (30, 120, 255 at
// alpha 160: over the black road (19, 75, 160), over the green (19, 147, 160)).
struct Pixels {
  long plan_green = -1;
  long particle_blue = -1;
};

Pixels countPixels(const std::filesystem::path& png) {
  const std::string script =
      "import sys, numpy as n, matplotlib.image as m\n"
      "a = (m.imread(sys.argv[1])[:, :, :3] * 255).round().astype(int)\n"
      "r, g, b = a[:, :, 0], a[:, :, 1], a[:, :, 2]\n"
      "print(int(((r < 60) & (g > 150) & (b < 60)).sum()), int(((b > 140) & (r < 120)).sum()))\n";
  const CommandOutput out = runShell("/usr/bin/python3 -c '" + script + "' " + png.string());
  Pixels p;
  std::istringstream(out.text) >> p.plan_green >> p.particle_blue;
  return p;
}

TEST(Gui, RunUnderXvfbMatchesHeadlessAndDrawsThePlan) {
  if (!haveCommand("xvfb-run")) GTEST_SKIP() << "xvfb-run is not installed (Debian package xvfb)";
  if (!haveCommand("sumo-gui")) GTEST_SKIP() << "sumo-gui is not installed (Debian package sumo)";
  const std::string args = "run " + kScenario + " --duration 5";
  const RunOutput headless = runPfdrive(args, "gui_headless");
  ASSERT_EQ(headless.exit_code, 0) << headless.output;

  const auto png = freshDir("gui_screenshot") / "view.png";
  // timeout: a sumo-gui that never answers fails the test instead of hanging it.
  const RunOutput gui = runPfdrive(args + " --gui --screenshot " + png.string(), "gui_run",
                                   "timeout 120 xvfb-run -a -s '-screen 0 1280x1024x24'");
  ASSERT_EQ(gui.exit_code, 0) << gui.output;
  for (const char* f : {"metrics.json", "trace.csv", "plans.csv", "fcd.xml", "sumo.log"}) {
    EXPECT_TRUE(std::filesystem::is_regular_file(gui.out_dir / f)) << f;
  }
  // 5 s at 25 ms: 201 rows, t = 0 ... 5 s, in both.
  EXPECT_EQ(readTrace(gui).rows, readTrace(headless).rows);
  EXPECT_EQ(readTrace(gui).rows, 201u);

  // The screenshot: a real image of the window, with the plan's line and the particles in it.
  ASSERT_TRUE(std::filesystem::is_regular_file(png)) << gui.output;
  EXPECT_GT(std::filesystem::file_size(png), 4000u);
  const PngInfo info = readPngHeader(png);
  ASSERT_TRUE(info.valid);
  EXPECT_GT(info.width, 600u);
  EXPECT_GT(info.height, 300u);
  const Pixels pixels = countPixels(png);
  EXPECT_GT(pixels.plan_green, 500) << "no plan drawn in " << png;
  EXPECT_GT(pixels.particle_blue, 100) << "no particles drawn in " << png;
}

TEST(Gui, WithoutDisplayIsBadInput) {
  const RunOutput r = runPfdrive("run " + kScenario + " --duration 1 --gui", "gui_no_display", "env -u DISPLAY");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--gui: no X display"), std::string::npos) << r.output;
}

TEST(Gui, DisplayThatDoesNotAnswerIsASimulatorErrorAtOnce) {
  if (!haveCommand("sumo-gui")) GTEST_SKIP() << "sumo-gui is not installed (Debian package sumo)";
  // No X server listens on display 9999: sumo-gui ends at once, and so must the run.
  const auto start = std::chrono::steady_clock::now();
  const RunOutput r =
      runPfdrive("run " + kScenario + " --duration 1 --gui", "gui_bad_display", "timeout 60 env DISPLAY=:9999");
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("sumo-gui ended"), std::string::npos) << r.output;
  EXPECT_LT(wall_s, 20.0);
}

TEST(Gui, ScreenshotNeedsGui) {
  const RunOutput r =
      runPfdrive("run " + kScenario + " --duration 1 --screenshot " + freshPath("x.png").string(), "gui_shot_only");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--screenshot: needs --gui"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace pfdrive::test
