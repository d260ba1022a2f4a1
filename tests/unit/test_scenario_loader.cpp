// Specification of the scenario loader (src/scenario/loader.hpp): what a valid file yields, the exact form of
// an error message, the checks against the road, and that every file of tests/data/bad_scenarios/ is
// rejected with an InputError naming the file and the problem its first line announces.
#include "scenario/loader.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "common/errors.hpp"

namespace pfdrive::scenario {
namespace {

namespace fs = std::filesystem;

constexpr double kRadPerDeg = M_PI / 180.0;

// The message of the InputError that `fn` throws; an empty string (and a test failure) if it throws none.
template <typename Fn>
std::string inputErrorOf(Fn&& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return {};
}

constexpr const char* kMinimal = R"(
name: minimal
net: nets/circuit2.net.xml
duration_s: 60
ego: {lane: 0}
)";

// Every key of the schema, none at its default.
constexpr const char* kFull = R"(
name: full
net: /abs/circuit3.net.xml
route: [bottom, east, top, west]
preferred_lane: 2
duration_s: 480
step_s: 0.05
seed: 42
ego:
  lane: 2
  s_m: 10.5
  speed_mps: 12
  vehicle:
    length_m: 5
    width_m: 2
    wheelbase_m: 3
    rear_overhang_m: 1
    max_steer_deg: 20
    max_steer_rate_deg_s: 30
    max_accel_mps2: 3
    max_decel_mps2: 6
    max_speed_mps: 30
  driver:
    name: pf
    lanekeep:
      desired_speed_mps: 14
      time_headway_s: 1.2
      min_gap_m: 3
      comfort_decel_mps2: 1.5
      accel_exponent: 2
      lookahead_min_m: 7
      lookahead_time_s: 0.9
      steer_gain_1_s: 5
    pf:
      preset: paper
      particles: 250
      exec_s: 0.8
      compute_s: 0.2
      step_s: 0.25
      horizon_s: 6
      resample_threshold: 0.7
      budget: {mode: realtime, calls: 20, wall_s: 0.15}
      nominal_speed_mps: 16
      sigma_speed_mps: 2
      sigma_lateral_m: 0.5
      sigma_gap_m: 2.5
      safety_distance_m: 10
      safety_headway_s: 1.5
      sigma_accel_mps2: 1.2
      sigma_steer_rate_deg_s: 6
      lookahead_min_m: 9
      lookahead_time_s: 1.2
      steer_gain_1_s: 3
      speed_gain_1_s: 0.8
      lateral_accel_fraction: 0.5
      cost_sigma_preferred_lane_m: 2.5
      cost_mode_change: 3
      cost_overtake_preference: 0.5
      mode_keep_prob: 0.6
      margins: {road_m: 0.2, obstacle_m: 0.5}
      lane_entry: {enabled: false, ov_decel_mps2: 5, reaction_s: 0.5, commit_s: 1, follower_reaction_s: 0.8,
                   follower_decel_mps2: 3}
      max_tree_nodes: 8000
    prediction: {lateral_time_constant_s: 1.5, growth_mps: 0.2}
ovs:
  - id: ov_inner
    type: {length_m: 6, width_m: 2.2, max_speed_mps: 15, accel_mps2: 2, decel_mps2: 5, min_gap_m: 3,
           sigma: 0.5, sumo_lane_changes: true}
    lane: 1
    s_m: 60
    speed_mps: 8
    events:
      - {t_s: 30, action: set_speed, speed_mps: 12}
      - {t_s: 90, action: stop, decel_mps2: 3}
      - {t_s: 100, action: resume}
      - {t_s: 120, action: change_lane, lane: 0, duration_s: 4}
      - {t_s: 120, action: change_lane, lane: 1}
  - {id: ov.2-b, lane: 0, s_m: 200}
expectations:
  no_collision: true
  no_road_departure: false
  min_distance_m: 1000
  min_gap_m: 1.0
  min_mean_speed_mps: 5
  min_lane_changes: 1
  max_lane_changes: 10
)";

// Field by field, so a failure names the field.
void expectSamePf(const planner::PfParams& a, const planner::PfParams& b) {
  EXPECT_EQ(a.particles, b.particles);
  EXPECT_DOUBLE_EQ(a.exec_s, b.exec_s);
  EXPECT_DOUBLE_EQ(a.compute_s, b.compute_s);
  EXPECT_DOUBLE_EQ(a.step_s, b.step_s);
  EXPECT_DOUBLE_EQ(a.horizon_s, b.horizon_s);
  EXPECT_DOUBLE_EQ(a.resample_threshold, b.resample_threshold);
  EXPECT_EQ(a.budget.kind, b.budget.kind);
  EXPECT_EQ(a.budget.calls, b.budget.calls);
  EXPECT_DOUBLE_EQ(a.budget.wall_s, b.budget.wall_s);
  EXPECT_DOUBLE_EQ(a.nominal_speed_mps, b.nominal_speed_mps);
  EXPECT_DOUBLE_EQ(a.sigma_speed_mps, b.sigma_speed_mps);
  EXPECT_DOUBLE_EQ(a.sigma_lateral_m, b.sigma_lateral_m);
  EXPECT_DOUBLE_EQ(a.sigma_gap_m, b.sigma_gap_m);
  EXPECT_DOUBLE_EQ(a.safety_distance_m, b.safety_distance_m);
  EXPECT_DOUBLE_EQ(a.safety_headway_s, b.safety_headway_s);
  EXPECT_DOUBLE_EQ(a.sigma_accel_mps2, b.sigma_accel_mps2);
  EXPECT_DOUBLE_EQ(a.sigma_steer_rate_rad_s, b.sigma_steer_rate_rad_s);
  EXPECT_DOUBLE_EQ(a.lookahead_min_m, b.lookahead_min_m);
  EXPECT_DOUBLE_EQ(a.lookahead_time_s, b.lookahead_time_s);
  EXPECT_DOUBLE_EQ(a.steer_gain_1_s, b.steer_gain_1_s);
  EXPECT_DOUBLE_EQ(a.speed_gain_1_s, b.speed_gain_1_s);
  EXPECT_DOUBLE_EQ(a.steer_rate_fraction, b.steer_rate_fraction);
  EXPECT_DOUBLE_EQ(a.lateral_accel_fraction, b.lateral_accel_fraction);
  EXPECT_DOUBLE_EQ(a.cost_sigma_preferred_lane_m, b.cost_sigma_preferred_lane_m);
  EXPECT_DOUBLE_EQ(a.cost_mode_change, b.cost_mode_change);
  EXPECT_DOUBLE_EQ(a.cost_overtake_preference, b.cost_overtake_preference);
  EXPECT_DOUBLE_EQ(a.mode_keep_prob, b.mode_keep_prob);
  EXPECT_DOUBLE_EQ(a.margins.road_m, b.margins.road_m);
  EXPECT_DOUBLE_EQ(a.margins.obstacle_m, b.margins.obstacle_m);
  EXPECT_EQ(a.lane_entry.enabled, b.lane_entry.enabled);
  EXPECT_DOUBLE_EQ(a.lane_entry.ov_decel_mps2, b.lane_entry.ov_decel_mps2);
  EXPECT_DOUBLE_EQ(a.lane_entry.reaction_s, b.lane_entry.reaction_s);
  EXPECT_DOUBLE_EQ(a.lane_entry.commit_s, b.lane_entry.commit_s);
  EXPECT_DOUBLE_EQ(a.lane_entry.follower_reaction_s, b.lane_entry.follower_reaction_s);
  EXPECT_DOUBLE_EQ(a.lane_entry.follower_decel_mps2, b.lane_entry.follower_decel_mps2);
  EXPECT_EQ(a.max_tree_nodes, b.max_tree_nodes);
}

