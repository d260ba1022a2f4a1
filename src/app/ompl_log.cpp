#include "app/ompl_log.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

namespace pfdrive::app {

namespace {

using json = nlohmann::ordered_json;

constexpr const char* kOutcomes[] = {"ok", "missed", "failed"};

// A number as the log writes it; empty (read back as NULL) for what is missing or not finite.
std::string value(double v) {
  if (!std::isfinite(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

// Words of a name joined by '_': the log splits lines on spaces, and the statistics script's SQL takes the
// names as they are.
std::string token(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '.' || c == '-' ? c : '_';
  return out.empty() ? "unnamed" : out;
}

std::string hostName() {
  char buf[256] = {};
  if (gethostname(buf, sizeof(buf) - 1) != 0 || buf[0] == '\0') return "UNKNOWN";
  return token(buf);
}

std::string cpuInfo() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  int cores = 0;
  std::string model;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      ++cores;
      if (model.empty()) model = line.substr(line.find(':') + 2);
    }
  }
  return model.empty() ? "unknown CPU\n" : model + ", " + std::to_string(cores) + " logical cores\n";
}

struct Property {
  const char* name;
  const char* type;
};
constexpr Property kRunProperties[] = {
    {"scenario", "ENUM"},
    {"seed", "INTEGER"},
    {"budget", "REAL"},
    {"outcome", "ENUM"},
    {"solved", "BOOLEAN"},
    {"time", "REAL"},
    {"cost", "REAL"},
    {"min_ttc", "REAL"},
    {"mean_speed", "REAL"},
    {"collisions", "INTEGER"},
    {"road_departures", "INTEGER"},
    {"fallbacks", "INTEGER"},
    {"score", "REAL"},
    {"wall_time", "REAL"},
};

std::vector<std::string> runValues(const BenchRecord& r, int scenario_index) {
  const int outcome =
      static_cast<int>(std::find(std::begin(kOutcomes), std::end(kOutcomes), r.outcome) - std::begin(kOutcomes));
  const json& m = r.metrics;
  return {std::to_string(scenario_index),
          std::to_string(r.seed),
          r.budget ? value(*r.budget) : "",
          std::to_string(outcome),
          succeeded(r) ? "1" : "0",
          value(metricNumber(m, "plan_time_ms", "mean") * 1e-3),
          value(metricNumber(m, "plan_cost", "mean")),
          value(metricNumber(m, "ttc", "min_s")),
          value(metricNumber(m, "mean_speed_mps")),
          value(metricNumber(m, "collisions")),
          value(metricNumber(m, "road_departures")),
          value(metricNumber(m, "fallbacks")),
          value(metricNumber(m, "score")),
          value(r.wall_s)};
}

// One run's progress line: "time,best_cost,found_share,;" per call.
std::string progressLine(const BenchRecord& r) {
  const json& m = r.metrics;
  if (!m.is_object() || !m.contains("anytime") || !m["anytime"].is_object()) return "";
  const json& a = m["anytime"];
  const auto list = [&](const char* key) { return a.contains(key) && a[key].is_array() ? a[key] : json::array(); };
  const json time = list("time_ms"), cost = list("best_cost"), found = list("found_share");
  std::string line;
  for (std::size_t j = 0; j < time.size(); ++j) {
    const auto num = [](const json& l, std::size_t i) {
      return i < l.size() && l[i].is_number() ? l[i].get<double>() : std::nan("");
    };
    line += value(num(time, j) * 1e-3) + "," + value(num(cost, j)) + "," + value(num(found, j)) + ",;";
  }
  return line;
}

}  // namespace

std::string omplBenchmarkLog(const std::vector<BenchRecord>& records, const std::string& experiment,
                             const std::string& setup) {
  std::vector<std::string> scenarios, planners;
  for (const BenchRecord& r : records) {
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end()) scenarios.push_back(r.scenario);
    if (std::find(planners.begin(), planners.end(), r.planner) == planners.end()) planners.push_back(r.planner);
  }
  double total_s = 0.0, longest_s = 0.0;
  std::map<std::string, int> runs_of;
  for (const BenchRecord& r : records) {
    total_s += r.wall_s;
    longest_s = std::max(longest_s, r.wall_s);
    ++runs_of[r.planner];
  }
  int most_runs = 0;
  for (const auto& [planner, n] : runs_of) most_runs = std::max(most_runs, n);
  std::ostringstream out;
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof(date), "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  out << "pfdrive version " PFDRIVE_VERSION "\n"
      << "Experiment " << token(experiment) << "\n"
      << "Running on " << hostName() << "\n"
      << "Starting at " << date << "\n"
      << "<<<|\n"
      << setup << (setup.empty() || setup.back() == '\n' ? "" : "\n") << "|>>>\n"
      << "<<<|\n"
      << cpuInfo() << "|>>>\n"
      << (records.empty() ? 0 : records.front().seed) << " is the random seed\n"
      << value(longest_s) << " seconds per run\n"
      << "0 MB per run\n"
      << most_runs << " runs per planner\n"
      << value(total_s) << " seconds spent to collect the data\n"
      << "2 enum types\n"
      << "scenario";
  for (const std::string& s : scenarios) out << '|' << token(s);
  out << "\noutcome";
  for (const char* o : kOutcomes) out << '|' << o;
  out << "\n" << planners.size() << " planners\n";
  for (const std::string& planner : planners) {
    std::vector<const BenchRecord*> rs;
    for (const BenchRecord& r : records) {
      if (r.planner == planner) rs.push_back(&r);
    }
    out << token(planner) << "\n0 common properties\n" << std::size(kRunProperties) << " properties for each run\n";
    for (const Property& p : kRunProperties) out << p.name << ' ' << p.type << '\n';
    out << rs.size() << " runs\n";
    std::vector<std::string> progress;
    bool any_progress = false;
    for (const BenchRecord* r : rs) {
      const int scenario_index =
          static_cast<int>(std::find(scenarios.begin(), scenarios.end(), r->scenario) - scenarios.begin());
      for (const std::string& v : runValues(*r, scenario_index)) out << v << "; ";
      out << '\n';
      progress.push_back(progressLine(*r));
      any_progress = any_progress || !progress.back().empty();
    }
    if (any_progress) {
      out << "3 progress properties for each run\ntime REAL\nbest_cost REAL\nfound_share REAL\n"
          << progress.size() << " runs\n";
      for (const std::string& line : progress) out << line << '\n';
    }
    out << ".\n";
  }
  return out.str();
}

void writeOmplBenchmarkLog(const std::vector<BenchRecord>& records, const std::string& experiment,
                           const std::string& setup, const std::filesystem::path& file) {
  std::ofstream(file) << omplBenchmarkLog(records, experiment, setup);
}

}  // namespace pfdrive::app
