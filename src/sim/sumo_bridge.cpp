#include "sim/sumo_bridge.hpp"

#include <libsumo/libsumo.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "common/errors.hpp"

namespace pfdrive::sim {

namespace {

constexpr const char* kEgoType = "pfdrive_ego_type";
constexpr double kRadToDeg = 180.0 / M_PI;
// Laps of the ego's route; it is renewed every lap because long routes make moveToXY slow.
constexpr int kEgoRouteLaps = 3;
// laneChangeMode: no lane change of SUMO's own, TraCI requests done when safe (bits 8-9 = 2).
constexpr int kLaneChangeOnlyRequested = 512;
constexpr int kLaneChangeSumoDefault = 1621;

// Runs a libsumo call and turns its exceptions into SimulatorError with context.
template <typename F>
auto sumoCall(const std::string& what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const libsumo::TraCIException& e) {
    throw SimulatorError("SUMO: " + what + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw SimulatorError("SUMO: " + what + ": " + e.what());
  }
}

// SUMO's navigational angle: degrees, 0 = north, clockwise.
double toNavigationalDeg(double yaw_rad) { return 90.0 - yaw_rad * kRadToDeg; }
double fromNavigationalDeg(double angle_deg) { return geometry::wrapAngle((90.0 - angle_deg) / kRadToDeg); }

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6f", v);
  return buf;
}

// The circuit rotated to start at `first` and repeated `laps` times.
std::vector<std::string> lapsFrom(const std::vector<std::string>& circuit, int first, int laps) {
  std::vector<std::string> out;
  const int n = static_cast<int>(circuit.size());
  out.reserve(static_cast<std::size_t>(n * laps));
  for (int i = 0; i < n * laps; ++i) {
    out.push_back(circuit[static_cast<std::size_t>((first + i) % n)]);
  }
  return out;
}

}  // namespace

geometry::OrientedBox OvObservation::box() const {
  return {centre, heading_rad, 0.5 * length_m, 0.5 * width_m};
}

SumoBridge::SumoBridge(const SumoOptions& options) : step_s_(options.step_s) {
  if (std::getenv("SUMO_HOME") == nullptr) {
    setenv("SUMO_HOME", PFDRIVE_SUMO_HOME, 0);
  }
  if (!std::filesystem::is_regular_file(options.net)) {
    throw InputError(options.net_display + ": net file not found: " + options.net.string());
  }
  std::vector<std::string> cmd = {"sumo",
                                  "--net-file", options.net.string(),
                                  "--step-length", num(options.step_s),
                                  "--seed", std::to_string(options.seed),
                                  "--collision.action", "warn",
                                  "--collision.mingap-factor", "0",
                                  "--time-to-teleport", "-1",
                                  "--no-warnings", "true",
                                  "--no-step-log", "true",
                                  "--duration-log.disable", "true",
                                  "--xml-validation", "never",
                                  "--xml-validation.net", "never"};
  if (!options.fcd_output.empty()) {
    cmd.insert(cmd.end(), {"--fcd-output", options.fcd_output.string()});
  }
  if (!options.ssm_output.empty()) {
    cmd.insert(cmd.end(), {"--device.ssm.explicit", kEgoId, "--device.ssm.file", options.ssm_output.string(),
                           "--device.ssm.measures", "TTC DRAC PET", "--device.ssm.trajectories", "false"});
  }
  if (!options.log_file.empty()) {
    cmd.insert(cmd.end(), {"--log", options.log_file.string()});
  }
  try {
    libsumo::Simulation::start(cmd);
  } catch (const std::exception& e) {
    throw InputError(options.net_display + ": SUMO cannot load the net " + options.net.string() + ": " +
                     e.what());
  }
  if (!libsumo::Simulation::isLoaded()) {
    throw InputError(options.net_display + ": SUMO cannot load the net " + options.net.string());
  }
}

void SumoBridge::close() {
  if (!open_) return;
  open_ = false;
  try {
    libsumo::Simulation::close();
  } catch (...) {
    // Closing never throws; a half-started SUMO has nothing left to flush.
  }
}

SumoBridge::~SumoBridge() { close(); }