TEST(ParseScenario, MinimalScenarioTakesTheDefaults) {
  const Scenario s = parseScenario(kMinimal, "minimal.yaml", "/data/scenarios");
  EXPECT_EQ(s.name, "minimal");
  EXPECT_EQ(s.file, fs::path("minimal.yaml"));
  EXPECT_EQ(s.net, fs::path("/data/scenarios/nets/circuit2.net.xml"));  // resolved against base_dir
  EXPECT_TRUE(s.route.empty());
  EXPECT_EQ(s.preferred_lane, 1);
  EXPECT_DOUBLE_EQ(s.duration_s, 60.0);
  EXPECT_DOUBLE_EQ(s.step_s, 0.025);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.ego.start.lane, 0);
  EXPECT_DOUBLE_EQ(s.ego.start.s_m, 0.0);
  EXPECT_DOUBLE_EQ(s.ego.start.speed_mps, 0.0);

  const model::VehicleParams vehicle;
  EXPECT_DOUBLE_EQ(s.ego.vehicle.geometry.length_m, vehicle.geometry.length_m);
  EXPECT_DOUBLE_EQ(s.ego.vehicle.geometry.wheelbase_m, vehicle.geometry.wheelbase_m);
  EXPECT_DOUBLE_EQ(s.ego.vehicle.limits.max_steer_rad, vehicle.limits.max_steer_rad);
  EXPECT_DOUBLE_EQ(s.ego.vehicle.limits.max_steer_rate_rad_s, vehicle.limits.max_steer_rate_rad_s);
  EXPECT_EQ(s.ego.driver.name, "lanekeep");
  EXPECT_DOUBLE_EQ(s.ego.driver.lanekeep.desired_speed_mps, driver::LanekeepParams{}.desired_speed_mps);
  expectSamePf(s.ego.driver.pf, planner::fullScalePreset());
  EXPECT_DOUBLE_EQ(s.ego.driver.prediction.lateral_time_constant_s,
                   prediction::PredictionParams{}.lateral_time_constant_s);
  EXPECT_DOUBLE_EQ(s.ego.driver.prediction.growth_mps, prediction::PredictionParams{}.growth_mps);
  EXPECT_TRUE(s.ovs.empty());
  EXPECT_FALSE(s.expectations.no_collision);
  EXPECT_FALSE(s.expectations.no_road_departure);
  EXPECT_FALSE(s.expectations.min_distance_m);
  EXPECT_FALSE(s.expectations.min_gap_m);
  EXPECT_FALSE(s.expectations.min_mean_speed_mps);
  EXPECT_FALSE(s.expectations.min_lane_changes);
  EXPECT_FALSE(s.expectations.max_lane_changes);
}

TEST(ParseScenario, FullScenarioSetsEveryField) {
  const Scenario s = parseScenario(kFull, "full.yaml", "/data/scenarios");
  EXPECT_EQ(s.name, "full");
  EXPECT_EQ(s.net, fs::path("/abs/circuit3.net.xml"));  // absolute: kept as written
  EXPECT_EQ(s.route, (std::vector<std::string>{"bottom", "east", "top", "west"}));
  EXPECT_EQ(s.preferred_lane, 2);
  EXPECT_DOUBLE_EQ(s.duration_s, 480.0);
  EXPECT_DOUBLE_EQ(s.step_s, 0.05);
  EXPECT_EQ(s.seed, 42u);

  EXPECT_EQ(s.ego.start.lane, 2);
  EXPECT_DOUBLE_EQ(s.ego.start.s_m, 10.5);
  EXPECT_DOUBLE_EQ(s.ego.start.speed_mps, 12.0);
  const model::VehicleGeometry& g = s.ego.vehicle.geometry;
  EXPECT_DOUBLE_EQ(g.length_m, 5.0);
  EXPECT_DOUBLE_EQ(g.width_m, 2.0);
  EXPECT_DOUBLE_EQ(g.wheelbase_m, 3.0);
  EXPECT_DOUBLE_EQ(g.rear_overhang_m, 1.0);
  const model::VehicleLimits& l = s.ego.vehicle.limits;
  EXPECT_DOUBLE_EQ(l.max_steer_rad, 20.0 * kRadPerDeg);  // degrees in the file, radians in the struct
  EXPECT_DOUBLE_EQ(l.max_steer_rate_rad_s, 30.0 * kRadPerDeg);
  EXPECT_DOUBLE_EQ(l.max_accel_mps2, 3.0);
  EXPECT_DOUBLE_EQ(l.max_decel_mps2, 6.0);
  EXPECT_DOUBLE_EQ(l.max_speed_mps, 30.0);

  EXPECT_EQ(s.ego.driver.name, "pf");
  const driver::LanekeepParams& k = s.ego.driver.lanekeep;
  EXPECT_DOUBLE_EQ(k.desired_speed_mps, 14.0);
  EXPECT_DOUBLE_EQ(k.time_headway_s, 1.2);
  EXPECT_DOUBLE_EQ(k.min_gap_m, 3.0);
  EXPECT_DOUBLE_EQ(k.comfort_decel_mps2, 1.5);
  EXPECT_DOUBLE_EQ(k.accel_exponent, 2.0);
  EXPECT_DOUBLE_EQ(k.lookahead_min_m, 7.0);
  EXPECT_DOUBLE_EQ(k.lookahead_time_s, 0.9);
  EXPECT_DOUBLE_EQ(k.steer_gain_1_s, 5.0);

  ASSERT_EQ(s.ovs.size(), 2u);
  const OvSpec& ov = s.ovs[0];
  EXPECT_EQ(ov.id, "ov_inner");
  EXPECT_DOUBLE_EQ(ov.type.length_m, 6.0);
  EXPECT_DOUBLE_EQ(ov.type.width_m, 2.2);
  EXPECT_DOUBLE_EQ(ov.type.max_speed_mps, 15.0);
  EXPECT_DOUBLE_EQ(ov.type.accel_mps2, 2.0);
  EXPECT_DOUBLE_EQ(ov.type.decel_mps2, 5.0);
  EXPECT_DOUBLE_EQ(ov.type.min_gap_m, 3.0);
  EXPECT_DOUBLE_EQ(ov.type.sigma, 0.5);
  EXPECT_TRUE(ov.type.sumo_lane_changes);
  EXPECT_EQ(ov.start.lane, 1);
  EXPECT_DOUBLE_EQ(ov.start.s_m, 60.0);
  EXPECT_DOUBLE_EQ(ov.start.speed_mps, 8.0);
  ASSERT_EQ(ov.events.size(), 5u);
  EXPECT_DOUBLE_EQ(ov.events[0].t_s, 30.0);
  EXPECT_EQ(ov.events[0].action, EventAction::kSetSpeed);
  EXPECT_DOUBLE_EQ(ov.events[0].speed_mps, 12.0);
  EXPECT_EQ(ov.events[1].action, EventAction::kStop);
  EXPECT_DOUBLE_EQ(ov.events[1].decel_mps2, 3.0);
  EXPECT_EQ(ov.events[2].action, EventAction::kResume);
  EXPECT_DOUBLE_EQ(ov.events[2].t_s, 100.0);
  EXPECT_EQ(ov.events[3].action, EventAction::kChangeLane);
  EXPECT_EQ(ov.events[3].lane, 0);
  EXPECT_DOUBLE_EQ(ov.events[3].duration_s, 4.0);
  EXPECT_DOUBLE_EQ(ov.events[4].t_s, 120.0);  // equal times are in order
  EXPECT_DOUBLE_EQ(ov.events[4].duration_s, OvEvent{}.duration_s);
  EXPECT_EQ(s.ovs[1].id, "ov.2-b");
  EXPECT_DOUBLE_EQ(s.ovs[1].type.length_m, OvType{}.length_m);

  EXPECT_EQ(s.expectations.no_collision, true);
  EXPECT_EQ(s.expectations.no_road_departure, false);
  EXPECT_EQ(s.expectations.min_distance_m, 1000.0);
  EXPECT_EQ(s.expectations.min_gap_m, 1.0);
  EXPECT_EQ(s.expectations.min_mean_speed_mps, 5.0);
  EXPECT_EQ(s.expectations.min_lane_changes, 1);
  EXPECT_EQ(s.expectations.max_lane_changes, 10);
}

