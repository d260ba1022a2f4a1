// pfdrive bench on real runs: results, a crashing run, resume, shards and merge; the exit codes, the
// --min-score gate and the JUnit file (parsed by Python's xml.etree, as CI reporters parse it).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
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

// A JUnit file as Python's xml.etree reads it (junitparser is not on the machine; the reporters of GitLab,
// Jenkins and GitHub read the same elements): {"tag", "attrib", "suites": [{"attrib", "cases": [{classname,
// name, time, result (passed|failure|error), message, type, text, system_out}]}]}, or {"parse_error": ...}.
nlohmann::json parseJunit(const std::filesystem::path& file) {
  const auto script = file.parent_path() / "parse_junit.py";
  std::ofstream(script) << R"(import json, sys
import xml.etree.ElementTree as ET
try:
    root = ET.parse(sys.argv[1]).getroot()
except ET.ParseError as e:
    print(json.dumps({"parse_error": str(e)}))
    sys.exit(0)
out = {"tag": root.tag, "attrib": dict(root.attrib), "suites": []}
for s in root:
    cases = []
    for c in s.findall("testcase"):
        d = dict(c.attrib)
        d["result"] = "passed"
        for kind in ("failure", "error"):
            e = c.find(kind)
            if e is not None:
                d.update(result=kind, message=e.get("message", ""), type=e.get("type", ""), text=e.text or "")
        so = c.find("system-out")
        d["system_out"] = so.text or "" if so is not None else ""
        cases.append(d)
    out["suites"].append({"tag": s.tag, "attrib": dict(s.attrib), "cases": cases})
print(json.dumps(out))
)";
  const CommandOutput c = runShell("python3 " + script.string() + " " + file.string(), "2>/dev/null");
  if (c.exit_code != 0) return {{"parse_error", "python3 exited " + std::to_string(c.exit_code)}};
  return nlohmann::json::parse(c.text);
}

// The scenario of the tests with an expectation no run can meet (a mean speed of 30 m/s, not 3), in dir.
std::filesystem::path unreachableScenario(const std::filesystem::path& dir) {
  std::string text = withAbsoluteNets(slurp(kScenario));
  const std::string key = "min_mean_speed_mps: 3\n";
  EXPECT_NE(text.find(key), std::string::npos);
  text.replace(text.find(key), key.size(), "min_mean_speed_mps: 30\n");
  const auto file = dir / "too_fast.yaml";
  std::ofstream(file) << text;
  return file;
}

// A bench directory of hand-written finished runs: `scores` per (scenario, planner) group, one run each.
void fakeBench(const std::filesystem::path& dir,
               const std::vector<std::tuple<std::string, std::string, std::vector<double>>>& groups) {
  for (const auto& [scenario, planner, scores] : groups) {
    for (std::size_t i = 0; i < scores.size(); ++i) {
      const std::string id = scenario + "__" + planner + "__seed" + std::to_string(i + 1);
      const auto run = dir / "runs" / id;
      std::filesystem::create_directories(run);
      std::ofstream(run / "done.json") << nlohmann::json{{"id", id},      {"scenario", scenario}, {"planner", planner},
                                                         {"seed", i + 1}, {"exit_code", 0},       {"wall_s", 1.5}}
                                              .dump();
      nlohmann::json m = {
          {"scenario", scenario},   {"planner", planner},       {"seed", i + 1},
          {"status", "ok"},         {"collisions", 0},          {"road_departures", 0},
          {"mean_speed_mps", 13.0}, {"expectations_met", true}, {"expectations_failed", nlohmann::json::array()}};
      if (std::isfinite(scores[i])) m["score"] = scores[i];
      std::ofstream(run / "metrics.json") << m.dump();
    }
  }
}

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
  EXPECT_NE(summary.find("| max lon. jerk [m/s³] | comfortable | comfort exceptions | score |"), std::string::npos)
      << summary;
}

