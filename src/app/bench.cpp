#include "app/bench.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/ompl_log.hpp"
#include "app/runner.hpp"
#include "common/errors.hpp"
#include "planner/registry.hpp"
#include "sim/sumo_bridge.hpp"

namespace pfdrive::app {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

constexpr const char* kDoneFile = "done.json";  // written by the bench when a run's process has ended
constexpr int kStderrTailLines = 40;            // of a run that did not run, in the JUnit file

// metrics.json flattened: nested objects become a_b keys, lists become ;-joined strings.
void flatten(const json& j, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "_" + it.key();
    const json& v = it.value();
    if (v.is_object()) {
      flatten(v, key, out);
    } else if (v.is_array()) {
      std::string joined;
      for (const auto& e : v) joined += (joined.empty() ? "" : ";") + (e.is_string() ? e.get<std::string>() : e.dump());
      out.emplace_back(key, joined);
    } else if (v.is_string()) {
      out.emplace_back(key, v.get<std::string>());
    } else if (v.is_null()) {
      out.emplace_back(key, "");
    } else {
      out.emplace_back(key, v.dump());
    }
  }
}

std::string csvCell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// A flag m[a][b] as 1 or 0, NaN where it is missing.
double flagPath(const json& m, const char* a, const char* b) {
  if (!m.is_object() || !m.contains(a) || !m[a].is_object() || !m[a].contains(b) || !m[a][b].is_boolean()) {
    return std::nan("");
  }
  return m[a][b].get<bool>() ? 1.0 : 0.0;
}

std::string meanStd(const std::vector<double>& v, int digits) {
  std::vector<double> x;
  for (double e : v)
    if (std::isfinite(e)) x.push_back(e);
  if (x.empty()) return "–";
  double mean = 0.0;
  for (double e : x) mean += e;
  mean /= static_cast<double>(x.size());
  double var = 0.0;
  for (double e : x) var += (e - mean) * (e - mean);
  const double sd = x.size() > 1 ? std::sqrt(var / static_cast<double>(x.size() - 1)) : 0.0;
  char buf[96];
  std::snprintf(buf, sizeof(buf), "%.*f ± %.*f", digits, mean, digits, sd);
  return buf;
}

using Group = std::pair<std::string, std::string>;  // scenario, planner (with "@ <budget>" in a budget sweep)

// The records by scenario and planner, groups in first-seen order.
std::vector<std::pair<Group, std::vector<const BenchRecord*>>> byGroup(const std::vector<BenchRecord>& records) {
  std::vector<std::pair<Group, std::vector<const BenchRecord*>>> groups;
  for (const BenchRecord& r : records) {
    const Group key{r.scenario, r.budget ? r.planner + " @ " + budgetLabel(*r.budget) : r.planner};
    auto it = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == key; });
    if (it == groups.end()) it = groups.insert(groups.end(), {key, {}});
    it->second.push_back(&r);
  }
  return groups;
}

// The scores of a group's runs that ran and have one.
std::vector<double> scores(const std::vector<const BenchRecord*>& rs) {
  std::vector<double> v;
  for (const BenchRecord* r : rs) {
    const double s = r->outcome == "failed" ? std::nan("") : metricNumber(r->metrics, "score");
    if (std::isfinite(s)) v.push_back(s);
  }
  return v;
}

void writeResultsCsv(const std::vector<BenchRecord>& records, const fs::path& out_dir) {
  // results.csv: the run's identity and outcome, then every metrics field in first-seen order.
  std::vector<std::string> columns;
  std::set<std::string> seen;
  for (const BenchRecord& r : records) {
    for (const auto& [k, v] : r.fields) {
      if (seen.insert(k).second) columns.push_back(k);
    }
  }
  std::ofstream csv(out_dir / "results.csv");
  csv << "run_id,run_scenario,run_planner,run_seed,run_budget,exit_code,outcome";
  for (const auto& c : columns) csv << ',' << csvCell(c);
  csv << '\n';
  for (const BenchRecord& r : records) {
    csv << csvCell(r.id) << ',' << csvCell(r.scenario) << ',' << csvCell(r.planner) << ',' << r.seed << ','
        << (r.budget ? budgetLabel(*r.budget) : "") << ',' << r.exit_code << ',' << r.outcome;
    std::map<std::string, std::string> f(r.fields.begin(), r.fields.end());
    for (const auto& c : columns) csv << ',' << csvCell(f.count(c) ? f[c] : "");
    csv << '\n';
  }
}