TEST(ParseScenario, FullScenarioSetsEveryPfAndPredictionField) {
  // kFull starts from the paper preset and overrides every field, so nothing of the preset is left.
  const Scenario s = parseScenario(kFull, "full.yaml", "/data/scenarios");
  planner::PfParams expected;
  expected.particles = 250;
  expected.exec_s = 0.8;
  expected.compute_s = 0.2;
  expected.step_s = 0.25;
  expected.horizon_s = 6.0;
  expected.resample_threshold = 0.7;
  expected.budget.kind = planner::Budget::Kind::kRealTime;
  expected.budget.calls = 20;
  expected.budget.wall_s = 0.15;
  expected.nominal_speed_mps = 16.0;
  expected.sigma_speed_mps = 2.0;
  expected.sigma_lateral_m = 0.5;
  expected.sigma_gap_m = 2.5;
  expected.safety_distance_m = 10.0;
  expected.safety_headway_s = 1.5;
  expected.sigma_accel_mps2 = 1.2;
  expected.sigma_steer_rate_rad_s = 6.0 * kRadPerDeg;  // sigma_steer_rate_deg_s: 6
  expected.lookahead_min_m = 9.0;
  expected.lookahead_time_s = 1.2;
  expected.steer_gain_1_s = 3.0;
  expected.speed_gain_1_s = 0.8;
  expected.lateral_accel_fraction = 0.5;
  expected.cost_sigma_preferred_lane_m = 2.5;
  expected.cost_mode_change = 3.0;
  expected.cost_overtake_preference = 0.5;
  expected.mode_keep_prob = 0.6;
  expected.margins.road_m = 0.2;
  expected.margins.obstacle_m = 0.5;
  expected.lane_entry = {false, 5.0, 0.5, 1.0, 0.8, 3.0};
  expected.max_tree_nodes = 8000;
  expectSamePf(s.ego.driver.pf, expected);
  EXPECT_DOUBLE_EQ(s.ego.driver.prediction.lateral_time_constant_s, 1.5);
  EXPECT_DOUBLE_EQ(s.ego.driver.prediction.growth_mps, 0.2);
}

Scenario withDriver(const std::string& driver_yaml) {
  return parseScenario("name: t\nnet: n.xml\nduration_s: 60\nego:\n  lane: 0\n  driver:\n" + driver_yaml, "pf.yaml",
                       ".");
}

TEST(ParsePf, PaperPresetGivesThePaperValues) {
  expectSamePf(withDriver("    pf: {preset: paper}\n").ego.driver.pf, planner::paperPreset());
  expectSamePf(withDriver("    pf: {preset: full_scale}\n").ego.driver.pf, planner::fullScalePreset());
  expectSamePf(withDriver("    pf: {}\n").ego.driver.pf, planner::fullScalePreset());
}

TEST(ParsePf, AKeyOverridesOneFieldOfThePresetWhateverTheOrder) {
  // particles comes before preset in the file; the preset still applies first.
  planner::PfParams expected = planner::paperPreset();
  expected.particles = 300;
  expectSamePf(withDriver("    pf: {particles: 300, preset: paper}\n").ego.driver.pf, expected);
  // A nested map overrides its own keys only: the other margin keeps the paper value.
  expected = planner::paperPreset();
  expected.margins.obstacle_m = 0.05;
  expected.budget.calls = 3;
  expectSamePf(withDriver("    pf: {margins: {obstacle_m: 0.05}, budget: {calls: 3}, preset: paper}\n").ego.driver.pf,
               expected);
}

TEST(ParsePf, SteerRateSpreadIsGivenInDegreesAndStoredInRadians) {
  // 18 deg/s = 18 * pi / 180 = pi / 10 rad/s.
  EXPECT_DOUBLE_EQ(withDriver("    pf: {sigma_steer_rate_deg_s: 18}\n").ego.driver.pf.sigma_steer_rate_rad_s,
                   M_PI / 10.0);
}

TEST(ParsePf, BudgetModeNamesTheKind) {
  EXPECT_EQ(withDriver("    pf: {budget: {mode: realtime}}\n").ego.driver.pf.budget.kind,
            planner::Budget::Kind::kRealTime);
  EXPECT_EQ(withDriver("    pf: {budget: {mode: deterministic}}\n").ego.driver.pf.budget.kind,
            planner::Budget::Kind::kDeterministic);
}

TEST(ParsePf, EveryBudgetModeOfTheTableLoads) {
  for (const planner::BudgetModeInfo& b : planner::kBudgetModes) {
    const std::string yaml = "    pf: {budget: {mode: " + std::string(b.name) + "}}\n";
    EXPECT_EQ(withDriver(yaml).ego.driver.pf.budget.kind, b.kind) << b.name;
  }
}

TEST(ParsePf, TheOldBudgetSpellingSaysHowToWriteIt) {
  const std::string message = inputErrorOf([] { withDriver("    pf: {budget: {mode: real_time}}\n"); });
  EXPECT_NE(message.find("pf.yaml: ego.driver.pf.budget.mode: write realtime, as for --budget"), std::string::npos)
      << message;
}