TEST(Bench, JunitHasOneTestCasePerRun) {
  const auto dir = freshDir("bench_junit");
  const auto junit = dir / "reports/junit.xml";  // its folder is created
  ASSERT_EQ(shell(std::string(PFDRIVE_BINARY) + " bench " + kScenario + " --planners pf,lanekeep --seeds 1 " +
                  "--duration 5 --jobs 2 --out " + (dir / "b").string() + " --junit " + junit.string()),
            0);
  const nlohmann::json x = parseJunit(junit);
  ASSERT_FALSE(x.contains("parse_error")) << x.dump(2);
  EXPECT_EQ(x["tag"], "testsuites");
  EXPECT_EQ(x["attrib"]["tests"], "2");
  ASSERT_EQ(x["suites"].size(), 1u);
  const nlohmann::json& suite = x["suites"][0];
  EXPECT_EQ(suite["tag"], "testsuite");
  EXPECT_EQ(suite["attrib"]["name"], "pfdrive bench");
  EXPECT_EQ(suite["attrib"]["tests"], "2");
  EXPECT_EQ(suite["attrib"]["failures"], "0");
  EXPECT_EQ(suite["attrib"]["errors"], "0");
  ASSERT_EQ(suite["cases"].size(), 2u);
  std::set<std::string> names;
  double time_s = 0.0;
  for (const auto& c : suite["cases"]) {
    EXPECT_EQ(c["classname"], "overtaking_standstill");
    EXPECT_EQ(c["result"], "passed");
    EXPECT_GT(std::stod(c["time"].get<std::string>()), 0.0);  // the run's wall seconds
    EXPECT_NE(c["system_out"].get<std::string>().find("collisions: 0"), std::string::npos) << c.dump();
    names.insert(c["name"]);
    time_s += std::stod(c["time"].get<std::string>());
  }
  EXPECT_EQ(names, (std::set<std::string>{"pf seed 1", "lanekeep seed 1"}));
  EXPECT_NEAR(std::stod(suite["attrib"]["time"].get<std::string>()), time_s, 0.002);
}

TEST(Bench, MissedExpectationExitsOneAndIsAJunitFailure) {
  const auto dir = freshDir("bench_missed");
  const auto scenario = unreachableScenario(dir);
  const CommandOutput c = runShell(std::string(PFDRIVE_BINARY) + " bench " + scenario.string() + " " + kScenario +
                                   " --planners lanekeep --seeds 1 --duration 3 --jobs 2 --out " +
                                   (dir / "b").string() + " --junit " + (dir / "junit.xml").string());
  EXPECT_EQ(c.exit_code, 1) << c.text;
  EXPECT_NE(c.text.find("too_fast__lanekeep__seed1 missed its expectations"), std::string::npos) << c.text;
  const nlohmann::json x = parseJunit(dir / "junit.xml");
  ASSERT_FALSE(x.contains("parse_error")) << x.dump(2);
  EXPECT_EQ(x["suites"][0]["attrib"]["failures"], "1");
  EXPECT_EQ(x["suites"][0]["attrib"]["errors"], "0");
  for (const auto& tc : x["suites"][0]["cases"]) {
    if (tc["classname"] != "too_fast") {
      EXPECT_EQ(tc["result"], "passed") << tc.dump();
      continue;
    }
    EXPECT_EQ(tc["result"], "failure");
    EXPECT_NE(tc["message"].get<std::string>().find("min_mean_speed"), std::string::npos) << tc.dump();
    for (const char* s : {"expectations missed:", "collisions: 0", "road departures: 0", "mean speed: ", "min TTC: "}) {
      EXPECT_NE(tc["text"].get<std::string>().find(s), std::string::npos) << s << " in " << tc.dump();
    }
  }
}

