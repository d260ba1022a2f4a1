// pfdrive sweep on a small slice: episodes generated from the seed, run with real SUMO, reported per
// planner; the same seed writes the same episodes.
#include <gtest/gtest.h>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

int shell(const std::string& cmd) {
  const int status = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Sweep, SmallSliceRunsAndReportsPerPlanner) {
  const auto dir = freshDir("sweep");
  const std::string base =
      std::string(PFDRIVE_BINARY) + " sweep --episodes 3 --duration 20 --jobs 2 --planners pf,lanekeep";
  ASSERT_EQ(shell(base + " --out " + (dir / "a").string()), 0);
  const std::string md = slurp(dir / "a/sweep.md");
  EXPECT_NE(md.find("| pf | 3 | 0 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| lanekeep | 3 | 0 |"), std::string::npos) << md;
  // One row per episode and planner, and every run's metrics.
  const std::string csv = slurp(dir / "a/sweep.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 6);
  for (const char* id : {"ep_0000__pf__seed1", "ep_0002__lanekeep__seed1"}) {
    EXPECT_TRUE(std::filesystem::exists(dir / "a/runs" / id / "metrics.json")) << id;
    // No fcd.xml unless asked for: the episode's YAML reruns it.
    EXPECT_FALSE(std::filesystem::exists(dir / "a/runs" / id / "fcd.xml")) << id;
  }
  // With --fcd, every run keeps it; the run's other outputs are the same bytes, and so is the episode run on its
  // own, by `pfdrive run`.
  ASSERT_EQ(shell(std::string(PFDRIVE_BINARY) + " sweep --episodes 1 --duration 20 --planners pf --fcd --out " +
                  (dir / "d").string()),
            0);
  const std::filesystem::path kept = dir / "d/runs/ep_0000__pf__seed1";
  EXPECT_GT(std::filesystem::file_size(kept / "fcd.xml"), 1000u);
  ASSERT_EQ(shell(std::string(PFDRIVE_BINARY) + " run " + (dir / "a/episodes/ep_0000.yaml").string() +
                  " --duration 20 --seed 1 -q --out " + (dir / "alone").string()),
            0);
  for (const char* f : {"trace.csv", "plans.csv", "metrics.json", "events.csv"}) {
    EXPECT_EQ(slurp(kept / f), slurp(dir / "a/runs/ep_0000__pf__seed1" / f)) << f;
    EXPECT_EQ(slurp(kept / f), slurp(dir / "alone" / f)) << f;
  }
  // The same seed gives the same episodes; another seed others.
  ASSERT_EQ(shell(base + " --generate-only --out " + (dir / "b").string()), 0);
  ASSERT_EQ(shell(base + " --generate-only --seed 2 --out " + (dir / "c").string()), 0);
  for (const char* ep : {"ep_0000.yaml", "ep_0001.yaml", "ep_0002.yaml"}) {
    const std::string a = slurp(dir / "a/episodes" / ep);
    EXPECT_GT(a.size(), 200u);
    EXPECT_EQ(a, slurp(dir / "b/episodes" / ep)) << ep;
    EXPECT_NE(a, slurp(dir / "c/episodes" / ep)) << ep;
  }
}

TEST(Sweep, BadOptionsAreBadInput) {
  const std::string out = " --out " + freshPath("sweep_bad").string();
  EXPECT_EQ(shell(std::string(PFDRIVE_BINARY) + " sweep --episodes 0" + out), 2);
  EXPECT_EQ(shell(std::string(PFDRIVE_BINARY) + " sweep --duration 5" + out), 2);
  EXPECT_EQ(shell(std::string(PFDRIVE_BINARY) + " sweep --planners nope" + out), 2);
}

}  // namespace
}  // namespace pfdrive::test
