#pragma once
// Loading and strict validation of scenario YAML. Every error is an InputError whose message names the
// file and the key path ("scenarios/x.yaml: ovs[1].events[0].decel_mps2: must be > 0"), or the line for
// malformed YAML ("scenarios/x.yaml:12:3: ..."). Unknown keys are errors.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "scenario/scenario.hpp"

namespace pfdrive::scenario {

// Reads and validates `file`; a relative `net` is resolved against the file's folder.
Scenario loadScenario(const std::filesystem::path& file);

// `pfdrive run --sumocfg FILE (--ego-route "E1 E2 ..." | --ego-id ID)`: a scenario around a SUMO
// configuration, no YAML written. The config's net (its net-file, relative to the config) and traffic; the
// ego on `route`, rear at its start in lane 0 (the preferred one), standing, or in the place of the demand's
// vehicle `ego_id` when SUMO departs it (exactly one of the two); the default vehicle and the PF planner; an
// hour of simulated time, or until the ego arrives at the end of an open route; no collision and no road
// departure expected. Errors name the config file.
Scenario sumocfgScenario(const std::filesystem::path& config, const std::vector<std::string>& route,
                         const std::string& ego_id);

// Parses YAML text; `display_name` is used in messages, `base_dir` to resolve a relative net path.
Scenario parseScenario(const std::string& yaml_text, const std::string& display_name,
                       const std::filesystem::path& base_dir);

// The PF planner's work over the whole run [particle-steps]: particles x budget.calls x the horizon's steps
// x the cycles of duration_s / exec_s.
double planningWork(const Scenario& s);
// Throws InputError when that work is past what a run can do in about 3 hours; the message names
// `duration_key` ("duration_s" in the file, or "--duration").
void checkRunWork(const Scenario& s, const std::string& duration_key);
// The command line's budget per cycle over the scenario's (ego.driver.pf.budget): calls within the bounds of
// budget.calls, and particles x calls within a cycle's work; delta-t within budget.wall_s's. Then the run's
// work (checkRunWork). Throws InputError naming `option`.
void overrideBudgetCalls(Scenario& s, double calls, const std::string& option);
void overrideBudgetWall(Scenario& s, double wall_s, const std::string& option);

// Checks that need the net, called once the road is known: lane indices within `lane_count`, arc lengths
// within the circuit length; no two vehicles overlapping at the start (nor an OV teleported onto the ego in
// the first step), along the circuit; and, when `lane_width_m` is given (the width of a lane by its
// index [m]), every vehicle no wider than the narrowest lane. When `lanes_at` is given (the first and last
// lane at an arc length, on a road whose lanes vary), every vehicle starts on a lane that exists there.
void validateAgainstRoad(const Scenario& s, int lane_count, double circuit_length_m,
                         const std::function<double(int lane)>& lane_width_m = {},
                         const std::function<std::pair<int, int>(double s_m)>& lanes_at = {});

}  // namespace pfdrive::scenario