TEST(Bench, KilledRunIsReportedAsFailedAndResumeRedoesNothingElse) {
  const auto dir = freshDir("bench_kill");
  // A wrapper that kills seed 2's run and starts the others normally.
  // Its last words hold an ANSI colour escape and a byte that is not UTF-8, which XML cannot carry as is.
  const auto wrapper = dir / "wrapper.sh";
  std::ofstream(wrapper) << "#!/bin/sh\ncase \"$*\" in *'--seed 2 '*)\n"
                            "  i=0; while [ $i -lt 50 ]; do echo \"line $i\" >&2; i=$((i+1)); done\n"
                            "  printf 'dying \\033[31m<&>\\377\\n' >&2; kill -9 $$;;\nesac\nexec \"$@\"\n";
  std::filesystem::permissions(wrapper, std::filesystem::perms::owner_all);
  const std::string cmd = std::string(PFDRIVE_BINARY) + " bench " + kScenario +
                          " --planners lanekeep --seeds 1-3 --duration 3 --out " + (dir / "b").string() + " --junit " +
                          (dir / "junit.xml").string();
  // A run that crashed: exit 3, whatever the others did.
  EXPECT_EQ(shell(cmd + " --runner " + wrapper.string()), 3);
  const Csv csv = readCsv(dir / "b/results.csv");
  ASSERT_EQ(csv.rows.size(), 3u);
  for (const auto& r : csv.rows) {
    const bool killed = r[csv.col("run_id")] == "overtaking_standstill__lanekeep__seed2";
    EXPECT_EQ(r[csv.col("outcome")], killed ? "failed" : "ok") << r[csv.col("run_id")];
  }
  // Its stderr is kept.
  std::ifstream err(dir / "b/runs/overtaking_standstill__lanekeep__seed2/stderr.txt");
  EXPECT_NE(std::string(std::istreambuf_iterator<char>(err), {}).find("dying"), std::string::npos);
  // In the JUnit file it is an error with the tail of that stderr: its last 40 lines (11 to 49, then
  // "dying"), the escape and the broken byte replaced.
  const nlohmann::json x = parseJunit(dir / "junit.xml");
  ASSERT_FALSE(x.contains("parse_error")) << x.dump(2);
  EXPECT_EQ(x["suites"][0]["attrib"]["errors"], "1");
  EXPECT_EQ(x["suites"][0]["attrib"]["failures"], "0");
  for (const auto& tc : x["suites"][0]["cases"]) {
    if (tc["name"] != "lanekeep seed 2") {
      EXPECT_EQ(tc["result"], "passed") << tc.dump();
      continue;
    }
    EXPECT_EQ(tc["result"], "error");
    EXPECT_EQ(tc["message"], "killed by signal 9; no metrics.json");
    const std::string text = tc["text"];
    EXPECT_NE(text.find("dying \uFFFD[31m<&>\uFFFD"), std::string::npos) << text;
    EXPECT_NE(text.find("line 11\n"), std::string::npos) << text;
    EXPECT_EQ(text.find("line 10\n"), std::string::npos) << text;
  }
  // Resume: finished runs are not redone (their metrics.json keeps its time stamp); the killed run is
  // finished too, so the bench still exits 3.
  const auto m1 = dir / "b/runs/overtaking_standstill__lanekeep__seed1/metrics.json";
  const auto before = std::filesystem::last_write_time(m1);
  EXPECT_EQ(shell(cmd), 3);
  EXPECT_EQ(std::filesystem::last_write_time(m1), before);
}