// One row of summary.md: a scenario x planner group's runs.
void writeSummaryRow(std::ostream& md, const Group& key, const std::vector<const BenchRecord*>& rs) {
  int success = 0, failed = 0;
  std::vector<double> coll, gap, speed, dist, lc, fb, p50, p99, cost, ttc, lat, jerk, comfortable, exceptions;
  for (const BenchRecord* r : rs) {
    if (r->outcome == "failed") {
      ++failed;
      continue;
    }
    const json& m = r->metrics;
    success += succeeded(*r) ? 1 : 0;
    coll.push_back(metricNumber(m, "collisions"));
    gap.push_back(metricNumber(m, "min_gap_m"));
    speed.push_back(metricNumber(m, "mean_speed_mps"));
    dist.push_back(metricNumber(m, "distance_m"));
    lc.push_back(metricNumber(m, "lane_changes"));
    fb.push_back(metricNumber(m, "fallbacks"));
    p50.push_back(metricNumber(m, "plan_time_ms", "p50"));
    p99.push_back(metricNumber(m, "plan_time_ms", "p99"));
    cost.push_back(metricNumber(m, "plan_cost", "mean"));
    ttc.push_back(metricNumber(m, "ttc", "min_s"));
    lat.push_back(metricNumber(m, "comfort", "lat_accel_max_abs_mps2"));
    jerk.push_back(metricNumber(m, "comfort", "lon_jerk_max_abs_mps3"));
    comfortable.push_back(flagPath(m, "comfort", "comfortable"));
    exceptions.push_back(metricNumber(m, "comfort_exceptions"));
  }
  const int ran = static_cast<int>(rs.size()) - failed;
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%.0f %%", ran > 0 ? 100.0 * success / ran : 0.0);
  md << "| " << key.first << " | " << key.second << " | " << rs.size() << " | " << rate << " | " << failed << " | "
     << meanStd(coll, 2) << " | " << meanStd(gap, 2) << " | " << meanStd(speed, 2) << " | " << meanStd(dist, 0) << " | "
     << meanStd(lc, 1) << " | " << meanStd(fb, 1) << " | " << meanStd(p50, 2) << " | " << meanStd(p99, 2) << " | "
     << meanStd(cost, 1) << " | " << meanStd(ttc, 2) << " | " << meanStd(lat, 2) << " | " << meanStd(jerk, 2) << " | "
     << meanStd(comfortable, 2) << " | " << meanStd(exceptions, 1) << " | " << meanStd(scores(rs), 3) << " |\n";
}

// summary.md: per scenario and planner.
void writeSummary(const std::vector<BenchRecord>& records, const fs::path& out_dir,
                  const std::optional<double>& min_score, const std::vector<std::string>& gate_failures) {
  std::ofstream md(out_dir / "summary.md");
  md << "| scenario | planner | runs | success | failed | collisions | min gap [m] | mean speed [m/s] | "
        "progress [m] | lane changes | fallbacks | plan time p50 [ms] | plan time p99 [ms] | trajectory cost C | "
        "min TTC [s] | max lat. accel [m/s²] | max lon. jerk [m/s³] | comfortable | comfort exceptions | score |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [key, rs] : byGroup(records)) writeSummaryRow(md, key, rs);
  md << "\nsuccess: exit 0 (expectations met), no collision, no road departure; failed: the run's process "
        "crashed or could not run (its stderr is kept in runs/<id>/stderr.txt). Mean ± standard deviation "
        "over seeds. Trajectory cost: the mean over cycles of the chosen plan's cost C (planner/cost.hpp), the "
        "same for every planner. Comfort (eval/comfort.hpp): filtered over 0.5 s, outside the comfort "
        "exceptions (brake fallbacks, cut-ins the ego could not avoid, each with 1 s of recovery); comfortable: the "
        "share of runs within nuPlan's bounds. Score: metrics.json's score in [0, 1] (– where the runs have "
        "none).\n";
  if (min_score) {
    char bound[32];
    std::snprintf(bound, sizeof(bound), "%.3f", *min_score);
    if (gate_failures.empty()) {
      md << "\nScore gate (--min-score " << bound
         << "): passed; every scenario × planner has a mean score of at "
            "least "
         << bound << ".\n";
    } else {
      md << "\nScore gate (--min-score " << bound << "): **failed** for\n\n";
      for (const std::string& f : gate_failures) md << "* " << f << "\n";
    }
  }
}

