#include "app/bench.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/errors.hpp"

namespace pfdrive::app {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

namespace {

constexpr const char* kDoneFile = "done.json";  // written by the bench when a run's process has ended

std::string stem(const fs::path& p) {
  std::string s = p.filename().string();
  for (const char* ext : {".yaml", ".yml"}) {
    const std::string e(ext);
    if (s.size() > e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0) return s.substr(0, s.size() - e.size());
  }
  return s;
}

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

double num(const json& m, const char* key) {
  if (!m.is_object() || !m.contains(key) || !m[key].is_number()) return std::nan("");
  return m[key].get<double>();
}
double numPath(const json& m, const char* a, const char* b) {
  if (!m.is_object() || !m.contains(a) || !m[a].is_object()) return std::nan("");
  return num(m[a], b);
}

std::string meanStd(const std::vector<double>& v, int digits) {
  std::vector<double> x;
  for (double e : v) if (std::isfinite(e)) x.push_back(e);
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

void writeResults(const std::vector<BenchRecord>& records, const fs::path& out_dir, bool with_summary) {
  // results.csv: the run's identity and outcome, then every metrics field in first-seen order.
  std::vector<std::string> columns;
  std::set<std::string> seen;
  for (const BenchRecord& r : records) {
    for (const auto& [k, v] : r.fields) {
      if (seen.insert(k).second) columns.push_back(k);
    }
  }
  std::ofstream csv(out_dir / "results.csv");
  csv << "run_id,run_scenario,run_planner,run_seed,exit_code,outcome";
  for (const auto& c : columns) csv << ',' << csvCell(c);
  csv << '\n';
  for (const BenchRecord& r : records) {
    csv << csvCell(r.id) << ',' << csvCell(r.scenario) << ',' << csvCell(r.planner) << ',' << r.seed << ','
        << r.exit_code << ',' << r.outcome;
    std::map<std::string, std::string> f(r.fields.begin(), r.fields.end());
    for (const auto& c : columns) csv << ',' << csvCell(f.count(c) ? f[c] : "");
    csv << '\n';
  }

  // summary.md: per scenario and planner.
  std::map<std::pair<std::string, std::string>, std::vector<const BenchRecord*>> groups;
  std::vector<std::pair<std::string, std::string>> order;
  for (const BenchRecord& r : records) {
    const auto key = std::make_pair(r.scenario, r.planner);
    if (!groups.count(key)) order.push_back(key);
    groups[key].push_back(&r);
  }
  if (!with_summary) return;
  std::ofstream md(out_dir / "summary.md");
  md << "| scenario | planner | runs | success | failed | collisions | min gap [m] | mean speed [m/s] | "
        "progress [m] | lane changes | fallbacks | plan time p50 [ms] | plan time p99 [ms] | trajectory cost C | "
        "min TTC [s] | max lat. accel [m/s²] | max jerk [m/s³] |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& key : order) {
    const auto& rs = groups[key];
    int success = 0, failed = 0;
    std::vector<double> coll, gap, speed, dist, lc, fb, p50, p99, cost, ttc, lat, jerk;
    for (const BenchRecord* r : rs) {
      if (r->outcome == "failed") {
        ++failed;
        continue;
      }
      const json& m = r->metrics;
      const bool ok = num(m, "collisions") == 0 && num(m, "road_departures") == 0 &&
                      m.value("expectations_met", false);
      success += ok ? 1 : 0;
      coll.push_back(num(m, "collisions"));
      gap.push_back(num(m, "min_gap_m"));
      speed.push_back(num(m, "mean_speed_mps"));
      dist.push_back(num(m, "distance_m"));
      lc.push_back(num(m, "lane_changes"));
      fb.push_back(num(m, "fallbacks"));
      p50.push_back(numPath(m, "plan_time_ms", "p50"));
      p99.push_back(numPath(m, "plan_time_ms", "p99"));
      cost.push_back(numPath(m, "plan_cost", "mean"));
      ttc.push_back(numPath(m, "ttc", "min_s"));
      lat.push_back(numPath(m, "comfort", "max_lat_accel_mps2"));
      jerk.push_back(numPath(m, "comfort", "max_jerk_mps3"));
    }
    const int ran = static_cast<int>(rs.size()) - failed;
    char rate[32];
    std::snprintf(rate, sizeof(rate), "%.0f %%", ran > 0 ? 100.0 * success / ran : 0.0);
    md << "| " << key.first << " | " << key.second << " | " << rs.size() << " | " << rate << " | " << failed
       << " | " << meanStd(coll, 2) << " | " << meanStd(gap, 2) << " | " << meanStd(speed, 2) << " | "
       << meanStd(dist, 0) << " | " << meanStd(lc, 1) << " | " << meanStd(fb, 1) << " | " << meanStd(p50, 2)
       << " | " << meanStd(p99, 2) << " | " << meanStd(cost, 1) << " | " << meanStd(ttc, 2) << " | "
       << meanStd(lat, 2) << " | " << meanStd(jerk, 1) << " |\n";
  }
  md << "\nsuccess: exit 0 (expectations met), no collision, no road departure; failed: the run's process "
        "crashed or could not run (its stderr is kept in runs/<id>/stderr.txt). Mean ± standard deviation "
        "over seeds. Trajectory cost: the mean over cycles of the chosen plan's cost C (planner/cost.hpp), the "
        "same for every planner.\n";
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
    return std::tie(a.scenario, a.planner, a.seed) < std::tie(b.scenario, b.planner, b.seed);
  });
  return out;
}