TEST(ParseDriver, EveryPlannerOfTheTableIsADriverName) {
  for (const planner::PlannerInfo& p : planner::kPlanners) {
    EXPECT_EQ(withDriver("    name: " + std::string(p.name) + "\n").ego.driver.name, p.name);
  }
}

TEST(ParsePf, TheWorkOfOneCycleIsBounded) {
  // Each key has its own maximum, 10 000 particles and 10 000 calls per cycle ...
  EXPECT_EQ(inputErrorOf([] { withDriver("    pf: {particles: 10001}\n"); }),
            "pf.yaml: ego.driver.pf.particles: must be <= 10000");
  EXPECT_EQ(inputErrorOf([] { withDriver("    pf: {budget: {calls: 10001}}\n"); }),
            "pf.yaml: ego.driver.pf.budget.calls: must be <= 10000");
  // ... and their product one of 10^6: at about 300 ns a particle-step and 17 steps a call, 5 s a cycle.
  EXPECT_EQ(inputErrorOf([] { withDriver("    pf: {particles: 10000, budget: {calls: 10000}}\n"); }),
            "pf.yaml: ego.driver.pf.particles: particles x budget.calls must be <= 1000000, got 10000 x 10000 = "
            "100000000");
  EXPECT_EQ(withDriver("    pf: {particles: 1000, budget: {calls: 1000}}\n").ego.driver.pf.particles, 1000);
  // A call takes at most 100 steps of T_s.
  EXPECT_EQ(inputErrorOf([] { withDriver("    pf: {horizon_s: 60, step_s: 0.1}\n"); }),
            "pf.yaml: ego.driver.pf.horizon_s: horizon_s / step_s must be <= 100 steps, got 60 / 0.1 = 600");
  EXPECT_DOUBLE_EQ(withDriver("    pf: {horizon_s: 30, step_s: 0.3}\n").ego.driver.pf.horizon_s, 30.0);
}

TEST(ParseScenario, SeedAndDurationShareTheCommandLinesRanges) {
  // SUMO's --seed is a signed 32-bit integer; a day of simulated time at most.
  EXPECT_EQ(inputErrorOf([] {
              parseScenario("name: t\nnet: n.xml\nduration_s: 60\nseed: 2147483648\nego: {lane: 0}\n", "x.yaml", ".");
            }),
            "x.yaml: seed: must be <= 2147483647");
  EXPECT_EQ(
      parseScenario("name: t\nnet: n.xml\nduration_s: 86400\nseed: 2147483647\nego: {lane: 0}\n", "x.yaml", ".").seed,
      2147483647u);
}

TEST(ParsePf, NominalSpeedIsBoundedByTheVehicle) {
  const std::string yaml =
      "name: t\nnet: n.xml\nduration_s: 60\nego:\n  lane: 0\n"
      "  driver: {pf: {nominal_speed_mps: 12}}\n  vehicle: {max_speed_mps: 10}\n";
  EXPECT_EQ(inputErrorOf([&] { parseScenario(yaml, "pf.yaml", "."); }),
            "pf.yaml: ego.driver.pf.nominal_speed_mps: must be <= ego.vehicle.max_speed_mps (10)");
  // The full-scale preset's 14 m/s is too fast for that vehicle too: the message says where it came from.
  const std::string preset_yaml =
      "name: t\nnet: n.xml\nduration_s: 60\nego:\n  lane: 0\n"
      "  vehicle: {max_speed_mps: 10}\n  driver: {pf: {particles: 50}}\n";
  EXPECT_EQ(inputErrorOf([&] { parseScenario(preset_yaml, "pf.yaml", "."); }),
            "pf.yaml: ego.driver.pf.nominal_speed_mps: must be <= ego.vehicle.max_speed_mps (10), but it is 14 "
            "from the full_scale preset: set it");
}

TEST(ParsePf, TimesAreBoundedByEachOther) {
  EXPECT_EQ(inputErrorOf([] { withDriver("    pf: {horizon_s: 0.2}\n"); }),
            "pf.yaml: ego.driver.pf.horizon_s: must be >= step_s (0.3)");
  EXPECT_EQ(inputErrorOf([] { withDriver("    pf: {compute_s: 0.7}\n"); }),
            "pf.yaml: ego.driver.pf.compute_s: must be <= exec_s (0.6)");
  // exec_s alone, shorter than the preset's compute_s 0.1.
  EXPECT_EQ(inputErrorOf([] { withDriver("    pf: {exec_s: 0.05}\n"); }),
            "pf.yaml: ego.driver.pf.exec_s: must be >= compute_s (0.1, the full_scale preset's value)");
  // Both given and consistent: fine, whatever the order.
  EXPECT_DOUBLE_EQ(withDriver("    pf: {compute_s: 0.04, exec_s: 0.05}\n").ego.driver.pf.compute_s, 0.04);
}

TEST(ParseScenario, ErrorNamesTheFileAndTheKeyPath) {
  const std::string yaml = std::string(kMinimal) + R"(
ovs:
  - {id: a, lane: 1, s_m: 10}
  - id: b
    lane: 1
    s_m: 60
    events:
      - {t_s: 30, action: stop, decel_mps2: 0}
)";
  EXPECT_EQ(inputErrorOf([&] { parseScenario(yaml, "scenarios/x.yaml", "scenarios"); }),
            "scenarios/x.yaml: ovs[1].events[0].decel_mps2: must be > 0");
}

TEST(ParseScenario, FromAndToComeTogetherAndInsteadOfARoute) {
  const std::string head = "name: t\nnet: n.xml\nduration_s: 60\nego: {lane: 0}\n";
  const Scenario s = parseScenario(head + "from: a\nto: b\n", "x.yaml", ".");
  EXPECT_EQ(s.route_from, "a");
  EXPECT_EQ(s.route_to, "b");
  EXPECT_TRUE(s.route.empty());
  EXPECT_EQ(inputErrorOf([&] { parseScenario(head + "from: a\n", "x.yaml", "."); }), "x.yaml: from: needs to");
  EXPECT_EQ(inputErrorOf([&] { parseScenario(head + "to: b\n", "x.yaml", "."); }), "x.yaml: to: needs from");
  EXPECT_EQ(inputErrorOf([&] { parseScenario(head + "from: a\nto: b\nroute: [a, b]\n", "x.yaml", "."); }),
            "x.yaml: from: give either route or from and to");
  EXPECT_EQ(inputErrorOf([&] { parseScenario(head + "from: ''\nto: b\n", "x.yaml", "."); }),
            "x.yaml: from: must not be empty");
}