void writeResults(const std::vector<BenchRecord>& records, const fs::path& out_dir, bool with_summary,
                  const std::optional<double>& min_score, const std::vector<std::string>& gate_failures) {
  writeResultsCsv(records, out_dir);
  if (with_summary) writeSummary(records, out_dir, min_score, gate_failures);
}

std::vector<BenchRecord> collect(const std::vector<fs::path>& dirs) {
  std::vector<BenchRecord> out;
  std::set<std::string> ids;
  for (const fs::path& d : dirs) {
    const fs::path runs = d / "runs";
    if (!fs::is_directory(runs)) continue;
    std::vector<fs::path> entries;
    for (const auto& e : fs::directory_iterator(runs)) entries.push_back(e.path());
    std::sort(entries.begin(), entries.end());
    for (const fs::path& e : entries) {
      if (auto r = readBenchRecord(e); r && ids.insert(r->id).second) out.push_back(std::move(*r));
    }
  }
  std::sort(out.begin(), out.end(), [](const BenchRecord& a, const BenchRecord& b) {
    return std::tie(a.scenario, a.planner, a.budget, a.seed) < std::tie(b.scenario, b.planner, b.budget, b.seed);
  });
  return out;
}

// Starts `pfdrive run` for one run with its output in run_dir. Returns the child's pid.
pid_t launch(const BenchOptions& o, const BenchRun& r, const fs::path& run_dir) {
  std::vector<std::string> args = {o.self.string(),  "run",    r.scenario.string(),    "--planner",
                                   r.planner,        "--seed", std::to_string(r.seed), "--out",
                                   run_dir.string(), "--quiet"};
  if (o.duration_s) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.17g", *o.duration_s);
    args.insert(args.end(), {"--duration", buf});
  }
  if (o.budget) args.insert(args.end(), {"--budget", *o.budget});
  if (r.budget)
    args.insert(args.end(), {r.budget_is_calls ? "--budget-calls" : "--budget-wall-s", budgetLabel(*r.budget)});
  if (o.controller) args.insert(args.end(), {"--controller", *o.controller});
  if (!o.fcd) args.emplace_back("--no-fcd");
  if (!o.runner.empty()) args.insert(args.begin(), o.runner.string());
  const bool in_process = o.runner.empty() && o.in_process != nullptr;
  // Nothing buffered here may be written twice, by the child as well.
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = ::open((run_dir / "stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open((run_dir / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out >= 0) dup2(out, STDOUT_FILENO);
    if (err >= 0) dup2(err, STDERR_FILENO);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (in_process) {
      // This process is single-threaded (the bench only waits for its runs) and has no simulation: the child is
      // the run's process as `self run ...` would have been.
      const int code = o.in_process(static_cast<int>(args.size()), argv.data());
      std::cout.flush();
      std::cerr.flush();
      std::fflush(nullptr);
      // The run has closed its outputs and SUMO's. What exit would still run are the handlers this process's
      // libraries registered before the fork (their static objects' destructors): nothing of the run's.
      _exit(code);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

double metricNumber(const json& m, const char* key) {
  if (!m.is_object() || !m.contains(key) || !m[key].is_number()) return std::nan("");
  return m[key].get<double>();
}

double metricNumber(const json& m, const char* object, const char* key) {
  if (!m.is_object() || !m.contains(object) || !m[object].is_object()) return std::nan("");
  return metricNumber(m[object], key);
}

bool succeeded(const BenchRecord& r) {
  const json& m = r.metrics;
  return r.outcome != "failed" && metricNumber(m, "collisions") == 0 && metricNumber(m, "road_departures") == 0 &&
         m.value("expectations_met", false);
}

std::string scenarioStem(const fs::path& file) {
  std::string s = file.filename().string();
  for (const std::string ext : {".yaml", ".yml"}) {
    if (s.size() > ext.size() && s.compare(s.size() - ext.size(), ext.size(), ext) == 0) {
      return s.substr(0, s.size() - ext.size());
    }
  }
  return s;
}

std::optional<BenchRecord> readBenchRecord(const fs::path& run_dir) {
  std::ifstream done_in(run_dir / kDoneFile);
  if (!done_in) return std::nullopt;
  BenchRecord r;
  json done;
  try {
    done = json::parse(done_in);
  } catch (const json::exception&) {
    return std::nullopt;
  }
  r.id = done.value("id", run_dir.filename().string());
  r.scenario = done.value("scenario", "");
  r.planner = done.value("planner", "");
  r.seed = done.value("seed", 0ULL);
  if (done.contains("budget") && done["budget"].is_number()) r.budget = done["budget"].get<double>();
  r.exit_code = done.value("exit_code", -1);
  r.signal = done.value("signal", 0);
  r.wall_s = done.value("wall_s", 0.0);
  r.dir = run_dir;
  std::ifstream m_in(run_dir / "metrics.json");
  if (m_in) {
    try {
      r.metrics = json::parse(m_in);
      // A repeatable run keeps its wall-clock figures in timing.json: the bench reports them too.
      std::ifstream t_in(run_dir / "timing.json");
      if (t_in && r.metrics.is_object()) {
        const json timing = json::parse(t_in);
        for (const auto& [key, value] : timing.items()) {
          if (!r.metrics.contains(key)) r.metrics[key] = value;
        }
      }
      flatten(r.metrics, "", r.fields);
    } catch (const json::exception&) {
      r.metrics = json();
    }
  }
  // Bench directories written before done.json had wall_s: the run's own figure.
  if (!(r.wall_s > 0.0))
    r.wall_s = std::isfinite(metricNumber(r.metrics, "wall_time_s")) ? metricNumber(r.metrics, "wall_time_s") : 0.0;
  const bool ran = (r.exit_code == 0 || r.exit_code == 1) && r.metrics.is_object();
  r.outcome = !ran ? "failed" : (r.exit_code == 0 ? "ok" : "missed");
  return r;
}

void fillFromMetrics(eval::RunReport& report, const json& m) {
  report.has_metrics = m.is_object();
  if (!report.has_metrics) return;
  report.status = m.value("status", "");
  report.expectations_failed.clear();
  if (m.contains("expectations_failed") && m["expectations_failed"].is_array()) {
    for (const auto& e : m["expectations_failed"]) {
      report.expectations_failed.push_back(e.is_string() ? e.get<std::string>() : e.dump());
    }
  }
  const auto count = [&](const char* key) {
    const double v = metricNumber(m, key);
    return std::isfinite(v) ? static_cast<int>(v) : 0;
  };
  report.collisions = count("collisions");
  report.collisions_ego_at_fault = count("collisions_ego_at_fault");
  report.road_departures = count("road_departures");
  report.mean_speed_mps = std::isfinite(metricNumber(m, "mean_speed_mps")) ? metricNumber(m, "mean_speed_mps") : 0.0;
  const double ttc = metricNumber(m, "ttc", "min_s");  // null: never closing on a leader
  report.min_ttc_s = std::isfinite(ttc) ? ttc : std::numeric_limits<double>::infinity();
  const double score = metricNumber(m, "score");
  report.score = std::isfinite(score) ? std::optional<double>(score) : std::nullopt;
}

eval::RunReport runReport(const BenchRecord& r) {
  eval::RunReport report;
  report.scenario = r.scenario;
  report.planner = r.planner;
  report.seed = std::to_string(r.seed);
  report.wall_s = r.wall_s;
  report.exit_code = r.exit_code;
  report.signal = r.signal;
  report.run_dir = r.dir.string();
  fillFromMetrics(report, r.metrics);
  if (r.outcome == "failed") {
    const fs::path err = r.dir / "stderr.txt";
    const std::string tail = eval::fileTail(err, kStderrTailLines);
    report.log_tail =
        tail.empty() ? err.string() + ": empty or absent\n" : "last lines of " + err.string() + ":\n" + tail;
  }
  return report;
}

int benchExitCode(const std::vector<BenchRecord>& records, std::size_t planned_runs, bool score_gate_failed) {
  bool missed = score_gate_failed;
  for (const BenchRecord& r : records) {
    if (r.outcome == "failed") return kExitSimulatorFailure;
    missed = missed || r.outcome == "missed";
  }
  if (records.size() < planned_runs) return kExitSimulatorFailure;  // some never finished
  return missed ? kExitExpectationMissed : kExitOk;
}

std::vector<std::string> scoreGateFailures(const std::vector<BenchRecord>& records, double min_score) {
  std::vector<std::string> out;
  for (const auto& [key, rs] : byGroup(records)) {
    const std::vector<double> v = scores(rs);
    const std::string name = key.first + " × " + key.second;
    if (v.empty()) {
      out.push_back(name + ": no score (no run of it has a score in metrics.json)");
      continue;
    }
    double mean = 0.0;
    for (double e : v) mean += e;
    mean /= static_cast<double>(v.size());
    if (mean < min_score) {
      char buf[160];
      std::snprintf(buf, sizeof(buf), ": mean score %.3f over %zu run%s is below %.3f", mean, v.size(),
                    v.size() == 1 ? "" : "s", min_score);
      out.push_back(name + buf);
    }
  }
  return out;
}

std::vector<std::uint64_t> parseSeeds(const std::string& text) {
  std::vector<std::uint64_t> seeds;
  std::stringstream ss(text);
  for (std::string part; std::getline(ss, part, ',');) {
    try {
      std::size_t pos = 0;
      const auto dash = part.find('-');
      if (dash == std::string::npos) {
        seeds.push_back(std::stoull(part, &pos));
        if (pos != part.size()) throw std::invalid_argument(part);
      } else {
        const std::uint64_t a = std::stoull(part.substr(0, dash), &pos);
        const std::uint64_t b = std::stoull(part.substr(dash + 1));
        if (b < a || b - a > 100000) throw std::invalid_argument(part);
        for (std::uint64_t s = a; s <= b; ++s) seeds.push_back(s);
      }
    } catch (const std::exception&) {
      throw InputError("--seeds: \"" + text + "\" is not a list of seeds or ranges like 1-20,25");
    }
  }
  if (seeds.empty()) throw InputError("--seeds: no seed given");
  return seeds;
}

std::vector<double> parseBudgets(const std::string& text) {
  std::vector<double> budgets;
  std::stringstream ss(text);
  for (std::string part; std::getline(ss, part, ',');) {
    char* end = nullptr;
    const double b = std::strtod(part.c_str(), &end);
    if (part.empty() || end != part.c_str() + part.size() || !std::isfinite(b) || b <= 0.0) {
      throw InputError("--budgets: \"" + text + "\" is not a comma-separated list of positive numbers");
    }
    if (std::find(budgets.begin(), budgets.end(), b) != budgets.end()) {
      throw InputError("--budgets: " + part + " is listed twice");
    }
    budgets.push_back(b);
  }
  if (budgets.empty()) throw InputError("--budgets: no budget given");
  return budgets;
}

std::pair<int, int> parseShard(const std::string& text) {
  int k = 0, n = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &extra) != 2 || n < 1 || k < 1 || k > n) {
    throw InputError("--shard: \"" + text + "\" must be K/N with 1 <= K <= N");
  }
  return {k - 1, n};
}

std::string budgetLabel(double budget) {
  char buf[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof(buf), "%.*g", digits, budget);
    if (std::strtod(buf, nullptr) == budget) break;
  }
  return buf;
}

