#pragma once
// pfdrive bench: scenarios x planners x seeds, each run its own `pfdrive run` process (libsumo is one
// simulation per process), `jobs` at a time, resumable, shardable for cluster array jobs; results.csv
// (one row per run, every metrics.json field) and summary.md (per scenario and planner, mean +- std over
// seeds), and with --junit a JUnit XML file for CI reporters.
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/junit.hpp"

namespace pfdrive::app {

struct BenchOptions {
  std::vector<std::filesystem::path> scenarios;
  std::vector<std::string> planners;
  std::vector<std::uint64_t> seeds;
  int jobs = 1;
  std::filesystem::path out_dir = "bench";
  std::optional<double> duration_s;
  std::optional<std::string> budget;
  // The budget sweep: every run once per value, in the unit of the run's budget mode (calls per cycle when
  // deterministic, delta-t [s] in real time). Empty: the scenario's budget.
  std::vector<double> budgets;
  std::vector<bool> budget_counts_calls;  // per scenario: its runs' budget mode is deterministic (default: yes)
  std::optional<std::string> controller;
  int shard_index = 0;  // 0-based K-1 of --shard K/N
  int shard_count = 1;
  bool quiet = false;
  bool fcd = true;               // runs write SUMO's fcd.xml (`run --no-fcd` where not)
  bool write_summary = true;     // summary.md per scenario and planner (the sweep writes its own)
  std::filesystem::path self;    // the pfdrive binary to run
  std::filesystem::path runner;  // optional wrapper: `runner self run ...`
  // pfdrive's command line (app/main.cpp), run in the forked child where there is no runner instead of starting
  // `self` anew: the child has the libraries loaded and linked already (some 240 of them through libsumo, 0.15 s
  // of start-up per run). Null: every run starts `self`.
  int (*in_process)(int argc, char** argv) = nullptr;
  std::optional<std::filesystem::path> junit;  // JUnit XML: one test case per run
  std::string junit_suite = "pfdrive bench";   // the test suite's name in it
  std::optional<double> min_score;             // the score gate in [0, 1] (see benchExitCode)
};

// One planned run.
struct BenchRun {
  std::string id;  // <scenario>__<planner>__seed<N>, or <scenario>__<planner>__budget<B>__seed<N> in a sweep
  std::filesystem::path scenario;
  std::string planner;
  std::uint64_t seed = 0;
  std::optional<double> budget;  // of the budget sweep
  bool budget_is_calls = true;   // calls per cycle (deterministic), else delta-t [s] (real time)
};

// A finished run as the bench directory holds it: runs/<id>/done.json and metrics.json (+ timing.json).
struct BenchRecord {
  std::string id, scenario, planner, outcome;  // outcome: ok | missed | failed
  std::uint64_t seed = 0;
  std::optional<double> budget;  // of the budget sweep
  int exit_code = -1;
  int signal = 0;                                           // the signal that killed the run, 0 when none
  double wall_s = 0.0;                                      // the run process's wall-clock seconds (0 when unknown)
  std::filesystem::path dir;                                // runs/<id>
  std::vector<std::pair<std::string, std::string>> fields;  // metrics.json flattened
  nlohmann::ordered_json metrics;
};
// Nothing when the run has not finished.
std::optional<BenchRecord> readBenchRecord(const std::filesystem::path& run_dir);

// metrics.json's number m[key] (or m[object][key]); NaN where it is missing or no number.
double metricNumber(const nlohmann::ordered_json& m, const char* key);
double metricNumber(const nlohmann::ordered_json& m, const char* object, const char* key);
// A run's success, as summary.md counts it: it ran, met its expectations, with no collision and no road
// departure.
bool succeeded(const BenchRecord& r);

// A scenario's name in a bench: its file name without .yaml (run ids, results.csv, JUnit classnames).
std::string scenarioStem(const std::filesystem::path& file);

// The runs of the sweep in a fixed order, and the share of one shard (index % count == shard).
std::vector<BenchRun> planRuns(const BenchOptions& o);

// A budget as it appears in run ids, results.csv and the plots: the shortest decimal that reads back exactly.
std::string budgetLabel(double budget);

// The exit code of `bench` and `sweep`: kExitSimulatorFailure (3) when a run crashed, was killed or could
// not run (its process did not exit 0 or 1 with a metrics.json, or it never finished), else
// kExitExpectationMissed (1) when a run missed its expectations or the score gate failed, else 0.
int benchExitCode(const std::vector<BenchRecord>& records, std::size_t planned_runs, bool score_gate_failed);

// The --min-score gate: the scenario x planner groups whose mean score over their runs is below
// min_score, or that have no score at all, each as "<scenario> x <planner>: <why>".
std::vector<std::string> scoreGateFailures(const std::vector<BenchRecord>& records, double min_score);

// A run as a JUnit test case sees it: metrics.json's figures (score when the key is there), the exit
// code, the wall time and, for a run that did not run, the tail of its stderr.txt.
eval::RunReport runReport(const BenchRecord& r);
// The metrics-derived part of a RunReport, from a metrics.json document (fields that are absent keep
// their defaults; has_metrics says whether it is a JSON object at all).
void fillFromMetrics(eval::RunReport& report, const nlohmann::ordered_json& metrics);

// Runs what is not finished yet, then writes results.csv, summary.md and the JUnit file. Returns
// benchExitCode.
int runBench(const BenchOptions& o);

// Combines the runs of several bench directories into `out_dir` (results.csv, summary.md, the JUnit
// file of o.junit), with o.min_score's gate. Returns benchExitCode over the merged runs.
int mergeBench(const std::vector<std::filesystem::path>& dirs, const BenchOptions& o);

// "1-20", "1,3,5-7" -> seeds. Throws InputError naming --seeds.
std::vector<std::uint64_t> parseSeeds(const std::string& text);
// "3,6,12" or "0.05,0.1" -> budgets, each positive and listed once. Throws InputError naming --budgets.
std::vector<double> parseBudgets(const std::string& text);
// "K/N" with 1 <= K <= N. Throws InputError naming --shard.
std::pair<int, int> parseShard(const std::string& text);

}  // namespace pfdrive::app
