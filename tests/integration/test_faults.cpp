// Faults injected mid-run (the scenario's `faults:` list and OV events remove/teleport): the run either
// carries on and says so in metrics.json, or stops with exit code 3 — and trace.csv and metrics.json
// always hold what was measured up to the fault.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

#include <unistd.h>

#include "run_helpers.hpp"

namespace pfdrive::test {
namespace {

std::string faultScenario(const std::string& name) { return (kTestData / "faults" / (name + ".yaml")).string(); }

bool hasIncident(const nlohmann::json& m, const std::string& what) {
  for (const auto& i : m["incidents"]) {
    if (i["what"].get<std::string>().find(what) != std::string::npos) return true;
  }
  return false;
}

// Every step up to the fault is in trace.csv: 40 rows per simulated second from t = 0.
void expectTraceUpTo(const RunOutput& r, double t_s) {
  const Trace t = readTrace(r);
  ASSERT_GE(t.rows, static_cast<std::size_t>(t_s / 0.025));
  EXPECT_NEAR(t["t_s"][t.rows - 1], t_s, 0.05);
}

TEST(Faults, EgoRemovedFromSumoStopsWithExitThreeAndKeepsTheOutputs) {
  const RunOutput r = runPfdrive("run " + faultScenario("remove_ego"), "fault_remove_ego");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("SUMO no longer has the ego"), std::string::npos) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"].get<std::string>().rfind("simulator_error: SUMO no longer has the ego", 0), 0u);
  EXPECT_FALSE(m["expectations_met"].get<bool>());
  EXPECT_NEAR(m["sim_time_s"].get<double>(), 3.0, 0.05);
  EXPECT_TRUE(hasIncident(m, "fault: remove_ego"));
  expectTraceUpTo(r, 3.0);
}

TEST(Faults, SumoErrorStopsWithExitThreeAndKeepsTheOutputs) {
  const RunOutput r = runPfdrive("run " + faultScenario("sumo_error"), "fault_sumo_error");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("SUMO: injected fault"), std::string::npos) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"].get<std::string>().rfind("simulator_error: SUMO", 0), 0u);
  EXPECT_NEAR(m["sim_time_s"].get<double>(), 3.0, 0.05);
  expectTraceUpTo(r, 3.0);
  EXPECT_TRUE(std::filesystem::exists(r.out_dir / "plans.csv"));
}

TEST(Faults, SilentPlannerIsCoveredByTheFallbackAndCounted) {
  // No trajectory for 8 s (about 13 cycles of 0.6 s): the follower brakes in lane or keeps the committed
  // plan, and the run goes on safely.
  const RunOutput r = runPfdrive("run " + faultScenario("planner_silent"), "fault_planner_silent");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["status"], "ok");
  EXPECT_GE(m["planner_failures"].get<int>(), 12);
  EXPECT_LE(m["planner_failures"].get<int>(), 15);
  EXPECT_GE(m["fallbacks"].get<int>(), m["planner_failures"].get<int>());
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  EXPECT_TRUE(hasIncident(m, "fault: planner_silent"));
  expectTraceUpTo(r, 20.0);
}

TEST(Faults, FailingNmpcFallsBackEveryPeriodAndIsCounted) {
  // 3 s of failed solves at 25 ms: 120 fallbacks; the shifted previous solution keeps the ego on the plan.
  const RunOutput r = runPfdrive("run " + faultScenario("nmpc_fail"), "fault_nmpc_fail");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_EQ(m["nmpc_failures"].get<int>(), 120);
  EXPECT_EQ(m["collisions"], 0);
  EXPECT_EQ(m["road_departures"], 0);
  const Trace t = readTrace(r);
  for (std::size_t i = 0; i < t.rows; ++i) {
    ASSERT_TRUE(std::isfinite(t["delta_rad"][i]) && std::isfinite(t["v_mps"][i])) << "row " << i;
  }
}

