#pragma once
// The SUMO bridge: the only code that talks to SUMO. It starts SUMO, reads the net's lane shapes into a
// road::Road, inserts the OVs and plays their scheduled events, inserts the ego and places it every step
// from the plant's state, and reads every OV's pose, speed and lane every step.
// Two back ends behind one interface, from one implementation (sumo_bridge_impl.hpp, a template over the
// API): headless SUMO in this process through libsumo (the default), or a sumo-gui process through libtraci
// (the same API over TraCI), which can also draw shapes for a live view.
// SUMO's errors are converted here into SimulatorError (or InputError for a net SUMO cannot load).
// SUMO is one global simulation per process and not thread-safe: one SumoBridge at a time.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "driver/right_of_way.hpp"
#include "geometry/box.hpp"
#include "model/vehicle_model.hpp"
#include "road/road.hpp"
#include "scenario/scenario.hpp"

namespace pfdrive::sim {

inline constexpr const char* kDefaultEgoId = "ego";

struct SumoOptions {
  std::filesystem::path net;
  std::string ego_id = kDefaultEgoId;  // SUMO's id of the ego: pfdrive's own, or a vehicle of the demand
  std::string net_display;             // how the net is named in error messages (scenario file + key)
  double step_s = 0.025;
  std::uint64_t seed = 1;
  std::filesystem::path fcd_output;  // empty: none
  std::filesystem::path log_file;    // SUMO's own messages; empty: none
  std::filesystem::path ssm_output;  // SUMO's SSM device on the ego (TTC, DRAC, PET); empty: none
  scenario::SumoInputs demand;       // SUMO's own traffic: a config, route and additional files
  std::string demand_display;        // how their key is named in error messages ("<scenario file>: sumo")
  bool gui = false;                  // run sumo-gui (needs an X display) instead of headless libsumo
  double gui_delay_ms = 0.0;         // sumo-gui's --delay: per simulated second [ms]
};

// An RGBA colour of a shape drawn in sumo-gui.
struct Colour {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Colour&, const Colour&) = default;
};

// One OV as read from SUMO at the current step.
struct OvObservation {
  std::string id;
  geometry::Vec2 centre = geometry::Vec2::Zero();  // body-box centre, world frame [m]
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  int lane = -1;               // SUMO lane index, -1 when not on a lane
  bool on_other_link = false;  // on a junction's internal lane that is not on the road's links
  double length_m = 0.0;
  double width_m = 0.0;
};

// From now on, the processes this one forks share which SUMO inputs the start's load check (below) has seen
// load: a bench's runs, forked from it, load a net that one of them has checked once, not twice. Without it
// each process checks for itself. Call it before forking, from the only thread.
void shareLoadChecks();

class SumoBridge {
 public:
  // Starts SUMO on the net: headless, or sumo-gui when options.gui. Throws InputError when SUMO cannot load
  // the net or --gui has no display, SimulatorError otherwise (sumo-gui missing, exited or not answering).
  static std::unique_ptr<SumoBridge> start(const SumoOptions& options);
  virtual ~SumoBridge() = default;
  SumoBridge(const SumoBridge&) = delete;
  SumoBridge& operator=(const SumoBridge&) = delete;

  // SUMO's id of the ego (SumoOptions::ego_id).
  virtual const std::string& egoId() const = 0;

  // Where SUMO departs the vehicle of its demand that the ego takes over.
  struct Departure {
    std::vector<std::string> route;  // its edges, from the one it departs on to its route's end
    int sim_lane = 0;                // SUMO's index of its lane
    double front_pos_m = 0.0;        // its front bumper along that lane [m]
    double speed_mps = 0.0;
  };
  // Steps SUMO until it departs the demand's vehicle egoId(); from then on that vehicle is the ego (addEgo
  // takes it over instead of inserting one). Throws InputError naming `key` when SUMO has no such vehicle left
  // to depart.
  virtual Departure awaitDeparture(const std::string& key) = 0;

  // Ends the simulation and flushes SUMO's outputs (fcd.xml, ssm.xml); the destructor does it otherwise.
  virtual void close() = 0;

  // The road's edges in driving order: `route` when given (each must exist), else found by following
  // lane 0's links from the first edge until it closes (or ends). Throws InputError naming `key`.
  // The edges SUMO's router finds from edge `from` to edge `to` for a passenger car; InputError naming `key`
  // when an edge is not in the net or no route joins them.
  virtual std::vector<std::string> findRoute(const std::string& from, const std::string& to,
                                             const std::string& key) const = 0;
  virtual std::vector<std::string> circuitEdges(const std::vector<std::string>& route,
                                                const std::string& key) const = 0;
  // Lane shapes of the chain; closed when the last edge leads into the first. The chain becomes the road the
  // vehicles' routes follow: round it in laps when it is closed, to its end when it is open.
  virtual road::Road buildRoad(const std::vector<std::string>& edges, const std::string& key) = 0;