std::vector<std::string> SumoBridge::circuitEdges(const std::vector<std::string>& route,
                                                  const std::string& key) const {
  std::vector<std::string> all = sumoCall("Edge.getIDList", [] { return libsumo::Edge::getIDList(); });
  std::erase_if(all, [](const std::string& e) { return !e.empty() && e[0] == ':'; });
  if (all.empty()) {
    throw InputError(key + ": the net has no edges");
  }
  if (!route.empty()) {
    for (std::size_t i = 0; i < route.size(); ++i) {
      if (std::find(all.begin(), all.end(), route[i]) == all.end()) {
        throw InputError(key + "[" + std::to_string(i) + "]: edge \"" + route[i] + "\" is not in the net");
      }
    }
    return route;
  }
  // Follow lane 0's first link from the first edge until the chain closes or ends.
  std::vector<std::string> chain = {all.front()};
  for (std::size_t guard = 0; guard < all.size(); ++guard) {
    const std::string lane = chain.back() + "_0";
    const auto links = sumoCall("Lane.getLinks", [&] { return libsumo::Lane::getLinks(lane); });
    if (links.empty()) {
      break;
    }
    const std::string next = sumoCall("Lane.getEdgeID", [&] { return libsumo::Lane::getEdgeID(links.front().approachedLane); });
    if (next == chain.front()) {
      break;
    }
    if (std::find(chain.begin(), chain.end(), next) != chain.end()) {
      throw InputError(key + ": the net's edges do not form a simple chain from \"" + chain.front() + "\"");
    }
    chain.push_back(next);
  }
  return chain;
}

road::Road SumoBridge::buildRoad(const std::vector<std::string>& edges) {
  std::vector<road::EdgeShape> shapes;
  for (const std::string& edge : edges) {
    road::EdgeShape es;
    es.id = edge;
    const int lanes = sumoCall("Edge.getLaneNumber", [&] { return libsumo::Edge::getLaneNumber(edge); });
    for (int i = 0; i < lanes; ++i) {
      const std::string lane = edge + "_" + std::to_string(i);
      road::LaneShape ls;
      ls.width_m = sumoCall("Lane.getWidth", [&] { return libsumo::Lane::getWidth(lane); });
      for (const auto& p : sumoCall("Lane.getShape", [&] { return libsumo::Lane::getShape(lane).value; })) {
        ls.centre.emplace_back(p.x, p.y);
      }
      if (i == 0) {
        es.length_m = sumoCall("Lane.getLength", [&] { return libsumo::Lane::getLength(lane); });
      }
      es.lanes.push_back(std::move(ls));
    }
    shapes.push_back(std::move(es));
  }
  // Closed when the last edge leads into the first.
  bool closed = false;
  const auto links = sumoCall("Lane.getLinks", [&] { return libsumo::Lane::getLinks(edges.back() + "_0"); });
  for (const auto& link : links) {
    if (sumoCall("Lane.getEdgeID", [&] { return libsumo::Lane::getEdgeID(link.approachedLane); }) == edges.front()) {
      closed = true;
    }
  }
  try {
    road::Road road(std::move(shapes), closed);
    circuit_ = edges;
    return road;
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("net: ") + e.what());
  }
}

void SumoBridge::addOvs(const road::Road& road, const std::vector<scenario::OvSpec>& ovs, double duration_s) {
  for (const scenario::OvSpec& ov : ovs) {
    const std::string type = "pfdrive_type_" + ov.id;
    const scenario::OvType& t = ov.type;
    sumoCall("adding the type of " + ov.id, [&] {
      libsumo::VehicleType::copy("DEFAULT_VEHTYPE", type);
      libsumo::VehicleType::setLength(type, t.length_m);
      libsumo::VehicleType::setWidth(type, t.width_m);
      libsumo::VehicleType::setMaxSpeed(type, t.max_speed_mps);
      libsumo::VehicleType::setAccel(type, t.accel_mps2);
      libsumo::VehicleType::setDecel(type, t.decel_mps2);
      libsumo::VehicleType::setEmergencyDecel(type, std::max(9.0, t.decel_mps2));
      libsumo::VehicleType::setMinGap(type, t.min_gap_m);
      libsumo::VehicleType::setImperfection(type, t.sigma);
      libsumo::VehicleType::setSpeedFactor(type, 1.0);
      libsumo::VehicleType::setSpeedDeviation(type, 0.0);
    });
    // SUMO's depart position is the front bumper; our s_m is the body centre.
    const road::EdgePosition ep = road.edgePositionAt(road.wrap(ov.start.s_m + 0.5 * t.length_m));
    const int laps = static_cast<int>(std::ceil(duration_s * t.max_speed_mps / road.length())) + 2;
    const std::string route = "pfdrive_route_" + ov.id;
    sumoCall("adding " + ov.id, [&] {
      libsumo::Route::add(route, lapsFrom(circuit_, ep.edge, laps));
      libsumo::Vehicle::add(ov.id, route, type, "now", std::to_string(ov.start.lane), num(ep.pos_m),
                            num(ov.start.speed_mps));
      libsumo::Vehicle::setMaxSpeed(ov.id, std::max(ov.start.speed_mps, 0.0));
      libsumo::Vehicle::setLaneChangeMode(ov.id, t.sumo_lane_changes ? kLaneChangeSumoDefault
                                                                     : kLaneChangeOnlyRequested);
    });
    ov_cache_.push_back({ov.id, {t.length_m, t.width_m}});
    ov_cruise_speed_.push_back({ov.id, ov.start.speed_mps});
  }
}