TEST(ParseScenario, AVehicleOfTheDemandTakenOverBringsItsStartAndRoute) {
  const std::string head = "name: t\nnet: n.xml\nduration_s: 60\n";
  const std::string demand = "sumo: {routes: [r.rou.xml]}\n";
  const Scenario s = parseScenario(head + demand + "ego: {sumo_id: flow.3}\n", "x.yaml", ".");
  EXPECT_EQ(s.ego.sumo_id, "flow.3");
  EXPECT_EQ(inputErrorOf([&] { parseScenario(head + demand + "ego: {sumo_id: f.3, lane: 0}\n", "x.yaml", "."); }),
            "x.yaml: ego.lane: not with sumo_id: the ego starts where SUMO departs that vehicle");
  EXPECT_EQ(inputErrorOf([&] { parseScenario(head + demand + "ego: {sumo_id: f.3, depart_s: 5}\n", "x.yaml", "."); }),
            "x.yaml: ego.depart_s: not with sumo_id: the ego starts where SUMO departs that vehicle");
  EXPECT_EQ(inputErrorOf([&] { parseScenario(head + demand + "route: [a]\nego: {sumo_id: f.3}\n", "x.yaml", "."); }),
            "x.yaml: route: not with ego.sumo_id: the ego drives the route of that vehicle of the SUMO demand");
  EXPECT_EQ(inputErrorOf([&] { parseScenario(head + "ego: {sumo_id: f.3}\n", "x.yaml", "."); }),
            "x.yaml: ego.sumo_id: needs SUMO's demand (sumo: config or routes) to take the vehicle from");
  EXPECT_EQ(inputErrorOf([&] { parseScenario(head + "ego: {s_m: 3}\n", "x.yaml", "."); }),
            "x.yaml: ego.lane: required key is missing");
}

TEST(ParseScenario, AMisspeltRequiredKeyIsUnknownNotMissing) {
  // The keys are checked against the map's table before any is read: "lnae" is reported, with the
  // allowed keys in the table's order, and not "ego.lane: required key is missing".
  const std::string head = "name: t\nnet: n.xml\nduration_s: 60\n";
  EXPECT_EQ(
      inputErrorOf([&] { parseScenario(head + "ego: {lnae: 0}\n", "x.yaml", "."); }),
      "x.yaml: ego.lnae: unknown key (allowed: lane, s_m, speed_mps, sensing_range_m, depart_s, sumo_id, vehicle, "
      "driver, plant, right_of_way)");
  // The same at the top level, where the required keys come after a value that is read.
  EXPECT_EQ(inputErrorOf([&] { parseScenario(head + "egoo: {lane: 0}\n", "x.yaml", "."); }),
            "x.yaml: egoo: unknown key (allowed: name, net, route, from, to, preferred_lane, step_s, duration_s, seed, "
            "ego, ovs, sumo, expectations, faults)");
}

TEST(ParseScenario, RightOfWayTakesItsDefaultsAndItsKeys) {
  const std::string head = "name: t\nnet: n.xml\nduration_s: 60\n";
  EXPECT_TRUE(parseScenario(kMinimal, "x.yaml", ".").ego.right_of_way.enabled);
  const Scenario s = parseScenario(head +
                                       "ego: {lane: 0, right_of_way: {enabled: false, range_m: 80, time_gap_s: 2.5, "
                                       "comfort_decel_mps2: 2, max_decel_mps2: 5, start_accel_mps2: 1, "
                                       "crossing_speed_mps: 6}}\n",
                                   "x.yaml", ".");
  const driver::RightOfWayParams& r = s.ego.right_of_way;
  EXPECT_FALSE(r.enabled);
  EXPECT_EQ(r.range_m, 80.0);
  EXPECT_EQ(r.time_gap_s, 2.5);
  EXPECT_EQ(r.comfort_decel_mps2, 2.0);
  EXPECT_EQ(r.max_decel_mps2, 5.0);
  EXPECT_EQ(r.start_accel_mps2, 1.0);
  EXPECT_EQ(r.crossing_speed_mps, 6.0);
  EXPECT_NE(inputErrorOf([&] {
              parseScenario(head + "ego: {lane: 0, right_of_way: {time_gap_s: -1}}\n", "x.yaml", ".");
            }).find("x.yaml: ego.right_of_way.time_gap_s:"),
            std::string::npos);
}

TEST(ParseScenario, AKeyMissingFromItsActionIsRequiredAfterTheActionIsKnown) {
  const std::string yaml =
      std::string(kMinimal) + "ovs:\n  - {id: a, lane: 1, s_m: 50, events: [{t_s: 1, action: teleport, lane: 0}]}\n";
  EXPECT_EQ(inputErrorOf([&] { parseScenario(yaml, "x.yaml", "."); }),
            "x.yaml: ovs[0].events[0].s_m: required key is missing");
}

TEST(ParseScenario, MessagesShowInvisibleAndNonAsciiCharactersEscaped) {
  const auto errorOf = [](const std::string& rest) {
    return inputErrorOf([&] { parseScenario("name: t\nduration_s: 60\n" + rest, "x.yaml", "."); });
  };
  // A Cyrillic o (U+043E, UTF-8 d0 be) in a key looks like the Latin one.
  std::string message = errorOf("net: n.xml\nego: {lane: 0, s_\xd0\xbem: 4}\n");
  EXPECT_EQ(message.rfind("x.yaml: ego.s_<U+043E>m: unknown key (allowed: lane, s_m,", 0), 0u) << message;
  // A zero-width space (U+200B) after a key is invisible.
  message = errorOf("net: n.xml\nseed\xe2\x80\x8b: 3\nego: {lane: 0}\n");
  EXPECT_EQ(message.rfind("x.yaml: seed<U+200B>: unknown key", 0), 0u) << message;
  // In a value too.
  EXPECT_EQ(errorOf("net: n.xml\nego: {lane: 0, driver: {name: \"pf\xe2\x80\x8b\"}}\n"),
            "x.yaml: ego.driver.name: must be one of: lanekeep, pf, rrt, sst, rrtstar, sumo (got \"pf<U+200B>\")");
  // A control character written as a YAML escape is refused in a string.
  EXPECT_EQ(errorOf("net: \"a\\x01b\"\nego: {lane: 0}\n"),
            "x.yaml: net: must not contain control characters (got \"a<U+0001>b\")");
}

TEST(ParseScenario, LongValuesAreCutInMessages) {
  // A 200 KB value: 80 characters of it, then its length.
  const std::string value(200 * 1024, 'a');
  const std::string message = inputErrorOf(
      [&] { parseScenario("name: t\nnet: n.xml\nduration_s: " + value + "\nego: {lane: 0}\n", "x.yaml", "."); });
  EXPECT_EQ(message,
            "x.yaml: duration_s: expected a number, got \"" + std::string(80, 'a') + "…\" (204800 characters)");
  // A long key likewise (YAML itself refuses a plain key over 1024 characters).
  const std::string key = std::string(1000, 'a');
  const std::string key_message = inputErrorOf(
      [&] { parseScenario("name: t\nnet: n.xml\nduration_s: 60\nego: {lane: 0}\n" + key + ": 1\n", "x.yaml", "."); });
  EXPECT_EQ(key_message.rfind("x.yaml: " + std::string(80, 'a') + "… (1000 characters): unknown key", 0), 0u)
      << key_message;
  EXPECT_LT(key_message.size(), 400u);
}

TEST(ParseScenario, MalformedYamlNamesTheLineAndColumn) {
  // The list opened on line 2 is not closed; yaml-cpp notices at the ':' of line 3, column 11 (1-based).
  EXPECT_EQ(inputErrorOf([] { parseScenario("name: t\nroute: [a, b\nduration_s: 60\n", "x.yaml", "."); }),
            "x.yaml:3:11: invalid YAML: end of sequence flow not found");
}

