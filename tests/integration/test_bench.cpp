// pfdrive bench on real runs: results, a crashing run, resume, shards and merge.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  }
};

Csv readCsv(const std::filesystem::path& p) {
  Csv c;
  std::ifstream in(p);
  auto split = [](const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    return cells;
  };
  std::string line;
  std::getline(in, line);
  c.header = split(line);
  while (std::getline(in, line)) c.rows.push_back(split(line));
  return c;
}

int shell(const std::string& cmd) {
  const int status = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

const std::string kScenario = (kSourceRoot / "scenarios/overtaking_standstill.yaml").string();

TEST(Bench, TinySweepWritesResultsAndSummary) {
  const auto dir = freshDir("bench_tiny");
  ASSERT_EQ(shell(std::string(PFDRIVE_BINARY) + " bench " + kScenario +
                  " --planners pf,lanekeep --seeds 1-2 --duration 5 --jobs 2 --out " + dir.string()),
            0);
  const Csv csv = readCsv(dir / "results.csv");
  ASSERT_EQ(csv.rows.size(), 4u);  // 2 planners x 2 seeds
  std::set<std::string> ids;
  for (const auto& r : csv.rows) {
    ids.insert(r[csv.col("run_id")]);
    EXPECT_EQ(r[csv.col("outcome")], "ok");
    EXPECT_EQ(r[csv.col("collisions")], "0");
    EXPECT_EQ(r[csv.col("sim_time_s")], "5.0");
  }
  EXPECT_TRUE(ids.count("overtaking_standstill__pf__seed2"));
  std::ifstream md(dir / "summary.md");
  const std::string summary(std::istreambuf_iterator<char>(md), {});
  EXPECT_NE(summary.find("| overtaking_standstill | pf | 2 | 100 % |"), std::string::npos) << summary;
  EXPECT_NE(summary.find("| overtaking_standstill | lanekeep | 2 | 100 % |"), std::string::npos) << summary;
}

TEST(Bench, KilledRunIsReportedAsFailedAndResumeRedoesNothingElse) {
  const auto dir = freshDir("bench_kill");
  // A wrapper that kills seed 2's run and starts the others normally.
  const auto wrapper = dir / "wrapper.sh";
  std::ofstream(wrapper) << "#!/bin/sh\ncase \"$*\" in *'--seed 2 '*) echo dying >&2; kill -9 $$;; esac\nexec \"$@\"\n";
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  const std::string cmd = std::string(PFDRIVE_BINARY) + " bench " + kScenario +
                          " --planners lanekeep --seeds 1-3 --duration 3 --out " + (dir / "b").string();
  EXPECT_EQ(shell(cmd + " --runner " + wrapper.string()), 0);
  const Csv csv = readCsv(dir / "b/results.csv");
  ASSERT_EQ(csv.rows.size(), 3u);
  for (const auto& r : csv.rows) {
    const bool killed = r[csv.col("run_id")] == "overtaking_standstill__lanekeep__seed2";
    EXPECT_EQ(r[csv.col("outcome")], killed ? "failed" : "ok") << r[csv.col("run_id")];
  }
  // Its stderr is kept.
  std::ifstream err(dir / "b/runs/overtaking_standstill__lanekeep__seed2/stderr.txt");
  EXPECT_NE(std::string(std::istreambuf_iterator<char>(err), {}).find("dying"), std::string::npos);
  // Resume: finished runs are not redone (their metrics.json keeps its time stamp).
  const auto m1 = dir / "b/runs/overtaking_standstill__lanekeep__seed1/metrics.json";
  const auto before = std::filesystem::last_write_time(m1);
  EXPECT_EQ(shell(cmd), 0);
  EXPECT_EQ(std::filesystem::last_write_time(m1), before);
}

TEST(Bench, ShardsSplitTheSweepAndMergeRejoinsIt) {
  const auto dir = freshDir("bench_shard");
  const std::string base = std::string(PFDRIVE_BINARY) + " bench " + kScenario +
                           " --planners lanekeep --seeds 1-3 --duration 2 --out ";
  ASSERT_EQ(shell(base + (dir / "all").string()), 0);
  ASSERT_EQ(shell(base + (dir / "s1").string() + " --shard 1/2"), 0);
  ASSERT_EQ(shell(base + (dir / "s2").string() + " --shard 2/2"), 0);
  const Csv s1 = readCsv(dir / "s1/results.csv");
  const Csv s2 = readCsv(dir / "s2/results.csv");
  EXPECT_EQ(s1.rows.size() + s2.rows.size(), 3u);
  EXPECT_EQ(s1.rows.size(), 2u);  // runs 0 and 2 of 3
  ASSERT_EQ(shell(std::string(PFDRIVE_BINARY) + " bench --merge " + (dir / "s1").string() + " " +
                  (dir / "s2").string() + " --out " + (dir / "merged").string()),
            0);
  // The merged rows are the unsharded ones (wall_time_s aside).
  const Csv all = readCsv(dir / "all/results.csv");
  const Csv merged = readCsv(dir / "merged/results.csv");
  ASSERT_EQ(merged.rows.size(), all.rows.size());
  for (std::size_t i = 0; i < all.rows.size(); ++i) {
    for (const std::string& c : {"run_id", "outcome", "distance_m", "mean_speed_mps", "min_gap_m"}) {
      EXPECT_EQ(merged.rows[i][merged.col(c)], all.rows[i][all.col(c)]) << c;
    }
  }
}

TEST(Bench, BadSeedsAreBadInput) {
  EXPECT_EQ(shell(std::string(PFDRIVE_BINARY) + " bench " + kScenario + " --seeds 5-1 --out /tmp/x"), 2);
  EXPECT_EQ(shell(std::string(PFDRIVE_BINARY) + " bench " + kScenario + " --shard 3/2 --out /tmp/x"), 2);
}

}  // namespace
}  // namespace pfdrive::test
