#pragma once
// Helpers for the integration tests: run the real pfdrive binary, read what it wrote.
#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_dirs.hpp"

namespace pfdrive::test {

inline const std::filesystem::path kSourceRoot = PFDRIVE_SOURCE_ROOT;
inline const std::filesystem::path kTestData = PFDRIVE_TEST_DATA;

// A scenario's text whose net is named relative to its folder ("../sumo_nets/...", or from deeper), with that
// path made absolute: for a copy of the scenario written to another folder. Throws when it names none.
inline std::string withAbsoluteNets(const std::string& text) {
  static const std::regex kRelative(R"((\.\./)+sumo_nets)");
  if (!std::regex_search(text, kRelative)) throw std::runtime_error("no ../sumo_nets path in the scenario text");
  return std::regex_replace(text, kRelative, (kSourceRoot / "sumo_nets").string());
}

struct RunOutput {
  int exit_code = -1;
  std::string output;  // stdout and stderr
  std::filesystem::path out_dir;
};

struct CommandOutput {
  int exit_code = -1;
  std::string text;
};

// Runs a shell command; `text` is what it wrote to the streams `redirect` keeps.
inline CommandOutput runShell(const std::string& cmd, const std::string& redirect = "2>&1") {
  CommandOutput r;
  FILE* pipe = popen((cmd + " " + redirect).c_str(), "r");
  char buf[4096];
  while (pipe && fgets(buf, sizeof(buf), pipe)) r.text += buf;
  const int status = pipe ? pclose(pipe) : -1;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// Runs `pfdrive ARGS` with the output directory `name`; `wrapper` is put before it (`env -u X`, `xvfb-run`).
inline RunOutput runPfdrive(const std::string& args, const std::string& name, const std::string& wrapper = "") {
  RunOutput r;
  r.out_dir = freshDir(name) / "run";
  const CommandOutput c = runShell((wrapper.empty() ? "" : wrapper + " ") + std::string(PFDRIVE_BINARY) + " " + args +
                                   " --out " + r.out_dir.string());
  r.exit_code = c.exit_code;
  r.output = c.text;
  return r;
}

// While it lives, every core is busy: one spinning thread per hardware thread (a loaded CI machine).
class CpuHog {
 public:
  CpuHog() {
    const unsigned n = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i < n; ++i) {
      threads_.emplace_back([this] {
        volatile double x = 1.0;
        while (!stop_.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
      });
    }
  }
  ~CpuHog() {
    stop_ = true;
    for (std::thread& t : threads_) t.join();
  }
  CpuHog(const CpuHog&) = delete;
  CpuHog& operator=(const CpuHog&) = delete;

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

// A file of tests/data, as a path string.
inline std::string testData(const std::string& rel) { return (kTestData / rel).string(); }

// The last line of a command's output (pfdrive's own error line).
inline std::string lastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && t.back() == '\n') t.pop_back();
  return t.substr(t.find_last_of('\n') + 1);
}

// The whole file as a string.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Two runs wrote the same trace.csv, metrics.json and (with_plans) plans.csv, each of more than 100 bytes.
inline void expectSameOutputs(const RunOutput& a, const RunOutput& b, bool with_plans = true) {
  for (const char* f : {"trace.csv", "metrics.json", "plans.csv"}) {
    if (!with_plans && std::string(f) == "plans.csv") continue;
    const std::string bytes = slurp(a.out_dir / f);
    EXPECT_GT(bytes.size(), 100u) << f;
    EXPECT_EQ(bytes, slurp(b.out_dir / f)) << f;
  }
}

struct PngInfo {
  bool valid = false;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
};

// The 8-byte PNG signature, then the IHDR chunk: length (4), "IHDR" (4), width and height (big-endian).
inline PngInfo readPngHeader(const std::filesystem::path& p) {
  const std::string bytes = slurp(p).substr(0, 24);
  PngInfo info;
  if (bytes.size() < 24 || bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || bytes.compare(12, 4, "IHDR") != 0) {
    return info;
  }
  auto be32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  info.valid = true;
  info.width = be32(16);
  info.height = be32(20);
  return info;
}

inline nlohmann::json readMetrics(const RunOutput& r) {
  std::ifstream in(r.out_dir / "metrics.json");
  return nlohmann::json::parse(in);
}

// trace.csv as columns by name.
struct Trace {
  std::map<std::string, std::vector<double>> col;
  std::map<std::string, std::vector<std::string>> text;  // the same cells as written (for text columns)
  std::size_t rows = 0;
  const std::vector<double>& operator[](const std::string& c) const { return col.at(c); }
};

inline Trace readTrace(const RunOutput& r) {
  Trace t;
  std::ifstream in(r.out_dir / "trace.csv");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  while (std::getline(in, line)) {
    std::stringstream ls(line);
    std::string cell;
    for (std::size_t i = 0; i < names.size(); ++i) {
      std::getline(ls, cell, ',');
      t.col[names[i]].push_back(cell.empty() ? std::nan("") : std::strtod(cell.c_str(), nullptr));
      t.text[names[i]].push_back(cell);
    }
    ++t.rows;
  }
  return t;
}

// Vehicle `id` at one SUMO time step of fcd.xml.
struct FcdRecord {
  double time = 0.0;
  double speed = 0.0;
  std::string lane;
};

// Every vehicle at each SUMO time step of fcd.xml (one <vehicle .../> line per vehicle and step), by id.
inline std::map<std::string, std::vector<FcdRecord>> fcdRecordsById(const RunOutput& r) {
  std::ifstream in(r.out_dir / "fcd.xml");
  std::map<std::string, std::vector<FcdRecord>> out;
  const std::regex ts(R"(<timestep time="([0-9.]+)\")");
  const std::regex veh(R"re(<vehicle id="([^"]+)"[^>]* speed="([0-9.\-]+)")re");
  const std::regex lane(R"( lane="([^"]*)\")");
  double time = 0.0;
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_search(line, m, ts)) {
      time = std::stod(m[1]);
    } else if (std::regex_search(line, m, veh)) {
      std::vector<FcdRecord>& records = out[m[1]];
      FcdRecord rec{time, std::stod(m[2]), ""};
      if (std::regex_search(line, m, lane)) rec.lane = m[1];
      records.push_back(std::move(rec));
    }
  }
  return out;
}

// Vehicle `id` at each SUMO time step of fcd.xml.
inline std::vector<FcdRecord> fcdRecords(const RunOutput& r, const std::string& id) {
  std::map<std::string, std::vector<FcdRecord>> all = fcdRecordsById(r);
  const auto it = all.find(id);
  return it == all.end() ? std::vector<FcdRecord>{} : std::move(it->second);
}

// Speed of vehicle `id` at each SUMO time step of fcd.xml: (time, speed).
inline std::vector<std::pair<double, double>> fcdSpeeds(const RunOutput& r, const std::string& id) {
  std::vector<std::pair<double, double>> out;
  for (const FcdRecord& rec : fcdRecords(r, id)) out.emplace_back(rec.time, rec.speed);
  return out;
}

// The ego's speed as SUMO holds it (fcd.xml) against its own (trace.csv), step by step.
struct EgoSpeedInSumo {
  std::size_t steps = 0;      // fcd.xml rows of the ego
  std::size_t unmatched = 0;  // of which at a time trace.csv has no row for
  double max_abs_dv = 0.0;    // the largest |fcd - trace| [m/s]
  double worst_t_s = 0.0;     // where it was
  int lane_switches = 0;      // steps where SUMO's lane of the ego changed within an edge
  int edge_switches = 0;      // steps where its edge changed
};

// `before_run`: fcd.xml's first records of the ego that SUMO drove before the run began (a vehicle of the
// demand taken over is in fcd.xml from the step SUMO departed it, one step before the run's t = 0).
inline EgoSpeedInSumo egoSpeedInSumo(const RunOutput& r, const std::string& ego_id = "ego",
                                     std::size_t before_run = 0) {
  const Trace t = readTrace(r);
  std::map<long, double> trace_speed;  // by the step's time in ms
  for (std::size_t i = 0; i < t.rows; ++i) trace_speed[std::lround(t["t_s"][i] * 1000.0)] = t["v_mps"][i];
  std::vector<FcdRecord> fcd = fcdRecords(r, ego_id);
  fcd.erase(fcd.begin(), fcd.begin() + static_cast<std::ptrdiff_t>(std::min(before_run, fcd.size())));
  const auto edge = [](const std::string& lane) { return lane.substr(0, lane.rfind('_')); };
  EgoSpeedInSumo e;
  e.steps = fcd.size();
  // SUMO's clock runs ahead of the run's by the time SUMO's traffic ran before the ego entered.
  const long offset_ms =
      fcd.empty() || t.rows == 0 ? 0 : std::lround(fcd.front().time * 1000.0) - std::lround(t["t_s"].front() * 1000.0);
  for (std::size_t i = 0; i < fcd.size(); ++i) {
    const auto it = trace_speed.find(std::lround(fcd[i].time * 1000.0) - offset_ms);
    if (it == trace_speed.end()) {
      ++e.unmatched;
    } else if (std::abs(fcd[i].speed - it->second) > e.max_abs_dv) {
      e.max_abs_dv = std::abs(fcd[i].speed - it->second);
      e.worst_t_s = fcd[i].time;
    }
    if (i > 0 && fcd[i].lane != fcd[i - 1].lane) {
      ++(edge(fcd[i].lane) == edge(fcd[i - 1].lane) ? e.lane_switches : e.edge_switches);
    }
  }
  return e;
}

}  // namespace pfdrive::test
