#pragma once
// A scenario: the net, the timing, the ego, the other vehicles (OVs) with their scheduled events, the ego
// driver and the expectations that decide the exit code. Plain data with units in the names; loaded and
// validated in one place (loader.hpp). Algorithm code never reads YAML.
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/nmpc_params.hpp"
#include "driver/lanekeep.hpp"
#include "driver/right_of_way.hpp"
#include "model/plant.hpp"
#include "model/vehicle_model.hpp"
#include "planner/pf/pf_params.hpp"
#include "planner/registry.hpp"
#include "prediction/prediction.hpp"

namespace pfdrive::scenario {

// Where a vehicle starts: a lane index of the circuit (0 = rightmost / outer) and the arc length along
// the circuit's reference line, measured from the start of the first edge of the route.
struct Placement {
  int lane = 0;
  double s_m = 0.0;
  double speed_mps = 0.0;
};

// The `sumo` driver: SUMO's models drive the ego. Unset values are the type's (DEFAULT_VEHTYPE: Krauss,
// LC2013, or `type`, a vType of the scenario's SUMO demand, for another car-following model).
struct SumoDriverParams {
  std::string type;  // a vType id of the demand files; empty: SUMO's default type
  std::optional<double> accel_mps2, decel_mps2, sigma, tau_s, min_gap_m;
  std::optional<double> lc_strategic, lc_cooperative, lc_speed_gain, lc_keep_right;  // LC2013's parameters
};

struct DriverParams {
  std::string name = "lanekeep";  // the default planner when --planner is not given: a planner::kPlanners name
  driver::LanekeepParams lanekeep;
  std::string controller = "nmpc";          // what tracks a planner's plan: nmpc or feedforward
  control::NmpcParams nmpc;                 // the NMPC tracker (ego.driver.nmpc)
  planner::PfParams pf;                     // the PF planner (ego.driver.pf); default = fullScalePreset()
  prediction::PredictionParams prediction;  // how the planner predicts the OVs (ego.driver.prediction)
  SumoDriverParams sumo;                    // the `sumo` driver (ego.driver.sumo)
};

struct EgoSpec {
  Placement start;
  // The ego sees the vehicles within this distance of it (SUMO's context subscription on the ego: front bumper
  // to front bumper); the planner and the judge know no others.
  double sensing_range_m = 150.0;
  // SUMO's time at which the ego enters; SUMO's own traffic runs before (--ego-depart replaces it) [s].
  std::optional<double> depart_s;
  // A vehicle of SUMO's demand to take over when it departs (empty: the ego is pfdrive's own, at `start`).
  // The ego then drives that vehicle's route from where SUMO departs it, at its speed, under its id.
  std::string sumo_id;
  std::string sumo_id_key = "ego.sumo_id";  // how errors name it (--ego-id when it came from the command line)
  model::VehicleParams vehicle;
  DriverParams driver;
  model::PlantMismatch plant;  // the real vehicle vs the planner's model; none by default
  // Junctions: red lights, yield and stop signs hold the ego at the stop line (every driver but `sumo`,
  // whose own junction model decides).
  driver::RightOfWayParams right_of_way;
};

enum class EventAction {
  kSetSpeed,    // cruise at speed_mps from now on (its car-following model still keeps it safe)
  kStop,        // brake to standstill at decel_mps2 and hold
  kResume,      // release a stop: back to the last cruise speed
  kChangeLane,  // change to lane `lane`
  kRemove,      // leaves the simulation (as if SUMO had removed it)
  kTeleport,    // jumps to lane `lane` at arc length s_m, keeping its speed
};

struct OvEvent {
  double t_s = 0.0;
  EventAction action = EventAction::kSetSpeed;
  double speed_mps = 0.0;   // kSetSpeed
  double decel_mps2 = 0.0;  // kStop
  int lane = 0;             // kChangeLane, kTeleport
  double duration_s = 3.0;  // kChangeLane: how long SUMO holds the requested lane
  double s_m = 0.0;         // kTeleport: arc length along the circuit's reference line
};

// Ranges that the YAML keys and the command line's overrides share.
inline constexpr double kMaxDurationS = 86400.0;       // duration_s, --duration: a day of simulated time
inline constexpr std::uint64_t kMaxSeed = 2147483647;  // seed, --seed: SUMO's --seed is a signed 32-bit int

// Faults injected into a run, to show how it copes (see README, "Faults").
enum class FaultKind {
  kRemoveEgo,      // the ego disappears from SUMO: the run must stop with exit code 3
  kSumoError,      // a libsumo call fails: the run must stop with exit code 3
  kPlannerSilent,  // the planner returns no trajectory from t_s for duration_s: the loop falls back
  kNmpcFail,       // every NMPC solve fails from t_s for duration_s: the tracker falls back
  kNmpcSlow,       // every NMPC solve from t_s for duration_s burns twice its CPU cap per Ipopt iteration:
                   // in real-time mode the tracker falls back, in deterministic mode nothing changes
};

// The one table of fault kinds: the name in YAML and in metrics.json's incidents, and whether the fault
// lasts (takes duration_s).
struct FaultKindInfo {
  std::string_view name;
  FaultKind kind;
  bool has_duration;
};
inline constexpr std::array<FaultKindInfo, 5> kFaultKinds = {{
    {"remove_ego", FaultKind::kRemoveEgo, false},
    {"sumo_error", FaultKind::kSumoError, false},
    {"planner_silent", FaultKind::kPlannerSilent, true},
    {"nmpc_fail", FaultKind::kNmpcFail, true},
    {"nmpc_slow", FaultKind::kNmpcSlow, true},
}};
inline const FaultKindInfo& faultKindInfo(FaultKind kind) {
  for (const FaultKindInfo& k : kFaultKinds) {
    if (k.kind == kind) return k;
  }
  return kFaultKinds.front();
}

struct Fault {
  double t_s = 0.0;
  FaultKind kind = FaultKind::kSumoError;
  double duration_s = 0.0;  // the kinds that last (FaultKindInfo::has_duration)
};

struct OvType {
  double length_m = 4.5;
  double width_m = 1.8;
  double max_speed_mps = 20.0;
  double accel_mps2 = 2.6;
  double decel_mps2 = 4.5;
  double min_gap_m = 2.5;
  double sigma = 0.0;              // SUMO driver imperfection (Krauss sigma), 0 = deterministic
  bool sumo_lane_changes = false;  // let SUMO's own lane-change model act (else only scheduled changes)
};

struct OvSpec {
  std::string id;
  OvType type;
  Placement start;
  std::vector<OvEvent> events;  // sorted by t_s
};

struct Expectations {
  std::optional<bool> no_collision;
  std::optional<bool> no_road_departure;
  std::optional<bool> arrive;            // the ego reaches the end of its (open) route before duration_s
  std::optional<double> min_distance_m;  // ego progress along the road at the end
  std::optional<double> min_gap_m;       // smallest box-to-box distance ego-OV over the run
  std::optional<double> min_mean_speed_mps;
  std::optional<int> min_lane_changes;
  std::optional<int> max_lane_changes;
};

// SUMO's own traffic (key `sumo`): what SUMO loads besides the net. Its vehicles (flows, vTypes,
// vTypeDistributions, routes) drive by SUMO's models; the ego sees them within its sensing range.
struct SumoInputs {
  std::filesystem::path config;                   // a .sumocfg: its route and additional files, its other options
  std::vector<std::filesystem::path> routes;      // SUMO's --route-files (replacing the config's)
  std::vector<std::filesystem::path> additional;  // SUMO's --additional-files (replacing the config's)
  bool empty() const { return config.empty() && routes.empty() && additional.empty(); }
  // Scheduled events for vehicles of that demand, by SUMO's id (a flow's vehicles are "<flow id>.<n>"): only
  // `id` and `events` of an OvSpec are used; an event finds its vehicle only while it is in the simulation.
  std::vector<OvSpec> vehicles;
};

struct Scenario {
  std::string name;
  std::filesystem::path file;       // where it was loaded from ("<embedded>/..." for the built-in one)
  std::filesystem::path net;        // resolved path of the .net.xml
  std::vector<std::string> route;   // edges of the road in driving order; empty = follow the links
  std::string route_key = "route";  // how errors name it (--ego-route when it came from the command line)
  // Instead of `route`: its first and last edge, with SUMO finding the edges between (both or neither).
  std::string route_from;
  std::string route_to;
  int preferred_lane = 1;             // lane index the ego prefers (the inner lane of the circuit)
  bool preferred_lane_given = false;  // set in the file; if not, a road of one lane makes the default 0
  bool ego_lane_given = true;  // false for --ego-route: the ego starts on the rightmost lane there is at its start
  double duration_s = 60.0;
  double step_s = 0.025;
  std::uint64_t seed = 1;
  EgoSpec ego;
  std::vector<OvSpec> ovs;
  SumoInputs sumo;
  Expectations expectations;
  std::vector<Fault> faults;  // sorted by t_s
};

}  // namespace pfdrive::scenario
