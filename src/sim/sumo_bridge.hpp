#pragma once
// The SUMO bridge: the only code that includes libsumo. It starts SUMO headless, reads the net's lane
// shapes into a road::Road, inserts the OVs and plays their scheduled events, inserts the ego and places it
// every step from the plant's state, and reads every OV's pose, speed and lane every step.
// libsumo errors are converted here into SimulatorError (or InputError for a net SUMO cannot load).
// libsumo is one global simulation per process and not thread-safe: one SumoBridge at a time.
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "geometry/box.hpp"
#include "model/vehicle_model.hpp"
#include "road/road.hpp"
#include "scenario/scenario.hpp"

namespace pfdrive::sim {

struct SumoOptions {
  std::filesystem::path net;
  std::string net_display;          // how the net is named in error messages (scenario file + key)
  double step_s = 0.025;
  std::uint64_t seed = 1;
  std::filesystem::path fcd_output;  // empty: none
  std::filesystem::path log_file;    // SUMO's own messages; empty: none
  std::filesystem::path ssm_output;  // SUMO's SSM device on the ego (TTC, DRAC, PET); empty: none
};

// One OV as read from SUMO at the current step.
struct OvObservation {
  std::string id;
  geometry::Vec2 centre = geometry::Vec2::Zero();  // body-box centre, world frame [m]
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  int lane = -1;                                   // SUMO lane index, -1 when not on a lane
  double length_m = 0.0;
  double width_m = 0.0;

  geometry::OrientedBox box() const;
};

class SumoBridge {
 public:
  // Starts SUMO on the net. Throws InputError when SUMO cannot load the net, SimulatorError otherwise.
  explicit SumoBridge(const SumoOptions& options);
  ~SumoBridge();
  // Ends the simulation and flushes SUMO's outputs (fcd.xml, ssm.xml); the destructor does it otherwise.
  void close();
  SumoBridge(const SumoBridge&) = delete;
  SumoBridge& operator=(const SumoBridge&) = delete;

  // The circuit's edges in driving order: `route` when given (each must exist), else found by following
  // lane 0's links from the first edge until it closes (or ends). Throws InputError naming `key`.
  std::vector<std::string> circuitEdges(const std::vector<std::string>& route, const std::string& key) const;
  // Lane shapes of the chain; closed when the last edge leads into the first. The chain becomes the
  // circuit the vehicles' routes go round.
  road::Road buildRoad(const std::vector<std::string>& edges);

  // Inserts the OVs at their starts (inserted by the next step()).
  void addOvs(const road::Road& road, const std::vector<scenario::OvSpec>& ovs, double duration_s);
  // Inserts the ego at state x (rear-axle reference) and forces it in place.
  void addEgo(const road::Road& road, const model::State& x, const model::VehicleGeometry& g);
  // Moves the ego to x for the next step (front-bumper point, navigational angle); keeps its route short.
  void placeEgo(const road::Road& road, const model::State& x, const model::VehicleGeometry& g);

  // Applies one scheduled event to an OV now. Returns false when the OV is not in the simulation.
  bool applyEvent(const road::Road& road, const scenario::OvSpec& ov, const scenario::OvEvent& event);
  // Injected faults: the ego leaves SUMO; a libsumo call fails (throws SimulatorError).
  void removeEgo();
  void raiseError();

  void step();
  double time() const;  // SUMO's simulation time [s]

  // Every OV currently in the simulation (ids in a stable order).
  std::vector<OvObservation> readOvs() const;
  // OV ids SUMO reported in a collision with the ego during the last step.
  std::vector<std::string> egoCollisions() const;
  // False when SUMO no longer has the ego.
  bool egoPresent() const;

  static constexpr const char* kEgoId = "ego";

 private:
  struct OvCache {
    double length_m = 0.0;
    double width_m = 0.0;
  };
  std::vector<std::string> circuit_;
  std::vector<std::string> ego_route_;
  int ego_route_edge_ = 0;  // index into circuit_ of the ego's current edge
  double step_s_ = 0.025;
  bool open_ = true;
  std::set<std::string> present_;  // vehicle ids SUMO had after the last step
  std::vector<std::string> last_collisions_;
  std::vector<std::pair<std::string, OvCache>> ov_cache_;
  std::vector<std::pair<std::string, double>> ov_cruise_speed_;
  void extendEgoRoute(int current_edge_index);
  bool present(const std::string& id) const;
};

}  // namespace pfdrive::sim