void SumoBridge::addEgo(const road::Road& road, const model::State& x, const model::VehicleGeometry& g) {
  const geometry::Vec2 heading(std::cos(x[model::kPsi]), std::sin(x[model::kPsi]));
  const geometry::Vec2 front = x.head<2>() + g.frontOffset() * heading;
  const road::FrenetPoint f = road.toFrenet(front);
  const road::EdgePosition ep = road.edgePositionAt(f.s);
  ego_route_edge_ = ep.edge;
  ego_route_ = lapsFrom(circuit_, ep.edge, kEgoRouteLaps);
  sumoCall("adding the ego", [&] {
    libsumo::VehicleType::copy("DEFAULT_VEHTYPE", kEgoType);
    libsumo::VehicleType::setLength(kEgoType, g.length_m);
    libsumo::VehicleType::setWidth(kEgoType, g.width_m);
    libsumo::VehicleType::setMinGap(kEgoType, 0.0);
    libsumo::VehicleType::setColor(kEgoType, libsumo::TraCIColor(255, 0, 0, 255));
    libsumo::Route::add("pfdrive_route_ego", ego_route_);
    libsumo::Vehicle::add(kEgoId, "pfdrive_route_ego", kEgoType, "now",
                          std::to_string(std::max(0, road.nearestLane(f.d))), num(ep.pos_m),
                          num(x[model::kVx]));
    libsumo::Vehicle::setSpeedMode(kEgoId, 0);
    libsumo::Vehicle::setLaneChangeMode(kEgoId, 0);
  });
  // Insertion is delayed silently while the spot is blocked; a moveToXY before the next step forces it.
  placeEgo(road, x, g);
}

void SumoBridge::extendEgoRoute(int current_edge_index) {
  if (current_edge_index == ego_route_edge_) {
    return;
  }
  const int n = static_cast<int>(circuit_.size());
  // How far along the current route the ego is, in edges.
  const int start = static_cast<int>(std::find(circuit_.begin(), circuit_.end(), ego_route_.front()) -
                                     circuit_.begin());
  const int passed = ((current_edge_index - start) % n + n) % n;
  ego_route_edge_ = current_edge_index;
  if (passed == 0) {
    // A full lap since the route was set: renew it from the current edge.
    ego_route_ = lapsFrom(circuit_, current_edge_index, kEgoRouteLaps);
    try {
      libsumo::Vehicle::setRoute(kEgoId, ego_route_);
    } catch (const libsumo::TraCIException&) {
      // The route still holds two more laps; the next edge change tries again.
    }
  }
}

void SumoBridge::placeEgo(const road::Road& road, const model::State& x, const model::VehicleGeometry& g) {
  if (!x.allFinite()) {
    throw SimulatorError("the ego state is not finite; refusing to hand it to SUMO");
  }
  const geometry::Vec2 heading(std::cos(x[model::kPsi]), std::sin(x[model::kPsi]));
  const geometry::Vec2 front = x.head<2>() + g.frontOffset() * heading;
  const road::FrenetPoint f = road.toFrenet(front);
  const int edge = road.edgeAt(f.s);
  extendEgoRoute(edge);
  const int lane = std::clamp(road.nearestLane(f.d), 0, road.laneCount() - 1);
  // keepRoute 3: stay on the route, keep the exact lateral position.
  sumoCall("moveToXY(ego)", [&] {
    libsumo::Vehicle::moveToXY(kEgoId, circuit_[static_cast<std::size_t>(edge)], lane, front.x(), front.y(),
                               toNavigationalDeg(x[model::kPsi]), 3);
  });
}