TEST(Bench, ShardsSplitTheSweepAndMergeRejoinsIt) {
  const auto dir = freshDir("bench_shard");
  const std::string base =
      std::string(PFDRIVE_BINARY) + " bench " + kScenario + " --planners lanekeep --seeds 1-3 --duration 2 --out ";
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

TEST(Bench, MinScoreGatesTheMeanScoreOfEachScenarioAndPlanner) {
  const auto dir = freshDir("bench_score");
  // a x pf: 0.5 and 0.7 (mean 0.6, std 0.141); a x lanekeep: 0.3; b x pf: no score.
  fakeBench(dir / "in", {{"a", "pf", {0.5, 0.7}}, {"a", "lanekeep", {0.3}}, {"b", "pf", {std::nan("")}}});
  const std::string merge = std::string(PFDRIVE_BINARY) + " bench --merge " + (dir / "in").string() + " --out ";
  // Without a gate: every run met its expectations.
  EXPECT_EQ(runShell(merge + (dir / "m0").string()).exit_code, 0);
  const std::string summary = slurp(dir / "m0/summary.md");
  EXPECT_NE(summary.find("| 0.600 ± 0.141 |\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("| 0.300 ± 0.000 |\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("| – |\n"), std::string::npos) << summary;  // b x pf
  EXPECT_EQ(summary.find("Score gate"), std::string::npos) << summary;

  // 0.5: a x lanekeep is below, b x pf has no score; stderr and summary.md name both, not a x pf.
  const CommandOutput low =
      runShell(merge + (dir / "m1").string() + " --min-score 0.5 --junit " + (dir / "m1/junit.xml").string());
  EXPECT_EQ(low.exit_code, 1) << low.text;
  const std::string gated = slurp(dir / "m1/summary.md");
  for (const std::string& text : {low.text, gated}) {
    EXPECT_NE(text.find("a × lanekeep: mean score 0.300 over 1 run is below 0.500"), std::string::npos) << text;
    EXPECT_NE(text.find("b × pf: no score"), std::string::npos) << text;
    EXPECT_EQ(text.find("a × pf:"), std::string::npos) << text;
  }
  EXPECT_NE(gated.find("Score gate (--min-score 0.500): **failed**"), std::string::npos) << gated;
  const nlohmann::json x = parseJunit(dir / "m1/junit.xml");
  ASSERT_FALSE(x.contains("parse_error")) << x.dump(2);
  EXPECT_EQ(x["suites"][0]["attrib"]["tests"], "4");
  EXPECT_NE(x["suites"][0]["cases"][0]["system_out"].get<std::string>().find("score: "), std::string::npos);

  // Only a x pf and a x lanekeep, gate at 0.3: passes (a mean equal to the bound is not below it).
  fakeBench(dir / "in2", {{"a", "pf", {0.5, 0.7}}, {"a", "lanekeep", {0.3}}});
  const std::string merge2 = std::string(PFDRIVE_BINARY) + " bench --merge " + (dir / "in2").string() + " --out ";
  EXPECT_EQ(runShell(merge2 + (dir / "m2").string() + " --min-score 0.3").exit_code, 0);
  EXPECT_NE(slurp(dir / "m2/summary.md").find("Score gate (--min-score 0.300): passed"), std::string::npos);
  EXPECT_EQ(runShell(merge2 + (dir / "m3").string() + " --min-score 0.31").exit_code, 1);
}

TEST(Bench, MinScoreOutsideZeroToOneIsBadInput) {
  const std::filesystem::path out = freshPath("min_score_bad");
  for (const char* x : {"-0.1", "1.5", "nan", "inf", "abc"}) {
    const CommandOutput c = runShell(std::string(PFDRIVE_BINARY) + " bench " + kScenario +
                                     " --planners lanekeep --duration 1 --min-score " + x + " --out " + out.string());
    EXPECT_EQ(c.exit_code, 2) << x << ": " << c.text;
    EXPECT_NE(c.text.find("--min-score"), std::string::npos) << x << ": " << c.text;
  }
  EXPECT_FALSE(std::filesystem::exists(out / "runs"));  // nothing ran
}

TEST(Bench, RunJunitIsOneTestCase) {
  const auto dir = freshDir("run_junit");
  // A run that met its expectations.
  const CommandOutput ok = runShell(std::string(PFDRIVE_BINARY) + " run " + kScenario +
                                    " --planner lanekeep --seed 4 --duration 3 --quiet --out " + (dir / "a").string() +
                                    " --junit " + (dir / "a.xml").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.text;
  nlohmann::json x = parseJunit(dir / "a.xml");
  ASSERT_FALSE(x.contains("parse_error")) << x.dump(2);
  EXPECT_EQ(x["suites"][0]["attrib"]["name"], "pfdrive run");
  ASSERT_EQ(x["suites"][0]["cases"].size(), 1u);
  const nlohmann::json a = x["suites"][0]["cases"][0];
  EXPECT_EQ(a["classname"], "overtaking_standstill");
  EXPECT_EQ(a["name"], "lanekeep seed 4");
  EXPECT_EQ(a["result"], "passed");
  EXPECT_GT(std::stod(a["time"].get<std::string>()), 0.0);

  // A run that missed one: a failure naming it.
  const auto scenario = unreachableScenario(dir);
  const CommandOutput missed = runShell(std::string(PFDRIVE_BINARY) + " run " + scenario.string() +
                                        " --planner lanekeep --duration 3 --quiet --out " + (dir / "b").string() +
                                        " --junit " + (dir / "b.xml").string());
  EXPECT_EQ(missed.exit_code, 1) << missed.text;
  x = parseJunit(dir / "b.xml");
  ASSERT_FALSE(x.contains("parse_error")) << x.dump(2);
  EXPECT_EQ(x["suites"][0]["attrib"]["failures"], "1");
  const nlohmann::json b = x["suites"][0]["cases"][0];
  EXPECT_EQ(b["classname"], "too_fast");
  EXPECT_EQ(b["result"], "failure");
  EXPECT_NE(b["message"].get<std::string>().find("min_mean_speed"), std::string::npos) << b.dump();

  // A run that could not start (the planner is unknown): an error with the message, exit 2.
  const CommandOutput bad = runShell(std::string(PFDRIVE_BINARY) + " run " + kScenario + " --planner teleport " +
                                     "--quiet --out " + (dir / "c").string() + " --junit " + (dir / "c.xml").string());
  EXPECT_EQ(bad.exit_code, 2) << bad.text;
  x = parseJunit(dir / "c.xml");
  ASSERT_FALSE(x.contains("parse_error")) << x.dump(2);
  EXPECT_EQ(x["suites"][0]["attrib"]["errors"], "1");
  const nlohmann::json c = x["suites"][0]["cases"][0];
  EXPECT_EQ(c["name"], "teleport seed default");
  EXPECT_EQ(c["result"], "error");
  EXPECT_NE(c["text"].get<std::string>().find("--planner"), std::string::npos) << c.dump();
}

TEST(Bench, SweepJunitHasOneTestCasePerEpisodeAndPlanner) {
  const auto dir = freshDir("sweep_junit");
  const CommandOutput c = runShell(std::string(PFDRIVE_BINARY) + " sweep --episodes 2 --duration 15 " +
                                   "--planners lanekeep --jobs 2 --quiet --out " + (dir / "s").string() + " --junit " +
                                   (dir / "junit.xml").string());
  EXPECT_EQ(c.exit_code, 0) << c.text;
  const nlohmann::json x = parseJunit(dir / "junit.xml");
  ASSERT_FALSE(x.contains("parse_error")) << x.dump(2);
  EXPECT_EQ(x["suites"][0]["attrib"]["name"], "pfdrive sweep");
  ASSERT_EQ(x["suites"][0]["cases"].size(), 2u);
  EXPECT_EQ(x["suites"][0]["cases"][0]["classname"], "ep_0000");
  EXPECT_EQ(x["suites"][0]["cases"][1]["classname"], "ep_0001");
  for (const auto& tc : x["suites"][0]["cases"]) {
    EXPECT_EQ(tc["name"], "lanekeep seed 1");
    EXPECT_EQ(tc["result"], "passed") << tc.dump();
  }
}

TEST(Bench, BrokenScenarioIsBadInputBeforeAnyRun) {
  const auto dir = freshDir("bench_bad_scenario");
  const std::string bad = (kTestData / "bad_scenarios/duplicate_top_level_key.yaml").string();
  const CommandOutput c = runShell(std::string(PFDRIVE_BINARY) + " bench " + kScenario + " " + bad +
                                   " --planners lanekeep --duration 1 --out " + (dir / "b").string());
  EXPECT_EQ(c.exit_code, 2) << c.text;
  EXPECT_NE(c.text.find("duplicate_top_level_key.yaml"), std::string::npos) << c.text;
  EXPECT_FALSE(std::filesystem::exists(dir / "b/runs"));
}

// A bench's runs share which nets have loaded (sim::shareLoadChecks): a net on which SUMO aborts is still
// refused in every run that names it, after runs on a good net and after a run of its own.
TEST(Bench, RunsThatShareLoadChecksStillRefuseANetOnWhichSumoAborts) {
  const auto dir = freshDir("bench_shared_checks");
  const std::string abort_net = (kTestData / "scenarios/junction_abort_net.yaml").string();
  const int code = shell(std::string(PFDRIVE_BINARY) + " bench " + kScenario + " " + abort_net +
                         " --planners lanekeep --seeds 1-2 --duration 2 --jobs 1 --out " + (dir / "b").string());
  EXPECT_NE(code, 0);
  const Csv csv = readCsv(dir / "b/results.csv");
  ASSERT_EQ(csv.rows.size(), 4u);
  for (const auto& r : csv.rows) {
    const std::string id = r[csv.col("run_id")];
    const bool broken = id.rfind("junction_abort_net", 0) == 0;
    EXPECT_EQ(r[csv.col("outcome")], broken ? "failed" : "ok") << id;
    if (!broken) continue;
    std::ifstream err(dir / "b/runs" / id / "stderr.txt");
    const std::string text(std::istreambuf_iterator<char>(err), {});
    EXPECT_NE(text.find("SUMO cannot load the net"), std::string::npos) << id << ": " << text;
    EXPECT_NE(text.find("it aborts"), std::string::npos) << id << ": " << text;
  }
}

// An OMPL benchmark log read the way OMPL's ompl_benchmark_statistics.py reads it (line by line: header,
// "<n> planners", per planner its name, common properties, "<n> properties for each run" with their names and
// types, "<n> runs" of "; "-terminated values, then either "." or a progress block and "."): {"planners":
// [{"name", "properties": [[name, type]], "runs": [[values]], "progress": [[[values per sample]]]}], "enums":
// {name: [values]}}, or {"parse_error": ...}.
nlohmann::json parseOmplLog(const std::filesystem::path& file) {
  const auto script = file.parent_path() / "parse_ompl_log.py";
  std::ofstream(script) << R"(import json, sys
lines = open(sys.argv[1]).read().split("\n")
pos = 0
def line():
    global pos
    pos += 1
    return lines[pos - 1]
def count(suffix):
    l = line()
    if not l.endswith(suffix):
        raise ValueError("line %d: %r does not end in %r" % (pos, l, suffix))
    return int(l.split()[0])
try:
    out = {"planners": [], "enums": {}}
    if line().split()[1] != "version": raise ValueError("no version line")
    out["experiment"] = line().split()[-1]
    if not line().startswith("Running on"): raise ValueError("no host line")
    if not line().startswith("Starting at"): raise ValueError("no date line")
    for _ in range(2):
        if line() != "<<<|": raise ValueError("line %d: no <<<|" % pos)
        while not line().startswith("|>>>"): pass
    out["seed"] = int(line().split()[0])
    float(line().split()[0]); float(line().split()[0])
    count("runs per planner"); float(line().split()[0])
    for _ in range(int(line().split()[0])):
        e = line().split("|")
        out["enums"][e[0]] = e[1:]
    for _ in range(count("planners")):
        p = {"name": line(), "runs": [], "progress": []}
        for _ in range(count("common properties")): line()
        p["properties"] = [line().split() for _ in range(count("properties for each run"))]
        for _ in range(count("runs")):
            l = line()
            if not l.endswith("; "): raise ValueError("line %d: a run line ends in '; '" % pos)
            p["runs"].append(l.split("; ")[:-1])
        nxt = line()
        if nxt != ".":
            names = [line().split() for _ in range(int(nxt.split()[0]))]
            p["progress_properties"] = names
            for _ in range(count("runs")):
                p["progress"].append([s.split(",")[:-1] for s in line().split(";")[:-1]])
            if line() != ".": raise ValueError("line %d: no '.' after the progress" % pos)
        out["planners"].append(p)
    print(json.dumps(out))
except (ValueError, IndexError) as e:
    print(json.dumps({"parse_error": str(e)}))
)";
  const CommandOutput c = runShell("python3 " + script.string() + " " + file.string(), "2>/dev/null");
  if (c.exit_code != 0) return {{"parse_error", "python3 exited " + std::to_string(c.exit_code)}};
  return nlohmann::json::parse(c.text);
}

// The budget sweep: pf and rrt once per budget, lanekeep (which plans nothing) once; every budgeted row has
// its budget, its mean compute time per cycle and the anytime curve; the OMPL log has a planner per planner,
// a run per scenario, seed and budget, and the PF planner's progress series one sample per call.
TEST(Bench, BudgetSweepHasARowPerPlannerBudgetAndSeed) {
  const auto dir = freshDir("bench_budgets");
  ASSERT_EQ(shell(std::string(PFDRIVE_BINARY) + " bench " + kScenario +
                  " --planners pf,rrt,lanekeep --seeds 1 --budgets 2,5 --duration 4 --jobs 2 --out " + dir.string()),
            0);
  const Csv csv = readCsv(dir / "results.csv");
  ASSERT_EQ(csv.rows.size(), 5u);  // pf and rrt at 2 budgets, lanekeep once
  std::map<std::string, std::vector<std::string>> row;
  for (const auto& r : csv.rows) row[r[csv.col("run_id")]] = r;
  for (const char* planner : {"pf", "rrt"}) {
    for (const char* budget : {"2", "5"}) {
      const std::string id = std::string("overtaking_standstill__") + planner + "__budget" + budget + "__seed1";
      ASSERT_TRUE(row.count(id)) << id;
      const auto& r = row[id];
      EXPECT_EQ(r[csv.col("run_budget")], budget) << id;
      EXPECT_EQ(r[csv.col("budget_calls")], budget) << id;
      EXPECT_EQ(r[csv.col("budget_mode")], "deterministic") << id;
      EXPECT_GT(std::stod(r[csv.col("plan_time_ms_mean")]), 0.0) << id;
      EXPECT_FALSE(r[csv.col("plan_cost_mean")].empty()) << id;
    }
  }
  // The PF planner's curve has a point per call; the baselines' one, at the end of the cycle.
  EXPECT_EQ(row["overtaking_standstill__pf__budget5__seed1"][csv.col("anytime_call")], "1;2;3;4;5");
  EXPECT_EQ(row["overtaking_standstill__rrt__budget5__seed1"][csv.col("anytime_call")], "1");
  ASSERT_TRUE(row.count("overtaking_standstill__lanekeep__seed1"));
  EXPECT_EQ(row["overtaking_standstill__lanekeep__seed1"][csv.col("run_budget")], "");
  std::ifstream md(dir / "summary.md");
  const std::string summary(std::istreambuf_iterator<char>(md), {});
  EXPECT_NE(summary.find("| overtaking_standstill | pf @ 5 | 1 | 100 % |"), std::string::npos) << summary;

  const nlohmann::json log = parseOmplLog(dir / "ompl_benchmark.log");
  ASSERT_FALSE(log.contains("parse_error")) << log.dump();
  EXPECT_EQ(log["enums"]["scenario"], nlohmann::json::array({"overtaking_standstill"}));
  ASSERT_EQ(log["planners"].size(), 3u);
  std::map<std::string, nlohmann::json> planners;
  for (const auto& p : log["planners"]) planners[p["name"].get<std::string>()] = p;
  for (const char* name : {"pf", "rrt", "lanekeep"}) {
    ASSERT_TRUE(planners.count(name)) << name;
    const nlohmann::json& p = planners[name];
    EXPECT_EQ(p["runs"].size(), std::string(name) == "lanekeep" ? 1u : 2u) << name;
    for (const auto& run : p["runs"]) EXPECT_EQ(run.size(), p["properties"].size()) << name;
  }
  const nlohmann::json& pf = planners["pf"];
  std::vector<std::string> names;
  for (const auto& prop : pf["properties"]) names.push_back(prop[0]);
  for (const char* needed : {"time", "solved", "budget", "seed", "scenario", "cost"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), needed), names.end()) << needed;
  }
  ASSERT_EQ(pf["progress"].size(), 2u);
  EXPECT_EQ(pf["progress"][0].size(), 2u);  // budget 2: two calls
  EXPECT_EQ(pf["progress"][1].size(), 5u);
  for (const auto& sample : pf["progress"][1]) EXPECT_EQ(sample.size(), 3u);  // time, best_cost, found_share

  // `pfdrive plot` draws the anytime curves of the sweep beside the bench summary.
  const CommandOutput plot =
      runShell("python3 " + (kSourceRoot / "scripts/pfdrive_plot.py").string() + " " + dir.string());
  ASSERT_EQ(plot.exit_code, 0) << plot.text;
  for (const char* figure : {"bench_summary.png", "budget_curves.png"}) {
    const PngInfo png = readPngHeader(dir / "plots" / figure);
    EXPECT_TRUE(png.valid) << figure;
    EXPECT_GE(png.width, 1000u) << figure;
  }
}