std::vector<BenchRun> planRuns(const BenchOptions& o) {
  std::vector<BenchRun> all;
  for (std::size_t i = 0; i < o.scenarios.size(); ++i) {
    const fs::path& sc = o.scenarios[i];
    const bool calls = i >= o.budget_counts_calls.size() || o.budget_counts_calls[i];
    for (const std::string& p : o.planners) {
      const planner::PlannerInfo* info = planner::findPlanner(p);
      if (o.budgets.empty() || (info != nullptr && !info->budgeted)) {
        for (std::uint64_t seed : o.seeds) {
          all.push_back(
              {scenarioStem(sc) + "__" + p + "__seed" + std::to_string(seed), sc, p, seed, std::nullopt, true});
        }
        continue;
      }
      for (double b : o.budgets) {
        for (std::uint64_t seed : o.seeds) {
          all.push_back({scenarioStem(sc) + "__" + p + "__budget" + budgetLabel(b) + "__seed" + std::to_string(seed),
                         sc, p, seed, b, calls});
        }
      }
    }
  }
  std::vector<BenchRun> mine;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(o.shard_count)) == o.shard_index) mine.push_back(all[i]);
  }
  return mine;
}

namespace {

// JUnit cases of the records, and an error case for each planned run that never finished.
eval::JunitSuite junitSuite(const std::vector<BenchRecord>& records, const std::vector<BenchRun>& planned,
                            const BenchOptions& o, const fs::path& runs_dir) {
  eval::JunitSuite suite;
  suite.name = o.junit_suite;
  for (const BenchRecord& r : records) suite.cases.push_back(eval::junitCase(runReport(r)));
  for (const BenchRun& r : planned) {
    const bool finished =
        std::any_of(records.begin(), records.end(), [&](const BenchRecord& e) { return e.id == r.id; });
    if (finished) continue;
    eval::RunReport never;
    never.scenario = scenarioStem(r.scenario);
    never.planner = r.planner;
    never.seed = std::to_string(r.seed);
    never.run_dir = (runs_dir / r.id).string();
    never.log_tail = "the run's process could not be started or never ended\n";
    suite.cases.push_back(eval::junitCase(never));
  }
  if (o.min_score) {
    char bound[32];
    std::snprintf(bound, sizeof(bound), "%.3f", *o.min_score);
    suite.properties.emplace_back("min_score", bound);
  }
  return suite;
}

// The setup block of the OMPL log: what the runs were.
std::string benchSetup(const std::vector<BenchRecord>& records, const BenchOptions& o) {
  std::vector<std::string> scenarios, planners, budgets;
  std::vector<std::uint64_t> seeds;
  const auto add = [](auto& list, const auto& v) {
    if (std::find(list.begin(), list.end(), v) == list.end()) list.push_back(v);
  };
  for (const BenchRecord& r : records) {
    add(scenarios, r.scenario);
    add(planners, r.planner);
    add(seeds, r.seed);
    if (r.budget) add(budgets, budgetLabel(*r.budget));
  }
  const auto join = [](const auto& list) {
    std::ostringstream s;
    for (std::size_t i = 0; i < list.size(); ++i) s << (i > 0 ? " " : "") << list[i];
    return s.str();
  };
  std::ostringstream s;
  s << "pfdrive bench: " << records.size() << " runs\nscenarios: " << join(scenarios)
    << "\nplanners: " << join(planners) << "\nseeds: " << join(seeds)
    << "\nbudgets per cycle: " << (budgets.empty() ? "each scenario's" : join(budgets))
    << "\nbudget mode: " << o.budget.value_or("each scenario's") << "\n";
  if (o.duration_s) s << "duration: " << *o.duration_s << " s\n";
  return s.str();
}

// Writes results.csv, summary.md and the JUnit file, says on stderr what went wrong, returns the exit code.
int finishBench(const std::vector<BenchRecord>& records, const std::vector<BenchRun>& planned, const BenchOptions& o,
                const fs::path& runs_dir) {
  const std::vector<std::string> gate =
      o.min_score ? scoreGateFailures(records, *o.min_score) : std::vector<std::string>{};
  writeResults(records, o.out_dir, o.write_summary, o.min_score, gate);
  writeOmplBenchmarkLog(records, "pfdrive_bench_" + fs::absolute(o.out_dir).lexically_normal().filename().string(),
                        benchSetup(records, o), o.out_dir / "ompl_benchmark.log");
  if (o.junit) eval::writeJunit(*o.junit, junitSuite(records, planned, o, runs_dir));
  int failed = 0, missed = 0;
  for (const BenchRecord& r : records) {
    failed += r.outcome == "failed" ? 1 : 0;
    missed += r.outcome == "missed" ? 1 : 0;
  }
  const std::size_t never = planned.size() > records.size() ? planned.size() - records.size() : 0;
  if (!o.quiet) {
    std::fprintf(stderr, "bench: %zu runs, %d failed, %d missed their expectations; %s/results.csv%s%s%s\n",
                 records.size() + never, failed + static_cast<int>(never), missed, o.out_dir.string().c_str(),
                 o.write_summary ? (", " + o.out_dir.string() + "/summary.md").c_str() : "", o.junit ? ", " : "",
                 o.junit ? o.junit->string().c_str() : "");
  }
  for (const BenchRecord& r : records) {
    if (r.outcome == "failed") {
      std::fprintf(stderr, "bench: %s crashed or could not run (%s); see %s/stderr.txt\n", r.id.c_str(),
                   r.signal != 0 ? ("signal " + std::to_string(r.signal)).c_str()
                                 : ("exit code " + std::to_string(r.exit_code)).c_str(),
                   r.dir.string().c_str());
    } else if (r.outcome == "missed" && !o.quiet) {
      std::fprintf(stderr, "bench: %s missed its expectations\n", r.id.c_str());
    }
  }
  if (never > 0) std::fprintf(stderr, "bench: %zu runs could not be started\n", never);
  if (!gate.empty()) {
    std::fprintf(stderr, "bench: --min-score %.3f failed for:\n", *o.min_score);
    for (const std::string& g : gate) std::fprintf(stderr, "bench:   %s\n", g.c_str());
  }
  return benchExitCode(records, planned.size(), !gate.empty());
}

}  // namespace