TEST(Faults, SlowNmpcChangesNothingDeterministicAndFallsBackInRealTime) {
  // 1 s (t = 3-4 s) of NMPC solves that burn 20 ms of CPU per Ipopt iteration, twice the 10 ms cap.
  // Deterministic: a solve is bounded by its iterations alone, so the run is the one without the fault.
  const std::string scenario = faultScenario("nmpc_slow");
  const RunOutput slow = runPfdrive("run " + scenario, "fault_nmpc_slow");
  // The same scenario without its faults (and with the net's path made absolute).
  std::string yaml = slurp(scenario);
  yaml = yaml.substr(0, yaml.find("faults:"));
  const std::string net = "../../../sumo_nets/circuit2.net.xml";
  yaml.replace(yaml.find(net), net.size(), (kSourceRoot / "sumo_nets/circuit2.net.xml").string());
  const std::filesystem::path plain_yaml = freshDir("fault_nmpc_slow_scenario") / "nmpc_slow_plain.yaml";
  std::ofstream(plain_yaml) << yaml;
  const RunOutput plain = runPfdrive("run " + plain_yaml.string(), "fault_nmpc_slow_plain");
  ASSERT_EQ(slow.exit_code, 0) << slow.output;
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  EXPECT_TRUE(hasIncident(readMetrics(slow), "fault: nmpc_slow"));
  EXPECT_EQ(readMetrics(slow)["nmpc_failures"].get<int>(), 0);
  for (const char* f : {"trace.csv", "plans.csv"}) EXPECT_EQ(slurp(slow.out_dir / f), slurp(plain.out_dir / f)) << f;
  // Real time: the solves that run inside the window (one every 50 ms would be 20) all run out of CPU.
  const RunOutput rt = runPfdrive("run " + scenario + " --budget realtime", "fault_nmpc_slow_rt");
  ASSERT_TRUE(rt.exit_code == 0 || rt.exit_code == 1) << rt.output;
  EXPECT_GE(readMetrics(rt)["nmpc_failures"].get<int>(), 20);
}

TEST(Faults, OvTeleportedAndRemovedTheRunGoesOnAndSaysSo) {
  const RunOutput r = runPfdrive("run " + faultScenario("ov_removed_teleported"), "fault_ov_events");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  EXPECT_TRUE(hasIncident(m, "ov_a teleported"));
  EXPECT_TRUE(hasIncident(m, "ov_b removed"));
  EXPECT_EQ(m["collisions"], 0);
  // ov_b is gone after t = 6 s: the nearest OV from then on is ov_a.
  std::ifstream in(r.out_dir / "trace.csv");
  std::string header, line;
  std::getline(in, header);
  int rows_after = 0;
  while (std::getline(in, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    if (t > 6.1) {
      ++rows_after;
      EXPECT_EQ(line.find("ov_b"), std::string::npos) << line;
    }
  }
  EXPECT_GT(rows_after, 500);
}

TEST(Faults, UnavoidableCutInIsNotTheEgosFault) {
  // ov_cut appears in the ego's lane 2.2 m (bumper to bumper) ahead of it at 13 m/s of closing speed
  // (TTC 0.18 s): braking at the limit from the next step cannot avoid the contact; the log says whose
  // fault it was.
  const RunOutput r = runPfdrive("run " + faultScenario("unavoidable_cut_in"), "fault_cut_in");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto m = readMetrics(r);
  ASSERT_EQ(m["collisions"], 1);
  EXPECT_EQ(m["collisions_ego_at_fault"], 0);
  const std::string what = m["collision_log"][0]["what"];
  EXPECT_NE(what.find("ov_cut: not the ego's fault (cut in at t = 6.0"), std::string::npos) << what;
  // The monitor started cycles early once ov_cut was in the plan's way.
  EXPECT_GE(m["early_cycles"].get<int>(), 1);
}

TEST(Faults, KilledRunLeavesMetricsAndTraceUpToTheLastSnapshot) {
  // SIGKILL leaves no chance to clean up: metrics.json is rewritten every 5 s of simulated time while the
  // run goes, and trace.csv is flushed with it.
  const auto dir = freshDir("fault_killed") / "run";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    const std::string scenario = (kSourceRoot / "scenarios/traffic_jam.yaml").string();
    const std::string out = dir.string();
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execl(PFDRIVE_BINARY, PFDRIVE_BINARY, "run", scenario.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill once the second snapshot (t = 10 s) is out; the whole 480 s run takes far longer.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  double snapshot_t = 0.0;
  while (std::chrono::steady_clock::now() < deadline && snapshot_t < 10.0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::ifstream in(dir / "metrics.json");
    if (!in) continue;
    const auto m = nlohmann::json::parse(in, nullptr, false);
    if (!m.is_discarded()) snapshot_t = m.value("sim_time_s", 0.0);
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_GE(snapshot_t, 10.0) << "no snapshot within 60 s";
  std::ifstream in(dir / "metrics.json");
  const auto m = nlohmann::json::parse(in);
  EXPECT_EQ(m["status"], "running");
  EXPECT_FALSE(m["expectations_met"].get<bool>());
  const double t_snap = m["sim_time_s"].get<double>();
  EXPECT_GE(t_snap, 10.0);
  // trace.csv holds at least every step up to the snapshot.
  RunOutput r;
  r.out_dir = dir;
  EXPECT_GE(readTrace(r).rows, static_cast<std::size_t>(t_snap / 0.025));
}

}  // namespace
}  // namespace pfdrive::test