  // Inserts the OVs at their starts (inserted by the next step()).
  virtual void addOvs(const road::Road& road, const std::vector<scenario::OvSpec>& ovs, double duration_s) = 0;
  // Inserts the ego at state x (rear-axle reference) and forces it in place; from the next step() on it sees the
  // vehicles within sensing_range_m (readTraffic).
  virtual void addEgo(const road::Road& road, const model::State& x, const model::VehicleGeometry& g,
                      double sensing_range_m) = 0;
  // True when a vehicle in SUMO covers the lane of the ego's start x from a metre behind its rear to a metre
  // ahead of its front: inserting the ego there now would be a collision at the start.
  virtual bool egoStartBlocked(const road::Road& road, const model::State& x,
                               const model::VehicleGeometry& g) const = 0;
  // Moves the ego to x for the next step (front-bumper point, navigational angle); keeps its route short.
  virtual void placeEgo(const road::Road& road, const model::State& x, const model::VehicleGeometry& g) = 0;
  // The `sumo` driver: after addEgo, SUMO's own models drive the ego (SUMO's speed and lane-change checks
  // on, the type and parameters of `params`); placeEgo is no longer called, readEgo says where SUMO has it.
  virtual void handEgoToSumo(const scenario::SumoDriverParams& params, const std::string& key) = 0;
  // The ego's rear-axle position, heading and speed as SUMO has them (x's steering angle is left as it is).
  virtual void readEgo(const road::Road& road, model::State& x, const model::VehicleGeometry& g) = 0;

  // The junctions on the ego's route within range_m ahead of its front bumper at reference arc length s_m,
  // nearest first (into `out`): for each, the link the route takes there from road lane `lane` (or from the
  // nearest lane of that edge that leads on), its state now, and for a link without priority the vehicles
  // that have right of way over it, on their incoming lanes and moving inside the junction.
  virtual void junctionsAhead(const road::Road& road, double s_m, int lane, double range_m,
                              std::vector<driver::JunctionApproach>& out) = 0;

  // Applies one scheduled event to an OV now. Returns false when the OV is not in the simulation.
  virtual bool applyEvent(const road::Road& road, const scenario::OvSpec& ov, const scenario::OvEvent& event) = 0;
  // Injected faults: the ego leaves SUMO; a call to SUMO fails (throws SimulatorError).
  virtual void removeEgo() = 0;
  virtual void raiseError() = 0;

  virtual void step() = 0;
  virtual double time() const = 0;  // SUMO's simulation time [s]

  // Every OV of the scenario currently in the simulation (ids in a stable order), into `out` (resized to their
  // number; its elements and their strings are reused, so a loop that keeps one vector allocates nothing per step).
  virtual void readOvs(std::vector<OvObservation>& out) const = 0;
  // Every vehicle but the ego within the ego's sensing range at the last step, the scenario's OVs and SUMO's own
  // traffic alike (sorted by id), into `out` as readOvs does. Its cost grows with the vehicles in range, not with
  // those in the network.
  virtual void readTraffic(std::vector<OvObservation>& out) const = 0;
  // OV ids SUMO reported in a collision with the ego during the last step.
  virtual std::vector<std::string> egoCollisions() const = 0;
  // The vehicles that reached the end of their route during the last step (on an open road, and those an
  // event removed), and left the simulation.
  virtual const std::vector<std::string>& arrived() const = 0;
  // False when SUMO no longer has the ego.
  virtual bool egoPresent() const = 0;

  // The live view, sumo-gui only; headless these draw nothing. Shapes lie above the road (higher layers
  // on top) and are replaced by id: drawing `id` again moves it.
  virtual bool hasGui() const { return false; }
  // A polyline through `points` (world frame [m]), `width_m` wide.
  virtual void drawLine(const std::string& /*id*/, const std::vector<geometry::Vec2>& /*points*/, Colour /*c*/,
                        double /*width_m*/, int /*layer*/) {}
  // Dots of diameter `size_m` at `points`: the group's dots of the last call are moved, added or removed.
  virtual void drawPoints(const std::string& /*group*/, const std::vector<geometry::Vec2>& /*points*/, Colour /*c*/,
                          double /*size_m*/, int /*layer*/) {}
  // Asks sumo-gui for a PNG of its view; it is written during the next step().
  virtual void screenshot(const std::filesystem::path& /*png*/) {}

 protected:
  SumoBridge() = default;
};

}  // namespace pfdrive::sim