int runBench(const BenchOptions& o) {
  sim::shareLoadChecks();  // the runs forked from here check each net's load once between them
  const std::vector<BenchRun> runs = planRuns(o);
  const fs::path runs_dir = o.out_dir / "runs";
  fs::create_directories(runs_dir);
  std::vector<const BenchRun*> todo;
  for (const BenchRun& r : runs) {
    if (!fs::exists(runs_dir / r.id / kDoneFile)) todo.push_back(&r);
  }
  const std::size_t total = runs.size();
  std::size_t done = total - todo.size();
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::map<pid_t, std::pair<const BenchRun*, Clock::time_point>> active;
  std::size_t next = 0;
  auto progress = [&] {
    if (o.quiet) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    const std::size_t finished_here = done - (total - todo.size());
    const double eta = finished_here > 0 ? elapsed / finished_here * (total - done) : 0.0;
    std::fprintf(stderr, "bench: %zu/%zu done, elapsed %.0f s, ETA %.0f s\n", done, total, elapsed, eta);
  };
  progress();
  while (next < todo.size() || !active.empty()) {
    while (next < todo.size() && static_cast<int>(active.size()) < std::max(1, o.jobs)) {
      const BenchRun* r = todo[next++];
      const fs::path dir = runs_dir / r->id;
      fs::remove_all(dir);
      fs::create_directories(dir);
      const pid_t pid = launch(o, *r, dir);
      if (pid < 0) continue;  // no done.json: reported as not started
      active[pid] = {r, Clock::now()};
    }
    if (active.empty()) continue;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    const auto it = active.find(pid);
    if (it == active.end()) continue;
    const auto [r, started] = it->second;
    active.erase(it);
    json d;
    d["id"] = r->id;
    d["scenario"] = scenarioStem(r->scenario);
    d["scenario_file"] = r->scenario.string();
    d["planner"] = r->planner;
    d["seed"] = r->seed;
    if (r->budget) d["budget"] = *r->budget;
    d["exit_code"] = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (WIFSIGNALED(status)) d["signal"] = WTERMSIG(status);
    d["wall_s"] = std::chrono::duration<double>(Clock::now() - started).count();
    std::ofstream(runs_dir / r->id / kDoneFile) << d.dump(2) << "\n";
    ++done;
    progress();
  }
  std::vector<BenchRecord> records;
  for (const BenchRun& r : runs) {
    if (auto rec = readBenchRecord(runs_dir / r.id)) records.push_back(std::move(*rec));
  }
  return finishBench(records, runs, o, runs_dir);
}

int mergeBench(const std::vector<fs::path>& dirs, const BenchOptions& o) {
  for (const fs::path& d : dirs) {
    if (!fs::is_directory(d / "runs")) throw InputError("--merge: " + d.string() + " is not a bench directory");
  }
  fs::create_directories(o.out_dir);
  const std::vector<BenchRecord> records = collect(dirs);
  return finishBench(records, {}, o, o.out_dir / "runs");
}

}  // namespace pfdrive::app
