// pfdrive: the command line.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "app/bench.hpp"
#include "app/embedded.hpp"
#include "app/sweep.hpp"
#include "app/runner.hpp"
#include "common/errors.hpp"
#include "eval/junit.hpp"
#include "scenario/loader.hpp"

namespace {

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

// "pf,rrt" -> planners, each one pfdrive knows. Throws InputError naming --planners.
std::vector<std::string> parsePlanners(const std::string& text) {
  std::vector<std::string> planners;
  std::stringstream ps(text);
  const auto& known = pfdrive::app::availablePlanners();
  for (std::string p; std::getline(ps, p, ',');) {
    if (std::find(known.begin(), known.end(), p) == known.end()) {
      throw pfdrive::InputError("--planners: unknown planner \"" + p + "\"");
    }
    planners.push_back(p);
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"pfdrive: particle-filter motion planning in closed loop with SUMO"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "pfdrive 0.1.0");

  pfdrive::app::RunOptions ro;
  std::string scenario, planner, out;
  std::uint64_t seed = 0;
  double duration = 0.0;
  CLI::App* run =
      app.add_subcommand("run", "Run one scenario in closed loop with SUMO (headless, or sumo-gui with --gui)");
  run->add_option("SCENARIO", scenario,
                  "Scenario YAML file (default: the embedded scenarios/traffic_jam.yaml)");
  std::string planners;
  for (const auto& p : pfdrive::app::availablePlanners()) planners += (planners.empty() ? "" : ", ") + p;
  run->add_option("--planner", planner, "Ego planner/driver: " + planners + " (default: the scenario's ego.driver.name)");
  run->add_option("--seed", seed, "Random seed for SUMO and the planner (default: the scenario's seed)");
  run->add_option("--out", out, "Run directory for metrics.json, trace.csv, fcd.xml, sumo.log "
                                "(default: runs/<scenario>-<planner>-seed<N>)");
  run->add_option("--duration", duration, "Simulated seconds (default: the scenario's duration_s)");
  std::string controller;
  run->add_option("--controller", controller,
                  "What tracks a planner's plan: nmpc (Ipopt, every step) or feedforward (the plan's own "
                  "inputs) (default: the scenario's ego.driver.controller, nmpc)");
  std::string budget;
  run->add_option("--budget", budget,
                  "Planner budget: deterministic (a fixed number of calls per cycle; repeatable) or realtime "
                  "(wall-clock delta-t per cycle) (default: the scenario's ego.driver.pf.budget.mode)");
  run->add_flag("--particles", ro.particles,
                "Also write particles.csv: each cycle's particles of the PF call behind the chosen plan (large)");
  run->add_flag("--quiet,-q", ro.quiet, "Print no summary");
  run->add_flag("--gui", ro.gui,
                "Run in sumo-gui (needs an X display, e.g. xvfb-run) and draw each cycle's plan and particles");
  run->add_option("--gui-delay", ro.gui_delay_ms, "With --gui: sumo-gui's delay in ms per simulated second (default "
                                                  "0: as fast as it draws; 1000: about real time)");
  std::string screenshot;
  run->add_option("--screenshot", screenshot, "With --gui: write a PNG of sumo-gui's view at the end of the run");
  std::string run_junit;
  run->add_option("--junit", run_junit, "Also write JUnit XML for CI: the run as one test case (a failure when it "
                                        "missed its expectations, an error when it could not run)");
  run->footer("Exit codes: 0 ran and met its expectations; 1 ran and missed one; 2 bad input; 3 the simulator "
              "failed (what was measured until then is written).");

  pfdrive::app::BenchOptions bo;
  std::vector<std::string> bench_scenarios, merge_dirs;
  std::string bench_planners = "pf,lanekeep", bench_seeds = "1", shard, bench_budget;
  double bench_duration = 0.0;
  bo.jobs = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  std::string bench_out = "bench";
  CLI::App* bench = app.add_subcommand("bench", "Run scenarios x planners x seeds, one process per run, and "
                                                "summarise (results.csv, summary.md)");
  bench->add_option("SCENARIOS", bench_scenarios, "Scenario YAML files");
  bench->add_option("--planners", bench_planners, "Comma-separated planners (default: pf,lanekeep)");
  bench->add_option("--seeds", bench_seeds, "Seeds: a list and ranges, e.g. 1-20 or 1,3,5-7 (default: 1)");
  bench->add_option("--jobs,-j", bo.jobs, "Runs at a time (default: the number of cores)");
  bench->add_option("--out", bench_out, "Bench directory (default: bench); finished runs in it are not redone");
  bench->add_option("--duration", bench_duration, "Simulated seconds of every run (default: each scenario's)");
  bench->add_option("--budget", bench_budget, "deterministic or realtime, for every run");
  std::string bench_controller;
  bench->add_option("--controller", bench_controller, "nmpc or feedforward, for every run");
  bench->add_option("--shard", shard, "K/N: run only the K-th of N slices of the sweep (cluster array jobs)");
  bench->add_option("--merge", merge_dirs, "Combine these bench directories into --out instead of running");
  std::string runner;
  bench->add_option("--runner", runner, "A wrapper each run is started under, given this pfdrive's path and "
                                        "the run's arguments (like nice or valgrind)");
  bench->add_flag("--quiet,-q", bo.quiet, "No progress lines");
  std::string bench_junit;
  bench->add_option("--junit", bench_junit, "Also write JUnit XML for CI: one test case per run (classname the "
                                            "scenario, name \"<planner> seed <N>\")");
  double min_score = 0.0;
  bench->add_option("--min-score", min_score, "Score gate in [0, 1]: exit 1 when a scenario x planner's mean "
                                              "score (metrics.json score) is below it, or it has none");
  bench->footer("Exit codes: 0 every run met its expectations (and the --min-score gate passed); 1 a run missed "
                "its expectations, or the gate failed; 2 bad input; 3 a run crashed, was killed or could not run "
                "(its stderr is in runs/<id>/stderr.txt). The same for --merge, over the merged runs.");

  pfdrive::app::SweepOptions so;
  std::string sweep_planners = "pf", sweep_shard, sweep_controller, sweep_out = "sweep";
  so.jobs = bo.jobs;
  CLI::App* sweep = app.add_subcommand("sweep", "The safety sweep: randomized episodes on the circuit from a seed "
                                                "(OV count, start gaps, speeds, stops, cut-ins), every planner on "
                                                "each; per-planner collisions (ego at fault or not), departures, "
                                                "fallbacks, TTC (sweep.md, sweep.csv)");
  sweep->add_option("--episodes,-n", so.episodes, "Number of episodes (default: 20)");
  sweep->add_option("--seed", so.seed, "Seed of the episode generator (default: 1)");
  sweep->add_option("--planners", sweep_planners, "Comma-separated planners (default: pf)");
  sweep->add_option("--duration", so.duration_s, "Simulated seconds of every episode (default: 60)");
  sweep->add_option("--jobs,-j", so.jobs, "Runs at a time (default: the number of cores)");
  sweep->add_option("--controller", sweep_controller, "nmpc or feedforward, for every run");
  sweep->add_option("--shard", sweep_shard, "K/N: run only the K-th of N slices (cluster array jobs)");
  sweep->add_option("--out", sweep_out, "Sweep directory (default: sweep); finished runs in it are not redone");
  sweep->add_flag("--generate-only", so.generate_only, "Write the episodes, run nothing");
  sweep->add_flag("--quiet,-q", so.quiet, "No progress lines");
  std::string sweep_junit;
  sweep->add_option("--junit", sweep_junit, "Also write JUnit XML for CI: one test case per episode and planner "
                                            "(classname the episode, name \"<planner> seed <S>\")");
  sweep->footer("Exit codes: 0 every run met its expectations; 1 a run missed them; 2 bad input; 3 a run "
                "crashed, was killed or could not run (its stderr is in runs/<id>/stderr.txt). With "
                "--generate-only 0 once the episodes are written.");

  CLI::App* plot = app.add_subcommand("plot", "Draw a run directory (snapshots like the paper's Figs. 3 and 4, "
                                              "steering and speed profiles like Fig. 5, a speed/gap/TTC timeline) "
                                              "or a bench directory (per-planner summary) as PNGs");
  plot->footer("Usage: pfdrive plot DIR [--out OUTDIR] [--times T1,T2,...] [--net FILE]");
  if (argc >= 2 && std::string(argv[1]) == "plot") {
    // The figures are drawn by matplotlib: hand the arguments over to the script, with Debian's Python.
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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : pfdrive::app::kExitBadInput;
  }

  spdlog::set_pattern("pfdrive: %l: %v");
  if (bench->parsed()) {
    return withExitCodes([&] {
      bo.out_dir = bench_out;
      if (!bench_junit.empty()) bo.junit = bench_junit;
      if (bench->count("--min-score") > 0) {
        if (!(std::isfinite(min_score) && min_score >= 0.0 && min_score <= 1.0)) {
          throw pfdrive::InputError("--min-score: must be a number in [0, 1]");
        }
        bo.min_score = min_score;
      }
      if (!merge_dirs.empty()) {
        std::vector<std::filesystem::path> dirs(merge_dirs.begin(), merge_dirs.end());
        return pfdrive::app::mergeBench(dirs, bo);
      }
      if (bench_scenarios.empty()) throw pfdrive::InputError("bench: name at least one scenario file");
      for (const auto& sc : bench_scenarios) {
        if (!std::filesystem::is_regular_file(sc)) throw pfdrive::InputError(sc + ": cannot open file");
        pfdrive::scenario::loadScenario(sc);  // a broken scenario is bad input (2) before any run starts
        bo.scenarios.push_back(std::filesystem::absolute(sc));
      }
      bo.planners = parsePlanners(bench_planners);
      bo.seeds = pfdrive::app::parseSeeds(bench_seeds);
      if (!shard.empty()) std::tie(bo.shard_index, bo.shard_count) = pfdrive::app::parseShard(shard);
      if (bench->count("--duration") > 0) {
        if (!(std::isfinite(bench_duration) && bench_duration > 0.0)) {
          throw pfdrive::InputError("--duration: must be a finite number > 0");
        }
        bo.duration_s = bench_duration;
      }
      if (!bench_budget.empty()) bo.budget = bench_budget;
      if (!bench_controller.empty()) bo.controller = bench_controller;
      bo.self = std::filesystem::read_symlink("/proc/self/exe");
      bo.runner = runner;
      return pfdrive::app::runBench(bo);
    });
  }
  if (sweep->parsed()) {
    return withExitCodes([&] {
      so.planners = parsePlanners(sweep_planners);
      so.out_dir = sweep_out;
      if (!sweep_shard.empty()) std::tie(so.shard_index, so.shard_count) = pfdrive::app::parseShard(sweep_shard);
      if (!sweep_controller.empty()) so.controller = sweep_controller;
      so.self = std::filesystem::read_symlink("/proc/self/exe");
      if (!sweep_junit.empty()) so.junit = sweep_junit;
      return pfdrive::app::runSweep(so);
    });
  }
  return withExitCodes([&] {
    if (!scenario.empty()) ro.scenario = scenario;
    if (!planner.empty()) ro.planner = planner;
    if (run->count("--seed") > 0) ro.seed = seed;
    if (run->count("--duration") > 0) ro.duration_s = duration;
    if (!out.empty()) ro.out_dir = out;
    if (!budget.empty()) ro.budget = budget;
    if (!controller.empty()) ro.controller = controller;
    if (!screenshot.empty()) ro.screenshot = std::filesystem::absolute(screenshot);
    const auto start = std::chrono::steady_clock::now();
    const auto wall_s = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    pfdrive::app::RunResult r;
    try {
      r = pfdrive::app::runScenario(ro);
    } catch (const std::exception& e) {
      // Still a test case for CI; then the error's own message and exit code.
      if (!run_junit.empty()) {
        const bool bad_input = dynamic_cast<const pfdrive::InputError*>(&e) != nullptr;
        try {
          writeRunErrorJunit(run_junit, ro,
                             bad_input ? pfdrive::app::kExitBadInput : pfdrive::app::kExitSimulatorFailure, e.what(),
                             wall_s());
        } catch (const std::exception& junit_error) {
          std::fprintf(stderr, "pfdrive: error: %s\n", junit_error.what());
        }
      }
      throw;
    }
    if (!ro.quiet) printSummary(r);
    if (!run_junit.empty()) writeRunJunit(run_junit, ro, r, wall_s());
    return r.exit_code;
  });
}