TEST(Bench, RunBudgetOptionsOutsideTheirRangesAreBadInput) {
  for (const char* option : {"--budget-calls 0", "--budget-calls 2.5", "--budget-calls 20000", "--budget-wall-s 0",
                             "--budget-wall-s 11", "--budget-wall-s nan"}) {
    const CommandOutput c = runShell(std::string(PFDRIVE_BINARY) + " run " + kScenario + " --duration 1 " + option +
                                     " --out " + freshPath("bad_run_budget").string());
    EXPECT_EQ(c.exit_code, 2) << option << ": " << c.text;
    EXPECT_NE(c.text.find(std::string(option).substr(0, std::string(option).find(' '))), std::string::npos)
        << option << ": " << c.text;
  }
}

TEST(Bench, BadBudgetsAreBadInput) {
  const std::string out = " --out " + freshPath("bad_budgets").string();
  for (const char* budgets : {"2,x", "0", "2,2", "2.5", "20000"}) {
    const CommandOutput c =
        runShell(std::string(PFDRIVE_BINARY) + " bench " + kScenario + " --budgets " + budgets + out);
    EXPECT_EQ(c.exit_code, 2) << budgets << ": " << c.text;
    EXPECT_NE(c.text.find("--budgets"), std::string::npos) << budgets << ": " << c.text;
  }
  // Real time: delta-t in seconds.
  const CommandOutput c =
      runShell(std::string(PFDRIVE_BINARY) + " bench " + kScenario + " --budget realtime --budgets 0.05,11" + out);
  EXPECT_EQ(c.exit_code, 2) << c.text;
  EXPECT_NE(c.text.find("delta-t"), std::string::npos) << c.text;
}

TEST(Bench, BadSeedsAreBadInput) {
  const std::string out = " --out " + freshPath("bad_seeds").string();
  EXPECT_EQ(shell(std::string(PFDRIVE_BINARY) + " bench " + kScenario + " --seeds 5-1" + out), 2);
  EXPECT_EQ(shell(std::string(PFDRIVE_BINARY) + " bench " + kScenario + " --shard 3/2" + out), 2);
}

}  // namespace
}  // namespace pfdrive::test
