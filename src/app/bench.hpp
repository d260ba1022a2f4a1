#pragma once
// pfdrive bench: scenarios x planners x seeds, each run its own `pfdrive run` process (libsumo is one
// simulation per process), `jobs` at a time, resumable, shardable for cluster array jobs; results.csv
// (one row per run, every metrics.json field) and summary.md (per scenario and planner, mean +- std over
// seeds).
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pfdrive::app {

struct BenchOptions {
  std::vector<std::filesystem::path> scenarios;
  std::vector<std::string> planners;
  std::vector<std::uint64_t> seeds;
  int jobs = 1;
  std::filesystem::path out_dir = "bench";
  std::optional<double> duration_s;
  std::optional<std::string> budget;
  std::optional<std::string> controller;
  int shard_index = 0;  // 0-based K-1 of --shard K/N
  int shard_count = 1;
  bool quiet = false;
  bool write_summary = true;     // summary.md per scenario and planner (the sweep writes its own)
  std::filesystem::path self;    // the pfdrive binary to run
  std::filesystem::path runner;  // optional wrapper: `runner self run ...`
};

// One planned run.
struct BenchRun {
  std::string id;  // <scenario>__<planner>__seed<N>
  std::filesystem::path scenario;
  std::string planner;
  std::uint64_t seed = 0;
};

// A finished run as the bench directory holds it: runs/<id>/done.json and metrics.json (+ timing.json).
struct BenchRecord {
  std::string id, scenario, planner, outcome;  // outcome: ok | missed | failed
  std::uint64_t seed = 0;
  int exit_code = -1;
  std::vector<std::pair<std::string, std::string>> fields;  // metrics.json flattened
  nlohmann::ordered_json metrics;
};
// Nothing when the run has not finished.
std::optional<BenchRecord> readBenchRecord(const std::filesystem::path& run_dir);

// The runs of the sweep in a fixed order, and the share of one shard (index % count == shard).
std::vector<BenchRun> planRuns(const BenchOptions& o);

// Runs what is not finished yet, then writes results.csv and summary.md. Returns 0 when every run
// finished (whatever its outcome), 1 when some failed to run.
int runBench(const BenchOptions& o);

// Combines the runs of several bench directories into `out_dir` (results.csv, summary.md).
int mergeBench(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out_dir);

// "1-20", "1,3,5-7" -> seeds. Throws InputError naming --seeds.
std::vector<std::uint64_t> parseSeeds(const std::string& text);
// "K/N" with 1 <= K <= N. Throws InputError naming --shard.
std::pair<int, int> parseShard(const std::string& text);

}  // namespace pfdrive::app