bool SumoBridge::applyEvent(const road::Road& road, const scenario::OvSpec& ov, const scenario::OvEvent& event) {
  if (!present(ov.id)) {
    return false;
  }
  auto cruise = std::find_if(ov_cruise_speed_.begin(), ov_cruise_speed_.end(),
                             [&](const auto& p) { return p.first == ov.id; });
  sumoCall("event of " + ov.id, [&] {
    switch (event.action) {
      case scenario::EventAction::kSetSpeed:
        libsumo::Vehicle::setMaxSpeed(ov.id, event.speed_mps);
        if (cruise != ov_cruise_speed_.end()) {
          cruise->second = event.speed_mps;
        }
        break;
      case scenario::EventAction::kStop:
        // setSpeed(0) brakes at the vehicle's decel and holds; the decel is the event's.
        libsumo::Vehicle::setDecel(ov.id, event.decel_mps2);
        libsumo::Vehicle::setSpeed(ov.id, 0.0);
        break;
      case scenario::EventAction::kResume:
        libsumo::Vehicle::setDecel(ov.id, ov.type.decel_mps2);
        libsumo::Vehicle::setSpeed(ov.id, -1.0);
        break;
      case scenario::EventAction::kChangeLane:
        libsumo::Vehicle::changeLane(ov.id, event.lane, event.duration_s);
        break;
      case scenario::EventAction::kRemove:
        libsumo::Vehicle::remove(ov.id);
        break;
      case scenario::EventAction::kTeleport: {
        // Like addOvs: SUMO's position is the front bumper, s_m the body centre.
        const road::EdgePosition ep = road.edgePositionAt(road.wrap(event.s_m + 0.5 * ov.type.length_m));
        libsumo::Vehicle::moveTo(ov.id, circuit_[ep.edge] + "_" + std::to_string(event.lane), ep.pos_m);
        break;
      }
    }
  });
  return true;
}

void SumoBridge::removeEgo() {
  sumoCall("removing the ego", [] { libsumo::Vehicle::remove(kEgoId); });
}

void SumoBridge::raiseError() {
  sumoCall("injected fault", [] { libsumo::Vehicle::getSpeed("pfdrive_no_such_vehicle"); });
}

void SumoBridge::step() {
  sumoCall("simulation step", [] { libsumo::Simulation::step(); });
  const auto ids = sumoCall("Vehicle.getIDList", [] { return libsumo::Vehicle::getIDList(); });
  present_ = std::set<std::string>(ids.begin(), ids.end());
  last_collisions_.clear();
  for (const auto& c : sumoCall("getCollisions", [] { return libsumo::Simulation::getCollisions(); })) {
    if (c.collider == kEgoId) {
      last_collisions_.push_back(c.victim);
    } else if (c.victim == kEgoId) {
      last_collisions_.push_back(c.collider);
    }
  }
}

double SumoBridge::time() const { return libsumo::Simulation::getTime(); }

std::vector<OvObservation> SumoBridge::readOvs() const {
  std::vector<OvObservation> out;
  out.reserve(ov_cache_.size());
  for (const auto& [id, cache] : ov_cache_) {
    if (!present(id)) {
      continue;
    }
    OvObservation o;
    o.id = id;
    o.length_m = cache.length_m;
    o.width_m = cache.width_m;
    sumoCall("reading " + id, [&] {
      const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition(id);
      o.heading_rad = fromNavigationalDeg(libsumo::Vehicle::getAngle(id));
      o.speed_mps = libsumo::Vehicle::getSpeed(id);
      o.lane = libsumo::Vehicle::getLaneIndex(id);
      // SUMO's position is the front-bumper centre.
      o.centre = geometry::Vec2(p.x, p.y) -
                 0.5 * cache.length_m * geometry::Vec2(std::cos(o.heading_rad), std::sin(o.heading_rad));
    });
    out.push_back(o);
  }
  return out;
}

std::vector<std::string> SumoBridge::egoCollisions() const { return last_collisions_; }

bool SumoBridge::egoPresent() const { return present(kEgoId); }

bool SumoBridge::present(const std::string& id) const { return present_.count(id) > 0; }

}  // namespace pfdrive::sim
