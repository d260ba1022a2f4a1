#pragma once
// Helpers for the integration tests: run the real pfdrive binary, read what it wrote.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pfdrive::test {

inline const std::filesystem::path kSourceRoot = PFDRIVE_SOURCE_ROOT;
inline const std::filesystem::path kTestData = PFDRIVE_TEST_DATA;

struct RunOutput {
  int exit_code = -1;
  std::string output;  // stdout and stderr
  std::filesystem::path out_dir;
};

// A fresh, empty directory for one test's outputs.
inline std::filesystem::path freshDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("pfdrive_it_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs `pfdrive ARGS` with the output directory `name`.
inline RunOutput runPfdrive(const std::string& args, const std::string& name) {
  RunOutput r;
  r.out_dir = freshDir(name) / "run";
  const std::string cmd = std::string(PFDRIVE_BINARY) + " " + args + " --out " + r.out_dir.string() + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  char buf[4096];
  while (pipe && fgets(buf, sizeof(buf), pipe)) r.output += buf;
  const int status = pipe ? pclose(pipe) : -1;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// The whole file as a string.
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline nlohmann::json readMetrics(const RunOutput& r) {
  std::ifstream in(r.out_dir / "metrics.json");
  return nlohmann::json::parse(in);
}

// trace.csv as columns by name.
struct Trace {
  std::map<std::string, std::vector<double>> col;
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
    }
    ++t.rows;
  }
  return t;
}

// Speed of vehicle `id` at each SUMO time step of fcd.xml: (time, speed).
inline std::vector<std::pair<double, double>> fcdSpeeds(const RunOutput& r, const std::string& id) {
  std::ifstream in(r.out_dir / "fcd.xml");
  std::vector<std::pair<double, double>> out;
  const std::regex ts(R"(<timestep time="([0-9.]+)\")");
  const std::regex veh("<vehicle id=\"" + id + "\"[^>]* speed=\"([0-9.\\-]+)\"");
  double time = 0.0;
  std::smatch m;
  for (std::string line; std::getline(in, line);) {
    if (std::regex_search(line, m, ts)) {
      time = std::stod(m[1]);
    } else if (std::regex_search(line, m, veh)) {
      out.emplace_back(time, std::stod(m[1]));
    }
  }
  return out;
}

}  // namespace pfdrive::test