// Starts `pfdrive run` for one run with its output in run_dir. Returns the child's pid.
pid_t launch(const BenchOptions& o, const BenchRun& r, const fs::path& run_dir) {
  std::vector<std::string> args = {o.self.string(), "run", r.scenario.string(), "--planner", r.planner,
                                   "--seed", std::to_string(r.seed), "--out", run_dir.string(), "--quiet"};
  if (o.duration_s) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.17g", *o.duration_s);
    args.insert(args.end(), {"--duration", buf});
  }
  if (o.budget) args.insert(args.end(), {"--budget", *o.budget});
  if (o.controller) args.insert(args.end(), {"--controller", *o.controller});
  if (!o.runner.empty()) args.insert(args.begin(), o.runner.string());
  const pid_t pid = fork();
  if (pid == 0) {
    const int out = ::open((run_dir / "stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open((run_dir / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out >= 0) dup2(out, STDOUT_FILENO);
    if (err >= 0) dup2(err, STDERR_FILENO);
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace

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
  r.exit_code = done.value("exit_code", -1);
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
  const bool ran = (r.exit_code == 0 || r.exit_code == 1) && r.metrics.is_object();
  r.outcome = !ran ? "failed" : (r.exit_code == 0 ? "ok" : "missed");
  return r;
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

std::pair<int, int> parseShard(const std::string& text) {
  int k = 0, n = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &extra) != 2 || n < 1 || k < 1 || k > n) {
    throw InputError("--shard: \"" + text + "\" must be K/N with 1 <= K <= N");
  }
  return {k - 1, n};
}

std::vector<BenchRun> planRuns(const BenchOptions& o) {
  std::vector<BenchRun> all;
  for (const fs::path& sc : o.scenarios) {
    for (const std::string& p : o.planners) {
      for (std::uint64_t seed : o.seeds) {
        all.push_back({stem(sc) + "__" + p + "__seed" + std::to_string(seed), sc, p, seed});
      }
    }
  }
  std::vector<BenchRun> mine;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(o.shard_count)) == o.shard_index) mine.push_back(all[i]);
  }
  return mine;
}

int runBench(const BenchOptions& o) {
  const std::vector<BenchRun> runs = planRuns(o);
  const fs::path runs_dir = o.out_dir / "runs";
  fs::create_directories(runs_dir);
  std::vector<const BenchRun*> todo;
  for (const BenchRun& r : runs) {
    if (!fs::exists(runs_dir / r.id / kDoneFile)) todo.push_back(&r);
  }
  const std::size_t total = runs.size();
  std::size_t done = total - todo.size();
  const auto start = std::chrono::steady_clock::now();
  std::map<pid_t, const BenchRun*> active;
  std::size_t next = 0;
  int launch_failures = 0;
  auto progress = [&] {
    if (o.quiet) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
      if (pid < 0) {
        ++launch_failures;
        continue;
      }
      active[pid] = r;
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    const auto it = active.find(pid);
    if (it == active.end()) continue;
    const BenchRun* r = it->second;
    active.erase(it);
    json d;
    d["id"] = r->id;
    d["scenario"] = stem(r->scenario);
    d["scenario_file"] = r->scenario.string();
    d["planner"] = r->planner;
    d["seed"] = r->seed;
    d["exit_code"] = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    if (WIFSIGNALED(status)) d["signal"] = WTERMSIG(status);
    std::ofstream(runs_dir / r->id / kDoneFile) << d.dump(2) << "\n";
    ++done;
    progress();
  }
  std::vector<BenchRecord> records;
  for (const BenchRun& r : runs) {
    if (auto rec = readBenchRecord(runs_dir / r.id)) records.push_back(std::move(*rec));
  }
  writeResults(records, o.out_dir, o.write_summary);
  if (!o.quiet) {
    int failed = 0;
    for (const auto& r : records) failed += r.outcome == "failed" ? 1 : 0;
    std::fprintf(stderr, "bench: %zu runs, %d failed; %s/results.csv, %s/summary.md\n", records.size(), failed,
                 o.out_dir.string().c_str(), o.out_dir.string().c_str());
  }
  return launch_failures > 0 ? 1 : 0;
}

int mergeBench(const std::vector<fs::path>& dirs, const fs::path& out_dir) {
  for (const fs::path& d : dirs) {
    if (!fs::is_directory(d / "runs")) throw InputError("--merge: " + d.string() + " is not a bench directory");
  }
  fs::create_directories(out_dir);
  writeResults(collect(dirs), out_dir, true);
  return 0;
}

}  // namespace pfdrive::app