TEST(ParseScenario, TopLevelMustBeAMap) {
  EXPECT_EQ(inputErrorOf([] { parseScenario("", "x.yaml", "."); }), "x.yaml: expected a map at the top level");
  EXPECT_EQ(inputErrorOf([] { parseScenario("[1, 2]", "x.yaml", "."); }), "x.yaml: expected a map at the top level");
}

TEST(ParseScenario, NumbersMayBeWrittenAsIntegersWithAnExponentOrTagged) {
  const Scenario s = parseScenario(
      "name: t\nnet: n.xml\nduration_s: 90\nstep_s: 1\nego: {lane: !!int 0, s_m: 1e2, speed_mps: !!float 3}\n",
      "x.yaml", ".");
  EXPECT_DOUBLE_EQ(s.duration_s, 90.0);
  EXPECT_DOUBLE_EQ(s.step_s, 1.0);
  EXPECT_DOUBLE_EQ(s.ego.start.s_m, 100.0);
  EXPECT_DOUBLE_EQ(s.ego.start.speed_mps, 3.0);
}

TEST(ParseScenario, AQuotedOrStrTaggedValueIsAStringWhereANumberBelongs) {
  // YAML reads '8' and !!str 8 as strings; a strict schema does not convert them.
  struct Case {
    std::string line, message;
  };
  const std::vector<Case> cases = {
      {"duration_s: \"8\"", "x.yaml: duration_s: expected a number, got the string \"8\""},
      {"duration_s: '8'", "x.yaml: duration_s: expected a number, got the string \"8\""},
      {"duration_s: !!str 8", "x.yaml: duration_s: expected a number, got the string \"8\""},
      {"duration_s: 60\npreferred_lane: '1'", "x.yaml: preferred_lane: expected an integer, got the string \"1\""},
      {"duration_s: 60\nseed: !mine 3", "x.yaml: seed: expected an integer, got 3 tagged !mine"},
      {"duration_s: 60\nexpectations: {no_collision: 'true'}",
       "x.yaml: expectations.no_collision: expected a boolean (true or false), got the string \"true\""},
  };
  for (const Case& c : cases) {
    const std::string yaml = "name: t\nnet: n.xml\nego: {lane: 0}\n" + c.line + "\n";
    EXPECT_EQ(inputErrorOf([&] { parseScenario(yaml, "x.yaml", "."); }), c.message) << c.line;
  }
  // Strings stay strings, quoted or not.
  EXPECT_EQ(parseScenario("name: '8'\nnet: \"n.xml\"\nduration_s: 60\nego: {lane: 0}\n", "x.yaml", ".").name, "8");
}

TEST(ParseScenario, StepIsAWholeNumberOfMillisecondsFromOneMillisecondToOneSecond) {
  const auto withStep = [](const std::string& step) {
    return "name: t\nnet: n.xml\nduration_s: 60\nstep_s: " + step + "\nego: {lane: 0}\n";
  };
  // SUMO's step has 1 ms resolution: 0.0125 s would run as 0.013 s.
  EXPECT_EQ(inputErrorOf([&] { parseScenario(withStep("0.0125"), "x.yaml", "."); }),
            "x.yaml: step_s: must be a whole number of milliseconds (SUMO steps by 1 ms), got 0.0125");
  EXPECT_EQ(inputErrorOf([&] { parseScenario(withStep("1e-7"), "x.yaml", "."); }), "x.yaml: step_s: must be >= 0.001");
  EXPECT_EQ(inputErrorOf([&] { parseScenario(withStep("-0.1"), "x.yaml", "."); }), "x.yaml: step_s: must be > 0");
  // 0.1 * 1000 = 100.00000000000001 in binary: still whole.
  for (const char* step : {"0.001", "0.025", "0.1", "0.05", "1"}) {
    EXPECT_NO_THROW(parseScenario(withStep(step), "x.yaml", ".")) << step;
  }
}

TEST(ParseScenario, AnEmptyRouteIsRefused) {
  EXPECT_EQ(inputErrorOf([] {
              parseScenario("name: t\nnet: n.xml\nduration_s: 60\nroute: []\nego: {lane: 0}\n", "x.yaml", ".");
            }),
            "x.yaml: route: must not be empty (leave route out to follow the lanes' links)");
}

TEST(ParseScenario, EgoStartSpeedIsBoundedByItsVehicle) {
  const auto withEgo = [](const std::string& ego) { return "name: t\nnet: n.xml\nduration_s: 60\nego: " + ego + "\n"; };
  // The default vehicle's max_speed_mps is 20.
  EXPECT_EQ(inputErrorOf([&] { parseScenario(withEgo("{lane: 0, speed_mps: 25}"), "x.yaml", "."); }),
            "x.yaml: ego.speed_mps: must be <= vehicle.max_speed_mps (20)");
  EXPECT_EQ(inputErrorOf([&] { parseScenario(withEgo("{lane: 0, speed_mps: 1e300}"), "x.yaml", "."); }),
            "x.yaml: ego.speed_mps: must be <= vehicle.max_speed_mps (20)");
  // The vehicle may come after the speed in the file.
  EXPECT_EQ(inputErrorOf([&] {
              parseScenario(withEgo("{lane: 0, speed_mps: 12, vehicle: {max_speed_mps: 10}}"), "x.yaml", ".");
            }),
            "x.yaml: ego.speed_mps: must be <= vehicle.max_speed_mps (10)");
  EXPECT_DOUBLE_EQ(parseScenario(withEgo("{lane: 0, speed_mps: 20}"), "x.yaml", ".").ego.start.speed_mps, 20.0);
}

TEST(ParseScenario, TheNameIsOneSafeFileNameComponent) {
  // It names the run directory, runs/<name>-<planner>-seed<n>: "../../x" would write outside runs/.
  const auto withName = [](const std::string& name) {
    return "name: " + name + "\nnet: n.xml\nduration_s: 60\nego: {lane: 0}\n";
  };
  EXPECT_EQ(inputErrorOf([&] { parseScenario(withName("../../x"), "x.yaml", "."); }),
            "x.yaml: name: may contain only letters, digits, '_', '.' and '-', as it names the run directory (got "
            "\"../../x\")");
  for (const char* name : {"a b", "/abs", "a/b", "'a\\\\b'"}) {
    const std::string message = inputErrorOf([&] { parseScenario(withName(name), "x.yaml", "."); });
    EXPECT_EQ(message.find("x.yaml: name: may contain"), 0u) << message;
  }
  EXPECT_EQ(inputErrorOf([&] { parseScenario(withName("'..'"), "x.yaml", "."); }),
            "x.yaml: name: must not be \".\" or \"..\", as it names the run directory");
  EXPECT_EQ(inputErrorOf([&] { parseScenario(withName(std::string(101, 'n')), "x.yaml", "."); }),
            "x.yaml: name: must be at most 100 characters, as it names the run directory (got 101)");
  for (const std::string& name : std::vector<std::string>{"traffic_jam", "v1.2-b", std::string(100, 'n')}) {
    EXPECT_EQ(parseScenario(withName(name), "x.yaml", ".").name, name);
  }
}

