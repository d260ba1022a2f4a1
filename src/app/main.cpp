// pfdrive: the command line.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include "app/bench.hpp"
#include "app/embedded.hpp"
#include "app/runner.hpp"
#include "app/sweep.hpp"
#include "common/errors.hpp"
#include "control/controllers.hpp"
#include "eval/junit.hpp"
#include "planner/pf/pf_lanes.hpp"
#include "planner/registry.hpp"
#include "scenario/loader.hpp"

namespace {

// Runs at a time for bench and sweep: at least one, and no more processes than a machine can hold.
constexpr int kMaxJobs = 1024;

void printSummary(const pfdrive::app::RunResult& r) {
  const auto& m = r.metrics;
  const double speedup = m.wall_time_s > 0.0 ? m.sim_time_s / m.wall_time_s : 0.0;
  std::printf("%s | planner %s | seed %llu | %s\n", m.scenario.c_str(), m.planner.c_str(),
              static_cast<unsigned long long>(m.seed), m.status.c_str());
  std::printf("  simulated %.1f s in %.2f s wall (%.0fx real time)\n", m.sim_time_s, m.wall_time_s, speedup);
  std::printf("  distance %.1f m, mean speed %.2f m/s, lane changes %d\n", m.distance_m, m.mean_speed_mps,
              m.lane_changes);
  std::printf("  collisions %d, road departures %d, min gap %s m\n", m.collisions, m.road_departures,
              std::isfinite(m.min_gap_m) ? std::to_string(m.min_gap_m).c_str() : "-");
  if (m.expectations_met) {
    std::printf("  expectations met\n");
  } else {
    for (const auto& f : m.expectations_failed) std::printf("  expectation missed: %s\n", f.c_str());
  }
  std::printf("  outputs: %s/{metrics.json,trace.csv,fcd.xml}\n", r.out_dir.string().c_str());
  std::fflush(stdout);
}

// "pf,rrt" -> planners, each one of the table. Throws InputError naming --planners.
std::vector<std::string> parsePlanners(const std::string& text) {
  std::vector<std::string> planners;
  std::stringstream ps(text);
  for (std::string p; std::getline(ps, p, ',');) {
    planners.emplace_back(pfdrive::app::plannerOption("--planners", p).name);
  }
  if (planners.empty()) throw pfdrive::InputError("--planners: no planner given");
  return planners;
}

// `run --junit`: the run as one test case, with the figures of the metrics.json it wrote.
void writeRunJunit(const std::filesystem::path& file, const pfdrive::app::RunOptions& ro,
                   const pfdrive::app::RunResult& r, double wall_s) {
  pfdrive::eval::RunReport report;
  report.scenario = ro.scenario ? pfdrive::app::scenarioStem(*ro.scenario) : r.metrics.scenario;
  report.planner = r.metrics.planner;
  report.seed = std::to_string(r.metrics.seed);
  report.wall_s = wall_s;
  report.exit_code = r.exit_code;
  report.run_dir = r.out_dir.string();
  nlohmann::ordered_json metrics;
  try {
    std::ifstream in(r.out_dir / "metrics.json");
    if (in) metrics = nlohmann::ordered_json::parse(in);
  } catch (const nlohmann::json::exception&) {
    metrics = nlohmann::ordered_json();
  }
  pfdrive::app::fillFromMetrics(report, metrics);
  if (r.exit_code != pfdrive::app::kExitOk && r.exit_code != pfdrive::app::kExitExpectationMissed) {
    report.log_tail = "the run stopped: " + r.metrics.status + "\n";
    const std::string log = pfdrive::eval::fileTail(r.out_dir / "sumo.log", 40);
    if (!log.empty()) report.log_tail += "last lines of " + (r.out_dir / "sumo.log").string() + ":\n" + log;
  }
  pfdrive::eval::writeJunit(file, {"pfdrive run", {pfdrive::eval::junitCase(report)}, {}});
}

// `run --junit` for a run that could not start (bad input, SUMO refused): one error case with the message.
void writeRunErrorJunit(const std::filesystem::path& file, const pfdrive::app::RunOptions& ro, int exit_code,
                        const std::string& message, double wall_s) {
  pfdrive::eval::RunReport report;
  report.scenario = pfdrive::app::scenarioStem(ro.scenario.value_or(pfdrive::app::embeddedDefault().scenario_name));
  report.planner = ro.planner.value_or("default");
  report.seed = ro.seed ? std::to_string(*ro.seed) : std::string("default");
  report.wall_s = wall_s;
  report.exit_code = exit_code;
  report.log_tail = message + "\n";
  pfdrive::eval::writeJunit(file, {"pfdrive run", {pfdrive::eval::junitCase(report)}, {}});
}

// Runs one subcommand; pfdrive's errors become a message and their exit code (2 bad input, 3 the
// simulator or anything else failed).
template <typename F>
int withExitCodes(F&& subcommand) {
  try {
    return subcommand();
  } catch (const pfdrive::InputError& e) {
    std::fprintf(stderr, "pfdrive: error: %s\n", e.what());
    return pfdrive::app::kExitBadInput;
  } catch (const pfdrive::SimulatorError& e) {
    std::fprintf(stderr, "pfdrive: simulator error: %s\n", e.what());
    return pfdrive::app::kExitSimulatorFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pfdrive: internal error: %s\n", e.what());
    return pfdrive::app::kExitSimulatorFailure;
  }
}

// `pfdrive run`'s command line, bound to these.
struct RunArgs {
  CLI::App* command = nullptr;
  pfdrive::app::RunOptions ro;
  bool no_fcd = false;
  std::string scenario, planner, out, controller, budget, screenshot, junit, sumocfg, ego_route, ego_id;
  std::uint64_t seed = 0;
  double duration = 0.0;
  double ego_depart = 0.0;
  double ego_speed = 0.0;
  double budget_calls = 0.0;
  double budget_wall_s = 0.0;
  int threads = 1;
};

void addRunCommand(CLI::App& app, RunArgs& a) {
  CLI::App* run =
      app.add_subcommand("run", "Run one scenario in closed loop with SUMO (headless, or sumo-gui with --gui)");
  a.command = run;
  run->add_option("SCENARIO", a.scenario, "Scenario YAML file (default: the embedded scenarios/traffic_jam.yaml)");
  run->add_option("--sumocfg", a.sumocfg,
                  "Instead of SCENARIO: a SUMO configuration (its net and traffic), with the ego on --ego-route "
                  "or in the place of --ego-id");
  run->add_option("--ego-route", a.ego_route,
                  "With --sumocfg: the ego's route, edges separated by spaces as in SUMO's edges attribute "
                  "(\"E1 E2 E3\"); the ego starts at its beginning, standing, in the rightmost lane there");
  run->add_option("--ego-id", a.ego_id,
                  "With --sumocfg, instead of --ego-route: a vehicle of the config's demand (a flow's are "
                  "\"<flow id>.<n>\"); the ego takes it over where and when SUMO departs it, and drives its route");
  run->add_option("--ego-depart", a.ego_depart,
                  "SUMO's time at which the ego enters [s]; the traffic runs before (default: at once)");
  run->add_option("--ego-speed", a.ego_speed,
                  "The speed the ego is to keep [m/s], within the lanes' speed limits and its top speed "
                  "(default: the planner's v_nom, 14 for pf)");
  run->add_option("--planner", a.planner,
                  "Ego planner/driver: " + pfdrive::describedNames(pfdrive::planner::kPlanners) +
                      " (default: the scenario's ego.driver.name)");
  run->add_option("--seed", a.seed, "Random seed for SUMO and the planner (default: the scenario's seed)");
  run->add_option("--out", a.out,
                  "Run directory for metrics.json, trace.csv, fcd.xml, sumo.log "
                  "(default: runs/<scenario>-<planner>-seed<N>)");
  run->add_option("--duration", a.duration, "Simulated seconds (default: the scenario's duration_s)");
  run->add_option("--controller", a.controller,
                  "What tracks a planner's plan: " + pfdrive::describedNames(pfdrive::control::kControllers, " or ") +
                      " (default: the scenario's ego.driver.controller, nmpc)");
  run->add_option("--budget", a.budget,
                  "Planner budget: " + pfdrive::describedNames(pfdrive::planner::kBudgetModes, " or ") +
                      " (default: the scenario's ego.driver.pf.budget.mode)");
  run->add_option("--budget-calls", a.budget_calls,
                  "Deterministic budget: Algorithm-2 calls (OMPL: calls x the planner's iterations per call) per "
                  "cycle (default: the scenario's ego.driver.pf.budget.calls)");
  run->add_option("--budget-wall-s", a.budget_wall_s,
                  "Real-time budget: delta-t, the computation time per cycle [s] (default: the scenario's "
                  "ego.driver.pf.budget.wall_s)");
  run->add_option("--threads", a.threads,
                  "Threads of the PF planner's waves of Algorithm-2 calls (default: 1 with a deterministic budget, "
                  "whose bytes are the same on any number; every core in real time)");
  run->add_flag("--particles", a.ro.particles,
                "Also write particles.csv: each cycle's particles of the PF call behind the chosen plan (large)");
  run->add_flag("--quiet,-q", a.ro.quiet, "Print no summary");
  run->add_flag("--no-fcd", a.no_fcd, "Do not have SUMO write fcd.xml (every vehicle, every step)");
  run->add_flag("--gui", a.ro.gui,
                "Run in sumo-gui (needs an X display, e.g. xvfb-run) and draw each cycle's plan and particles");
  run->add_option("--gui-delay", a.ro.gui_delay_ms,
                  "With --gui: sumo-gui's delay in ms per simulated second "
                  "(default 0: as fast as it draws; 1000: about real time)");
  run->add_option("--screenshot", a.screenshot, "With --gui: write a PNG of sumo-gui's view at the end of the run");
  run->add_option("--junit", a.junit,
                  "Also write JUnit XML for CI: the run as one test case (a failure when it "
                  "missed its expectations, an error when it could not run)");
  run->footer(
      "Exit codes: 0 ran and met its expectations; 1 ran and missed one; 2 bad input; 3 the simulator "
      "failed (what was measured until then is written).");
}

int runCommand(RunArgs& a) {
  pfdrive::app::RunOptions& ro = a.ro;
  ro.fcd = !a.no_fcd;
  if (!a.scenario.empty()) ro.scenario = a.scenario;
  if (!a.sumocfg.empty()) ro.sumocfg = a.sumocfg;
  if (a.command->count("--ego-route") > 0) {
    std::istringstream edges(a.ego_route);
    ro.ego_route.emplace();
    for (std::string e; edges >> e;) ro.ego_route->push_back(e);
  }
  if (a.command->count("--ego-id") > 0) ro.ego_id = a.ego_id;
  if (a.command->count("--ego-depart") > 0) ro.ego_depart_s = a.ego_depart;
  if (a.command->count("--ego-speed") > 0) ro.ego_speed_mps = a.ego_speed;
  if (!a.planner.empty()) ro.planner = a.planner;
  if (a.command->count("--seed") > 0) ro.seed = a.seed;
  if (a.command->count("--duration") > 0) ro.duration_s = a.duration;
  if (!a.out.empty()) ro.out_dir = a.out;
  if (!a.budget.empty()) ro.budget = a.budget;
  if (a.command->count("--budget-calls") > 0) ro.budget_calls = a.budget_calls;
  if (a.command->count("--budget-wall-s") > 0) ro.budget_wall_s = a.budget_wall_s;
  if (a.command->count("--threads") > 0) ro.threads = a.threads;
  if (!a.controller.empty()) ro.controller = a.controller;
  if (!a.screenshot.empty()) ro.screenshot = std::filesystem::absolute(a.screenshot);
  const auto start = std::chrono::steady_clock::now();
  const auto wall_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  pfdrive::app::RunResult r;
  try {
    r = pfdrive::app::runScenario(ro);
  } catch (const std::exception& e) {
    // Still a test case for CI; then the error's own message and exit code.
    if (!a.junit.empty()) {
      const bool bad_input = dynamic_cast<const pfdrive::InputError*>(&e) != nullptr;
      try {
        writeRunErrorJunit(a.junit, ro, bad_input ? pfdrive::app::kExitBadInput : pfdrive::app::kExitSimulatorFailure,
                           e.what(), wall_s());
      } catch (const std::exception& junit_error) {
        std::fprintf(stderr, "pfdrive: error: %s\n", junit_error.what());
      }
    }
    throw;
  }
  if (!ro.quiet) printSummary(r);
  if (!a.junit.empty()) writeRunJunit(a.junit, ro, r, wall_s());
  return r.exit_code;
}

// `pfdrive bench`'s command line, bound to these.
struct BenchArgs {
  CLI::App* command = nullptr;
  pfdrive::app::BenchOptions bo;
  bool no_fcd = false;
  std::vector<std::string> scenarios, merge_dirs;
  std::string planners = "pf,lanekeep", seeds = "1", shard, budget, budgets, controller, runner, junit;
  std::string out = "bench";
  double duration = 0.0;
  double min_score = 0.0;
};

void addBenchCommand(CLI::App& app, BenchArgs& a) {
  CLI::App* bench = app.add_subcommand("bench",
                                       "Run scenarios x planners x seeds, one process per run, and "
                                       "summarise (results.csv, summary.md)");
  a.command = bench;
  bench->add_option("SCENARIOS", a.scenarios, "Scenario YAML files");
  bench->add_option("--planners", a.planners,
                    "Comma-separated planners, of " + pfdrive::planner::joinedNames(pfdrive::planner::kPlanners) +
                        " (default: pf,lanekeep)");
  bench->add_option("--seeds", a.seeds, "Seeds: a list and ranges, e.g. 1-20 or 1,3,5-7 (default: 1)");
  bench->add_option("--jobs,-j", a.bo.jobs, "Runs at a time (default: the number of cores)")
      ->check(CLI::Range(1, kMaxJobs));
  bench->add_option("--out", a.out, "Bench directory (default: bench); finished runs in it are not redone");
  bench->add_option("--duration", a.duration, "Simulated seconds of every run (default: each scenario's)");
  bench->add_option("--budget", a.budget,
                    pfdrive::planner::joinedNames(pfdrive::planner::kBudgetModes, " or ") + ", for every run");
  bench->add_option("--budgets", a.budgets,
                    "The budget sweep: every run once per budget of this comma-separated list, in the unit of its "
                    "budget mode: Algorithm-2 calls per cycle when deterministic (OMPL planners: calls x their "
                    "iterations per call), delta-t [s] in real time; results.csv gets a row per budget and "
                    "`pfdrive plot` the anytime curves");
  bench->add_option("--controller", a.controller,
                    pfdrive::joinedNames(pfdrive::control::kControllers, " or ") + ", for every run");
  bench->add_option("--shard", a.shard, "K/N: run only the K-th of N slices of the sweep (cluster array jobs)");
  bench->add_option("--merge", a.merge_dirs, "Combine these bench directories into --out instead of running");
  bench->add_option("--runner", a.runner,
                    "A wrapper each run is started under, given this pfdrive's path and "
                    "the run's arguments (like nice or valgrind)");
  bench->add_flag("--quiet,-q", a.bo.quiet, "No progress lines");
  bench->add_flag("--no-fcd", a.no_fcd, "Runs without SUMO's fcd.xml");
  bench->add_option("--junit", a.junit,
                    "Also write JUnit XML for CI: one test case per run (classname the "
                    "scenario, name \"<planner> seed <N>\")");
  bench->add_option("--min-score", a.min_score,
                    "Score gate in [0, 1]: exit 1 when a scenario x planner's mean "
                    "score (metrics.json score) is below it, or it has none");
  bench->footer(
      "Exit codes: 0 every run met its expectations (and the --min-score gate passed); 1 a run missed "
      "its expectations, or the gate failed; 2 bad input; 3 a run crashed, was killed or could not run "
      "(its stderr is in runs/<id>/stderr.txt). The same for --merge, over the merged runs.");
}

int benchCommand(BenchArgs& a) {
  pfdrive::app::BenchOptions& bo = a.bo;
  bo.fcd = !a.no_fcd;
  bo.out_dir = a.out;
  if (!a.junit.empty()) bo.junit = a.junit;
  if (a.command->count("--min-score") > 0) {
    if (!(std::isfinite(a.min_score) && a.min_score >= 0.0 && a.min_score <= 1.0)) {
      throw pfdrive::InputError("--min-score: must be a number in [0, 1]");
    }
    bo.min_score = a.min_score;
  }
  if (!a.merge_dirs.empty()) {
    std::vector<std::filesystem::path> dirs(a.merge_dirs.begin(), a.merge_dirs.end());
    return pfdrive::app::mergeBench(dirs, bo);
  }
  if (a.scenarios.empty()) throw pfdrive::InputError("bench: name at least one scenario file");
  if (!a.budget.empty()) {
    pfdrive::app::budgetOption(a.budget);  // a mode of the table, before any run starts
    bo.budget = a.budget;
  }
  if (a.command->count("--budgets") > 0) bo.budgets = pfdrive::app::parseBudgets(a.budgets);
  for (const auto& sc : a.scenarios) {
    if (!std::filesystem::is_regular_file(sc)) throw pfdrive::InputError(sc + ": cannot open file");
    // A broken scenario is bad input (2) before any run starts; so is a budget it cannot take.
    pfdrive::scenario::Scenario s = pfdrive::scenario::loadScenario(sc);
    if (bo.budget) s.ego.driver.pf.budget.kind = pfdrive::app::budgetOption(*bo.budget);
    const bool calls = s.ego.driver.pf.budget.kind == pfdrive::planner::Budget::Kind::kDeterministic;
    for (double b : bo.budgets) {
      const std::string option = "--budgets (" + sc + ", " + (calls ? "calls per cycle" : "delta-t") + ")";
      if (calls) {
        pfdrive::scenario::overrideBudgetCalls(s, b, option);
      } else {
        pfdrive::scenario::overrideBudgetWall(s, b, option);
      }
    }
    bo.budget_counts_calls.push_back(calls);
    bo.scenarios.push_back(std::filesystem::absolute(sc));
  }
  bo.planners = parsePlanners(a.planners);
  bo.seeds = pfdrive::app::parseSeeds(a.seeds);
  if (!a.shard.empty()) std::tie(bo.shard_index, bo.shard_count) = pfdrive::app::parseShard(a.shard);
  if (a.command->count("--duration") > 0) {
    if (!(std::isfinite(a.duration) && a.duration > 0.0)) {
      throw pfdrive::InputError("--duration: must be a finite number > 0");
    }
    bo.duration_s = a.duration;
  }
  if (!a.controller.empty()) bo.controller = a.controller;
  bo.self = std::filesystem::read_symlink("/proc/self/exe");
  bo.runner = a.runner;
  return pfdrive::app::runBench(bo);
}

// `pfdrive sweep`'s command line, bound to these.
struct SweepArgs {
  CLI::App* command = nullptr;
  pfdrive::app::SweepOptions so;
  std::string planners = "pf", shard, controller, out = "sweep", junit;
};

void addSweepCommand(CLI::App& app, SweepArgs& a) {
  CLI::App* sweep = app.add_subcommand("sweep",
                                       "The safety sweep: randomized episodes on the circuit from a seed "
                                       "(OV count, start gaps, speeds, stops, cut-ins), every planner on "
                                       "each; per-planner collisions (ego at fault or not), departures, "
                                       "fallbacks, TTC (sweep.md, sweep.csv)");
  a.command = sweep;
  sweep->add_option("--episodes,-n", a.so.episodes, "Number of episodes (default: 20)");
  sweep->add_option("--seed", a.so.seed, "Seed of the episode generator (default: 1)");
  sweep->add_option(
      "--planners", a.planners,
      "Comma-separated planners, of " + pfdrive::planner::joinedNames(pfdrive::planner::kPlanners) + " (default: pf)");
  sweep->add_option("--duration", a.so.duration_s, "Simulated seconds of every episode (default: 60)");
  sweep->add_option("--jobs,-j", a.so.bench.jobs, "Runs at a time (default: the number of cores)")
      ->check(CLI::Range(1, kMaxJobs));
  sweep->add_option("--controller", a.controller,
                    pfdrive::joinedNames(pfdrive::control::kControllers, " or ") + ", for every run");
  sweep->add_option("--shard", a.shard, "K/N: run only the K-th of N slices (cluster array jobs)");
  sweep->add_option("--out", a.out, "Sweep directory (default: sweep); finished runs in it are not redone");
  sweep->add_flag("--generate-only", a.so.generate_only, "Write the episodes, run nothing");
  sweep->add_flag("--quiet,-q", a.so.bench.quiet, "No progress lines");
  sweep->add_flag("--fcd", a.so.bench.fcd,
                  "Keep SUMO's fcd.xml of every run (default: none; an episode's YAML reruns it bit for bit)");
  sweep->add_option("--junit", a.junit,
                    "Also write JUnit XML for CI: one test case per episode and planner "
                    "(classname the episode, name \"<planner> seed <S>\")");
  sweep->footer(
      "Exit codes: 0 every run met its expectations; 1 a run missed them; 2 bad input; 3 a run "
      "crashed, was killed or could not run (its stderr is in runs/<id>/stderr.txt). With "
      "--generate-only 0 once the episodes are written.");
}

int sweepCommand(SweepArgs& a) {
  pfdrive::app::BenchOptions& bo = a.so.bench;
  bo.planners = parsePlanners(a.planners);
  bo.out_dir = a.out;
  if (!a.shard.empty()) std::tie(bo.shard_index, bo.shard_count) = pfdrive::app::parseShard(a.shard);
  if (!a.controller.empty()) bo.controller = a.controller;
  bo.self = std::filesystem::read_symlink("/proc/self/exe");
  if (!a.junit.empty()) bo.junit = a.junit;
  return pfdrive::app::runSweep(a.so);
}

void addPlotCommand(CLI::App& app) {
  CLI::App* plot = app.add_subcommand("plot",
                                      "Draw a run directory (snapshots like the paper's Figs. 3 and 4, "
                                      "steering and speed profiles like Fig. 5, a speed/gap/TTC timeline) "
                                      "or a bench directory (per-planner summary) as PNGs");
  plot->footer("Usage: pfdrive plot DIR [--out OUTDIR] [--times T1,T2,...] [--net FILE]");
}

// `pfdrive plot ...`: the figures are drawn by matplotlib; the arguments go to the script, with Debian's
// Python. Returns only when the script cannot be started.
int plotCommand(int argc, char** argv) {
  const std::string script = std::string(PFDRIVE_SOURCE_ROOT) + "/scripts/pfdrive_plot.py";
  const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  std::vector<std::string> args = {python, script};
  for (int i = 2; i < argc; ++i) args.emplace_back(argv[i]);
  std::vector<char*> argv_exec;
  for (auto& a : args) argv_exec.push_back(a.data());
  argv_exec.push_back(nullptr);
  execvp(argv_exec[0], argv_exec.data());
  std::fprintf(stderr, "pfdrive: error: cannot run %s %s\n", python.c_str(), script.c_str());
  return pfdrive::app::kExitBadInput;
}

// The command line: main's, and a bench's or sweep's runs' in the processes it forks (BenchOptions::in_process).
int pfdriveMain(int argc, char** argv) {
  CLI::App app{"pfdrive: particle-filter motion planning in closed loop with SUMO"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pfdrive " PFDRIVE_VERSION);
  RunArgs run;
  addRunCommand(app, run);
  BenchArgs bench;
  bench.bo.jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  bench.bo.in_process = &pfdriveMain;
  addBenchCommand(app, bench);
  SweepArgs sweep;
  sweep.so.bench.jobs = bench.bo.jobs;
  sweep.so.bench.in_process = &pfdriveMain;
  addSweepCommand(app, sweep);
  addPlotCommand(app);
  if (argc >= 2 && std::string(argv[1]) == "plot") return plotCommand(argc, argv);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : pfdrive::app::kExitBadInput;
  }

  spdlog::set_pattern("pfdrive: %l: %v");
  if (const std::string problem = pfdrive::planner::lanes::simdEnvironmentProblem(); !problem.empty()) {
    spdlog::error("{}", problem);
    return pfdrive::app::kExitBadInput;
  }
  if (bench.command->parsed()) return withExitCodes([&] { return benchCommand(bench); });
  if (sweep.command->parsed()) return withExitCodes([&] { return sweepCommand(sweep); });
  return withExitCodes([&] { return runCommand(run); });
}

}  // namespace

int main(int argc, char** argv) { return pfdriveMain(argc, argv); }