TEST(ParseScenario, RelativeNetWithoutBaseDirStaysRelative) {
  EXPECT_EQ(parseScenario(kMinimal, "<embedded>/minimal.yaml", "").net, fs::path("nets/circuit2.net.xml"));
}

TEST(LoadScenario, ResolvesTheNetAgainstTheFilesFolder) {
  const fs::path dir = fs::path(testing::TempDir()) / "pfdrive_loader_test";
  fs::create_directories(dir);
  const fs::path file = dir / "minimal.yaml";
  std::ofstream(file) << kMinimal;
  const Scenario s = loadScenario(file);
  EXPECT_EQ(s.file, file);
  EXPECT_EQ(s.net, (dir / "nets/circuit2.net.xml").lexically_normal());
  fs::remove_all(dir);
}

TEST(LoadScenario, MissingFileCannotBeOpened) {
  const fs::path file = fs::path(PFDRIVE_TEST_DATA) / "no_such_scenario.yaml";
  EXPECT_EQ(inputErrorOf([&] { loadScenario(file); }), file.string() + ": cannot open file");
}

TEST(LoadScenario, ANamedPipeIsRefusedWithoutOpeningIt) {
  const fs::path dir = fs::path(testing::TempDir()) / "pfdrive_loader_fifo";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path fifo = dir / "scenario.yaml";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  // A loader that opened the pipe would wait for a writer for ever. This guard is that writer, after 2 s:
  // the test then fails on the message instead of hanging. A writer can open the pipe (without blocking)
  // only once a reader has it open.
  std::atomic<bool> done{false};
  std::thread guard([&] {
    for (int i = 0; i < 200 && !done; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    while (!done) {
      const int fd = open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
      if (fd >= 0) {
        close(fd);
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  const std::string message = inputErrorOf([&] { loadScenario(fifo); });
  done = true;
  guard.join();
  EXPECT_EQ(message, fifo.string() + ": not a regular file (a named pipe)");
  fs::remove_all(dir);
}

TEST(LoadScenario, ADeviceOrADirectoryIsRefused) {
  if (fs::exists("/dev/zero")) {
    EXPECT_EQ(inputErrorOf([] { loadScenario("/dev/zero"); }), "/dev/zero: not a regular file (a character device)");
  }
  const fs::path dir = fs::path(testing::TempDir());
  EXPECT_EQ(inputErrorOf([&] { loadScenario(dir); }), dir.string() + ": not a regular file (a directory)");
}

TEST(LoadScenario, ASymlinkToARegularFileLoads) {
  const fs::path dir = fs::path(testing::TempDir()) / "pfdrive_loader_link";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "minimal.yaml") << kMinimal;
  fs::create_symlink(dir / "minimal.yaml", dir / "link.yaml");
  EXPECT_EQ(loadScenario(dir / "link.yaml").name, "minimal");
  // A symlink to a device is the device.
  fs::create_symlink("/dev/zero", dir / "zero.yaml");
  EXPECT_EQ(inputErrorOf([&] { loadScenario(dir / "zero.yaml"); }),
            (dir / "zero.yaml").string() + ": not a regular file (a character device)");
  fs::remove_all(dir);
}

TEST(LoadScenario, AFileOverOneMebibyteIsRefusedAfterReadingOneByteMore) {
  const fs::path dir = fs::path(testing::TempDir()) / "pfdrive_loader_big";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "big.yaml";
  // kMinimal padded with a comment to exactly 1 MiB loads; one byte more does not.
  const std::string text = std::string(kMinimal) + "#";
  std::ofstream(file) << text << std::string((1 << 20) - text.size(), 'x');
  EXPECT_EQ(loadScenario(file).name, "minimal");
  std::ofstream(file, std::ios::app) << "x";
  EXPECT_EQ(inputErrorOf([&] { loadScenario(file); }),
            file.string() + ": more than 1048576 bytes, too large for a scenario");
  fs::remove_all(dir);
}

// --- validateAgainstRoad: a 2-lane circuit of 400 m ---------------------------------------------------------

constexpr int kLanes = 2;
constexpr double kCircuit_m = 400.0;

Scenario withOvs(const std::string& ovs_yaml) {
  return parseScenario(std::string(kMinimal) + "ovs:\n" + ovs_yaml, "road.yaml", ".");
}

TEST(ValidateAgainstRoad, AcceptsAScenarioThatFitsTheRoad) {
  // Ego (4.5 m) at 0 and a 4.5 m OV at 5.6 on lane 0: 5.6 >= (4.5 + 4.5) / 2 + 1 = 5.5.
  EXPECT_NO_THROW(validateAgainstRoad(withOvs("  - {id: a, lane: 0, s_m: 5.6}\n"), kLanes, kCircuit_m));
}

TEST(ValidateAgainstRoad, LaneIndicesMustExist) {
  EXPECT_EQ(inputErrorOf([] { validateAgainstRoad(withOvs("  - {id: a, lane: 3, s_m: 50}\n"), kLanes, kCircuit_m); }),
            "road.yaml: ovs[0].lane: lane 3 does not exist (the net has 2 lanes)");
  // kMinimal leaves preferred_lane at its default 1, which a 1-lane net lacks.
  EXPECT_EQ(inputErrorOf([] { validateAgainstRoad(parseScenario(kMinimal, "road.yaml", "."), 1, kCircuit_m); }),
            "road.yaml: preferred_lane: lane 1 does not exist (the net has 1 lane)");
  const Scenario s =
      withOvs("  - id: a\n    lane: 0\n    s_m: 50\n    events: [{t_s: 1, action: change_lane, lane: 2}]\n");
  EXPECT_EQ(inputErrorOf([&] { validateAgainstRoad(s, kLanes, kCircuit_m); }),
            "road.yaml: ovs[0].events[0].lane: lane 2 does not exist (the net has 2 lanes)");
}

TEST(ValidateAgainstRoad, EventsOfSumosVehiclesMustFitTheRoadToo) {
  const Scenario s =
      parseScenario(std::string(kMinimal) +
                        "sumo:\n  routes: f.rou.xml\n  vehicles:\n    - id: f.0\n      events: [{t_s: 1, "
                        "action: stop, decel_mps2: 2}, {t_s: 3, action: teleport, lane: 5, s_m: 10}]\n",
                    "road.yaml", ".");
  ASSERT_EQ(s.sumo.vehicles.size(), 1u);
  EXPECT_EQ(s.sumo.routes, std::vector<std::filesystem::path>{"f.rou.xml"});
  EXPECT_EQ(inputErrorOf([&] { validateAgainstRoad(s, kLanes, kCircuit_m); }),
            "road.yaml: sumo.vehicles[0].events[1].lane: lane 5 does not exist (the net has 2 lanes)");
}

TEST(ValidateAgainstRoad, StartsMustLieOnTheCircuit) {
  const std::string message =
      inputErrorOf([] { validateAgainstRoad(withOvs("  - {id: a, lane: 1, s_m: 400}\n"), kLanes, kCircuit_m); });
  EXPECT_EQ(message.rfind("road.yaml: ovs[0].s_m: must be < the circuit length (400 m)", 0), 0u) << message;
}

TEST(ValidateAgainstRoad, OvMustNotOverlapTheEgoAcrossTheWrapAround) {
  // Ego at s = 0, OV at 397: 3 m apart the short way round, < 5.5 m.
  const std::string message =
      inputErrorOf([] { validateAgainstRoad(withOvs("  - {id: a, lane: 0, s_m: 397}\n"), kLanes, kCircuit_m); });
  EXPECT_EQ(message.rfind("road.yaml: ovs[0].s_m: overlaps the ego", 0), 0u) << message;
  // The same spot on the other lane is fine.
  EXPECT_NO_THROW(validateAgainstRoad(withOvs("  - {id: a, lane: 1, s_m: 397}\n"), kLanes, kCircuit_m));
}

TEST(ValidateAgainstRoad, AnOvTeleportedOntoTheEgoInTheFirstStepIsRefused) {
  // The OV starts clear of the ego, on lane 1, and jumps at t = 0 to lane 0 at s = 398: 2 m from the ego
  // at 0 the short way round, < 5.5 m.
  const auto withTeleport = [](const std::string& t_s) {
    return withOvs("  - id: a\n    lane: 1\n    s_m: 50\n    events: [{t_s: " + t_s +
                   ", action: teleport, lane: 0, s_m: 398}]\n");
  };
  const std::string message = inputErrorOf([&] { validateAgainstRoad(withTeleport("0"), kLanes, kCircuit_m); });
  EXPECT_EQ(message,
            "road.yaml: ovs[0].events[0].s_m: overlaps the ego at the start (2 m apart on lane 0, at least "
            "5.5 m needed)");
  // Later, the ego has moved on: where it is then is not known here.
  EXPECT_NO_THROW(validateAgainstRoad(withTeleport("5"), kLanes, kCircuit_m));
}

TEST(ValidateAgainstRoad, VehiclesMustFitTheNarrowestLane) {
  // Lane 0 is 3.5 m wide, lane 1 3.2 m; the default ego is 1.8 m wide.
  const auto widths = [](int lane) { return lane == 0 ? 3.5 : 3.2; };
  EXPECT_NO_THROW(validateAgainstRoad(withOvs("  - {id: a, lane: 0, s_m: 50}\n"), kLanes, kCircuit_m, widths));
  const Scenario wide_ego =
      parseScenario("name: t\nnet: n.xml\nduration_s: 60\nego: {lane: 0, vehicle: {width_m: 3.4}}\n", "road.yaml", ".");
  EXPECT_EQ(inputErrorOf([&] { validateAgainstRoad(wide_ego, kLanes, kCircuit_m, widths); }),
            "road.yaml: ego.vehicle.width_m: must be <= the width of the narrowest lane (lane 1, 3.2 m), got 3.4");
  const Scenario wide_ov = withOvs("  - {id: a, type: {width_m: 4}, lane: 0, s_m: 50}\n");
  EXPECT_EQ(inputErrorOf([&] { validateAgainstRoad(wide_ov, kLanes, kCircuit_m, widths); }),
            "road.yaml: ovs[0].type.width_m: must be <= the width of the narrowest lane (lane 1, 3.2 m), got 4");
  // Without the lane widths, nothing is said about widths.
  EXPECT_NO_THROW(validateAgainstRoad(wide_ov, kLanes, kCircuit_m));
}

TEST(ValidateAgainstRoad, OvsMustNotOverlapEachOther) {
  // 10 m OV at 100 and 4.5 m OV at 107: 7 m apart, < (10 + 4.5) / 2 + 1 = 8.25 m.
  const Scenario s = withOvs(
      "  - {id: truck, type: {length_m: 10}, lane: 1, s_m: 100}\n"
      "  - {id: car, lane: 1, s_m: 107}\n");
  const std::string message = inputErrorOf([&] { validateAgainstRoad(s, kLanes, kCircuit_m); });
  EXPECT_EQ(message.rfind("road.yaml: ovs[1].s_m: overlaps ovs[0] (\"truck\")", 0), 0u) << message;
}

// --- the corpus of broken files -------------------------------------------------------------------------

const fs::path kBadScenarios = fs::path(PFDRIVE_TEST_DATA) / "bad_scenarios";

std::vector<fs::path> badScenarioFiles() {
  std::vector<fs::path> files;
  if (fs::is_directory(kBadScenarios)) {
    for (const fs::directory_entry& e : fs::directory_iterator(kBadScenarios)) {
      if (e.path().extension() == ".yaml") files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The substring announced by the file's first line, "# expect: <substring>"; empty if there is none.
std::string expectedSubstring(const fs::path& file) {
  std::ifstream in(file);
  std::string first_line;
  std::getline(in, first_line);
  const std::string prefix = "# expect: ";
  return first_line.rfind(prefix, 0) == 0 ? first_line.substr(prefix.size()) : std::string();
}

TEST(ScenarioLoader, TheRunsPlanningWorkIsBoundedAndADurationOnTheCommandLineIsHeldToIt) {
  // 10^6 particle-calls of 17 steps a cycle: a minute (100 cycles) is fine, a day (144 000) is not.
  const Scenario s = parseScenario(
      "name: t\nnet: c.net.xml\nduration_s: 60\nego:\n  lane: 1\n  driver:\n    pf: {particles: 10000, budget: {calls: "
      "100}}\n",
      "heavy.yaml", "/data");
  EXPECT_DOUBLE_EQ(planningWork(s), 1e6 * 17 * 100);
  EXPECT_NO_THROW(checkRunWork(s, "--duration"));
  Scenario day = s;
  day.duration_s = 86400;
  try {
    checkRunWork(day, "--duration");
    FAIL() << "a day at 1.7e7 particle-steps a cycle was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--duration: the run's planning work", 0), 0u) << e.what();
  }
}

TEST(BadScenarioCorpus, HasAtLeastFortyFiles) { EXPECT_GE(badScenarioFiles().size(), 40u); }

class BadScenario : public testing::TestWithParam<fs::path> {};

TEST_P(BadScenario, IsRejectedNamingTheFileAndTheProblem) {
  const fs::path& file = GetParam();
  const std::string expected = expectedSubstring(file);
  ASSERT_FALSE(expected.empty()) << file << " must start with \"# expect: <substring of the error>\"";
  const std::string message = inputErrorOf([&] { loadScenario(file); });
  EXPECT_NE(message.find(file.filename().string()), std::string::npos) << message;
  EXPECT_NE(message.find(expected), std::string::npos) << "expected \"" << expected << "\" in: " << message;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadScenario, testing::ValuesIn(badScenarioFiles()),
                         [](const testing::TestParamInfo<fs::path>& info) {
                           std::string name = info.param.stem().string();
                           std::replace_if(
                               name.begin(), name.end(), [](unsigned char c) { return !std::isalnum(c); }, '_');
                           return name;
                         });

}  // namespace
}  // namespace pfdrive::scenario
