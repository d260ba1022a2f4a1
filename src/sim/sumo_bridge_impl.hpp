#pragma once
// The SUMO bridge's one implementation, a template over the API: `Api` names the classes of libsumo or of
// libtraci (`using Simulation = libsumo::Simulation;` and so on), which share their signatures and data
// types, and has `static std::vector<std::string> collidedWith(id)`: the vehicles `id` collided with in the
// last step (the one query the two answer differently). Included only by src/sim, after <libsumo/libsumo.h> or
// <libsumo/libtraci.h> (one per file: the two headers cannot meet in one translation unit). Starting SUMO is left to
// the back end.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "common/errors.hpp"
#include "sim/sumo_bridge.hpp"

namespace pfdrive::sim {

namespace detail {

inline constexpr const char* kEgoType = "pfdrive_ego_type";
inline constexpr double kRadToDeg = 180.0 / M_PI;
// Laps of the ego's route; it is renewed every lap because long routes make moveToXY slow.
inline constexpr int kEgoRouteLaps = 3;
// laneChangeMode: no lane change of SUMO's own, TraCI requests done when safe (bits 8-9 = 2).
inline constexpr int kLaneChangeOnlyRequested = 512;
inline constexpr int kLaneChangeSumoDefault = 1621;

// The context of a failed SUMO call: a text, or a callable that builds it. A call made every step names
// itself with a literal or a lambda, so that no string is built unless the call fails.
template <typename What>
std::string describeCall(const What& what) {
  if constexpr (std::is_invocable_v<const What&>) {
    return what();
  } else {
    return std::string(what);
  }
}

// Runs a SUMO call and turns its exceptions into SimulatorError with context (see describeCall).
template <typename What, typename F>
auto sumoCall(const What& what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const libsumo::TraCIException& e) {
    throw SimulatorError("SUMO: " + describeCall(what) + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw SimulatorError("SUMO: " + describeCall(what) + ": " + e.what());
  }
}

// The body-box centre of a vehicle SUMO places by its front-bumper centre.
inline geometry::Vec2 bodyCentre(const libsumo::TraCIPosition& front, double heading_rad, double length_m) {
  return geometry::Vec2(front.x, front.y) -
         0.5 * length_m * geometry::Vec2(std::cos(heading_rad), std::sin(heading_rad));
}

// SUMO's navigational angle: degrees, 0 = north, clockwise.
inline double toNavigationalDeg(double yaw_rad) { return 90.0 - yaw_rad * kRadToDeg; }
inline double fromNavigationalDeg(double angle_deg) { return geometry::wrapAngle((90.0 - angle_deg) / kRadToDeg); }

inline std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6f", v);
  return buf;
}

// A vehicle's route from edge `first` of the road: a closed road's edges rotated to start there and repeated
// `laps` times; an open road's from there to its end.
inline std::vector<std::string> routeFrom(const std::vector<std::string>& road, bool closed, int first, int laps) {
  const int n = static_cast<int>(road.size());
  if (!closed) return {road.begin() + first, road.end()};
  std::vector<std::string> out;
  out.reserve(static_cast<std::size_t>(n * laps));
  for (int i = 0; i < n * laps; ++i) {
    out.push_back(road[static_cast<std::size_t>((first + i) % n)]);
  }
  return out;
}

// SUMO's command line after the binary's name: the net, the step, the seed and what every run sets.
std::vector<std::string> sumoArguments(const SumoOptions& options);

// The sumo-gui back end (sumo_bridge_gui.cpp): starts sumo-gui and connects through libtraci.
std::unique_ptr<SumoBridge> startGui(const SumoOptions& options);

}  // namespace detail

// The bridge over a SUMO that the back end has started already.
template <class Api>
class BridgeImpl : public SumoBridge {
 public:
  explicit BridgeImpl(std::string ego_id) : ego_id_(std::move(ego_id)) {}
  ~BridgeImpl() override { BridgeImpl::close(); }

  const std::string& egoId() const override { return ego_id_; }
  Departure awaitDeparture(const std::string& key) override;

  void close() override;
  std::vector<std::string> findRoute(const std::string& from, const std::string& to,
                                     const std::string& key) const override;
  std::vector<std::string> circuitEdges(const std::vector<std::string>& route, const std::string& key) const override;
  road::Road buildRoad(const std::vector<std::string>& edges, const std::string& key) override;
  void addOvs(const road::Road& road, const std::vector<scenario::OvSpec>& ovs, double duration_s) override;
  void addEgo(const road::Road& road, const model::State& x, const model::VehicleGeometry& g,
              double sensing_range_m) override;
  bool egoStartBlocked(const road::Road& road, const model::State& x, const model::VehicleGeometry& g) const override;
  void placeEgo(const road::Road& road, const model::State& x, const model::VehicleGeometry& g) override;
  void handEgoToSumo(const scenario::SumoDriverParams& params, const std::string& key) override;
  void readEgo(const road::Road& road, model::State& x, const model::VehicleGeometry& g) override;
  void junctionsAhead(const road::Road& road, double s_m, int lane, double range_m,
                      std::vector<driver::JunctionApproach>& out) override;
  bool applyEvent(const road::Road& road, const scenario::OvSpec& ov, const scenario::OvEvent& event) override;
  void removeEgo() override;
  void raiseError() override;
  void step() override;
  double time() const override;
  void readOvs(std::vector<OvObservation>& out) const override;
  void readTraffic(std::vector<OvObservation>& out) const override;
  std::vector<std::string> egoCollisions() const override;
  const std::vector<std::string>& arrived() const override { return arrived_; }
  bool egoPresent() const override;

 private:
  struct OvCache {
    double length_m = 0.0;
    double width_m = 0.0;
  };
  std::string ego_id_;
  bool taken_over_ = false;           // the ego is a vehicle of SUMO's demand (awaitDeparture), not one pfdrive added
  std::vector<std::string> circuit_;  // the road's edges in driving order
  // Per edge of circuit_: SUMO's lane index -> road lane (-1: a lane the ego may not use).
  std::vector<std::vector<int>> road_lane_of_sim_;
  std::unordered_map<std::string, int> edge_index_;  // index into circuit_ by edge id
  bool closed_ = true;                               // the road is a circuit: routes go round it in laps
  std::vector<std::string> ego_route_;
  int ego_route_edge_ = 0;  // index into circuit_ of the ego's current edge
  bool open_ = true;
  // The vehicles SUMO has after the last step: those it departed, less those that arrived or were removed
  // (kept from SUMO's per-step lists, whose length is the step's traffic, not the network's).
  std::unordered_set<std::string> present_;
  std::vector<std::string> last_collisions_;
  std::vector<std::string> arrived_;  // vehicles that reached the end of their route in the last step
  std::vector<std::pair<std::string, OvCache>> ov_cache_;
  std::vector<std::pair<std::string, double>> ov_cruise_speed_;
  std::vector<std::pair<std::string, double>> stopped_decel_;  // vehicles held by a stop event: their own decel
  // The link from one of SUMO's lanes of the road's edge into the next edge, as the net has it (its state
  // changes; it is read each time).
  struct JunctionLink {
    std::string from_lane;
    std::string to_lane;
    std::string id;  // "<from_lane> -> <to_lane>"
    double length_m = 0.0;
    // The incoming lanes with right of way over it and, back to kFoeLookBackM from the junction, the lanes
    // (and junction lanes) that lead into them: a foe on one is (length - its position + beyond) away.
    struct FoeLane {
      std::string lane;
      double length_m = 0.0;
      double beyond_m = 0.0;  // from the lane's end to the junction's stop line
    };
    std::vector<FoeLane> foe_lanes;
    std::vector<std::string> internal_foes;  // junction lanes that cross this link
  };
  // How far back from a junction the foes on its incoming lanes are looked for: on a net of short edges
  // (OSM) the incoming lane alone is a few metres, and a foe on the edge before it arrives within seconds.
  static constexpr double kFoeLookBackM = 100.0;
  // SUMO's lanes by the lane each of their links leads into (with the junction lane it goes through),
  // made on first use.
  std::unordered_map<std::string, std::vector<std::pair<std::string, std::string>>> incoming_;
  bool incoming_known_ = false;
  const std::vector<std::pair<std::string, std::string>>& incomingLanes(const std::string& lane);
  void addFoeLanes(JunctionLink& link, const std::string& lane, double beyond_m, int depth);
  // Per edge of circuit_ and SUMO lane index: the lane's link into the next edge (none: no link), made on first use.
  std::vector<std::vector<std::optional<JunctionLink>>> junction_links_;
  std::set<std::string> road_links_;  // the internal edges of the links from each road edge into the next
  std::vector<std::vector<bool>> junction_links_known_;
  const JunctionLink* junctionLink(int edge, int sim_lane);
  void extendEgoRoute(int current_edge_index);
  // Where SUMO has the ego in state x: its front bumper (SUMO's position of a vehicle), the road's edge and
  // the position along it there, and SUMO's index of the lane it is nearest to.
  struct EgoPlace {
    geometry::Vec2 front = geometry::Vec2::Zero();
    road::EdgePosition at;
    int sim_lane = 0;
  };
  EgoPlace egoPlace(const road::Road& road, const model::State& x, const model::VehicleGeometry& g) const;
  // The road lane of SUMO's lane `sim_index` on edge `edge_id`; SUMO's index itself off the road's edges
  // (a junction's internal edge), where the two agree on every road of one lane count.
  int roadLane(const std::string& edge_id, int sim_index) const;
  // SUMO's index of road lane `lane` on the road's edge `edge`, or on the edge a vehicle is on.
  int simLane(const road::Road& road, int edge, int lane) const;
  int simLaneOfVehicle(const road::Road& road, const std::string& id, int lane) const;
  // Some lane of edge `from` links into edge `to`.
  bool leadsInto(const std::string& from, const std::string& to) const;
  bool present(const std::string& id) const;
};

template <class Api>
void BridgeImpl<Api>::close() {
  if (!open_) return;
  open_ = false;
  try {
    Api::Simulation::close();
  } catch (...) {
    // Closing never throws; a half-started SUMO has nothing left to flush.
  }
}

template <class Api>
std::vector<std::string> BridgeImpl<Api>::circuitEdges(const std::vector<std::string>& route,
                                                       const std::string& key) const {
  std::vector<std::string> all = detail::sumoCall("Edge.getIDList", [] { return Api::Edge::getIDList(); });
  std::erase_if(all, [](const std::string& e) { return !e.empty() && e[0] == ':'; });
  if (all.empty()) {
    throw InputError(key + ": the net has no edges");
  }
  if (!route.empty()) {
    for (std::size_t i = 0; i < route.size(); ++i) {
      if (std::find(all.begin(), all.end(), route[i]) == all.end()) {
        throw InputError(key + "[" + std::to_string(i) + "]: edge \"" + route[i] + "\" is not in the net");
      }
      if (i > 0 && !leadsInto(route[i - 1], route[i])) {
        throw InputError(key + "[" + std::to_string(i) + "]: edge \"" + route[i] + "\" does not follow \"" +
                         route[i - 1] + "\" (no lane of \"" + route[i - 1] + "\" leads into it)");
      }
    }
    return route;
  }
  // Follow lane 0's first link from the first edge until the chain closes or ends.
  std::vector<std::string> chain = {all.front()};
  for (std::size_t guard = 0; guard < all.size(); ++guard) {
    const std::string lane = chain.back() + "_0";
    const auto links = detail::sumoCall("Lane.getLinks", [&] { return Api::Lane::getLinks(lane); });
    if (links.empty()) {
      break;
    }
    const std::string next =
        detail::sumoCall("Lane.getEdgeID", [&] { return Api::Lane::getEdgeID(links.front().approachedLane); });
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

template <class Api>
std::vector<std::string> BridgeImpl<Api>::findRoute(const std::string& from, const std::string& to,
                                                    const std::string& key) const {
  const std::vector<std::string> all = detail::sumoCall("Edge.getIDList", [] { return Api::Edge::getIDList(); });
  for (const auto& [name, edge] : {std::pair<std::string, std::string>{"from", from}, {"to", to}}) {
    if (edge.empty() || edge[0] == ':' || std::find(all.begin(), all.end(), edge) == all.end()) {
      throw InputError(key + ": " + name + ": edge \"" + edge + "\" is not in the net");
    }
  }
  const libsumo::TraCIStage stage =
      detail::sumoCall("Simulation.findRoute", [&] { return Api::Simulation::findRoute(from, to, "DEFAULT_VEHTYPE"); });
  if (stage.edges.empty()) {
    throw InputError(key + ": SUMO finds no route from \"" + from + "\" to \"" + to + "\" for a passenger car");
  }
  return stage.edges;
}

template <class Api>
bool BridgeImpl<Api>::leadsInto(const std::string& from, const std::string& to) const {
  const int lanes = detail::sumoCall("Edge.getLaneNumber", [&] { return Api::Edge::getLaneNumber(from); });
  for (int i = 0; i < lanes; ++i) {
    const std::string lane = from + "_" + std::to_string(i);
    for (const auto& link : detail::sumoCall("Lane.getLinks", [&] { return Api::Lane::getLinks(lane); })) {
      if (detail::sumoCall("Lane.getEdgeID", [&] { return Api::Lane::getEdgeID(link.approachedLane); }) == to) {
        return true;
      }
    }
  }
  return false;
}

namespace detail {

// The ego is a passenger car: a lane whose permissions leave out that class (a sidewalk, a bus lane, a
// rail track) is no lane of its road.
template <class Api>
bool egoMayUse(const std::string& lane) {
  const auto has = [](const std::vector<std::string>& classes) {
    return std::find(classes.begin(), classes.end(), "passenger") != classes.end();
  };
  const std::vector<std::string> allowed = sumoCall("Lane.getAllowed", [&] { return Api::Lane::getAllowed(lane); });
  if (!allowed.empty()) return has(allowed);
  return !has(sumoCall("Lane.getDisallowed", [&] { return Api::Lane::getDisallowed(lane); }));
}

}  // namespace detail

template <class Api>
road::Road BridgeImpl<Api>::buildRoad(const std::vector<std::string>& edges, const std::string& key) {
  std::vector<road::EdgeShape> shapes;
  std::vector<int> sim_lanes;  // SUMO's lane count of each edge, the ego's lanes among them
  for (const std::string& edge : edges) {
    road::EdgeShape es;
    es.id = edge;
    const int lanes = detail::sumoCall("Edge.getLaneNumber", [&] { return Api::Edge::getLaneNumber(edge); });
    sim_lanes.push_back(lanes);
    for (int i = 0; i < lanes; ++i) {
      const std::string lane = edge + "_" + std::to_string(i);
      if (!detail::egoMayUse<Api>(lane)) continue;
      road::LaneShape ls;
      ls.width_m = detail::sumoCall("Lane.getWidth", [&] { return Api::Lane::getWidth(lane); });
      for (const auto& p : detail::sumoCall("Lane.getShape", [&] { return Api::Lane::getShape(lane).value; })) {
        ls.centre.emplace_back(p.x, p.y);
      }
      ls.sim_index = i;
      ls.max_speed_mps = detail::sumoCall("Lane.getMaxSpeed", [&] { return Api::Lane::getMaxSpeed(lane); });
      if (es.lanes.empty()) {
        es.length_m = detail::sumoCall("Lane.getLength", [&] { return Api::Lane::getLength(lane); });
      } else if (es.lanes.back().sim_index != i - 1) {
        throw InputError(key + ": edge \"" + edge + "\": lane " + std::to_string(es.lanes.back().sim_index + 1) +
                         " between lanes the ego may use is closed to passenger cars");
      }
      es.lanes.push_back(std::move(ls));
    }
    shapes.push_back(std::move(es));
  }
  // Closed when the last edge leads into the first.
  const bool closed = edges.size() > 1 && leadsInto(edges.back(), edges.front());
  // A lane continues where it links into a lane of the next edge that the ego may use (those are the next
  // shape's lanes): the route turns off the others (a straight-on lane where it turns left ends at the
  // junction). Which of them it links into lines the lanes up where their geometry cannot (road.cpp).
  std::set<std::string> links;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (!closed && e + 1 == edges.size()) break;
    const road::EdgeShape& next = shapes[(e + 1) % edges.size()];
    for (road::LaneShape& ls : shapes[e].lanes) {
      const std::string lane = edges[e] + "_" + std::to_string(ls.sim_index);
      for (const auto& link : detail::sumoCall("Lane.getLinks", [&] { return Api::Lane::getLinks(lane); })) {
        for (std::size_t j = 0; j < next.lanes.size(); ++j) {
          if (link.approachedLane == next.id + "_" + std::to_string(next.lanes[j].sim_index)) {
            ls.next_lanes.push_back(static_cast<int>(j));
            // Its internal lanes (one, or two where the junction has an internal stop), each on an internal
            // edge "<lane's edge>_<index>".
            std::string via = link.approachedInternal;
            for (int hop = 0; hop < 4 && !via.empty() && via.front() == ':'; ++hop) {
              links.insert(via.substr(0, via.rfind('_')));
              const auto onward = detail::sumoCall("Lane.getLinks", [&] { return Api::Lane::getLinks(via); });
              via = onward.empty() ? std::string() : onward.front().approachedLane;
            }
          }
        }
      }
      ls.continues = !ls.next_lanes.empty();
    }
  }
  try {
    road::Road road(std::move(shapes), closed);
    circuit_ = edges;
    closed_ = closed;
    road_links_ = std::move(links);
    junction_links_.clear();
    junction_links_known_.clear();
    road_lane_of_sim_.assign(edges.size(), {});
    edge_index_.clear();
    for (std::size_t e = 0; e < edges.size(); ++e) {
      edge_index_.emplace(edges[e], static_cast<int>(e));
      for (int i = 0; i < sim_lanes[e]; ++i) {
        road_lane_of_sim_[e].push_back(road.laneOfSimIndex(static_cast<int>(e), i));
      }
    }
    return road;
  } catch (const std::invalid_argument& e) {
    throw InputError(key + ": " + e.what());
  }
}

template <class Api>
void BridgeImpl<Api>::addOvs(const road::Road& road, const std::vector<scenario::OvSpec>& ovs, double duration_s) {
  for (const scenario::OvSpec& ov : ovs) {
    const std::string type = "pfdrive_type_" + ov.id;
    const scenario::OvType& t = ov.type;
    detail::sumoCall("adding the type of " + ov.id, [&] {
      Api::VehicleType::copy("DEFAULT_VEHTYPE", type);
      Api::VehicleType::setLength(type, t.length_m);
      Api::VehicleType::setWidth(type, t.width_m);
      Api::VehicleType::setMaxSpeed(type, t.max_speed_mps);
      Api::VehicleType::setAccel(type, t.accel_mps2);
      Api::VehicleType::setDecel(type, t.decel_mps2);
      Api::VehicleType::setEmergencyDecel(type, std::max(9.0, t.decel_mps2));
      Api::VehicleType::setMinGap(type, t.min_gap_m);
      Api::VehicleType::setImperfection(type, t.sigma);
      Api::VehicleType::setSpeedFactor(type, 1.0);
      Api::VehicleType::setSpeedDeviation(type, 0.0);
    });
    // SUMO's depart position is the front bumper; our s_m is the body centre.
    const road::EdgePosition ep = road.edgePositionAt(road.wrap(ov.start.s_m + 0.5 * t.length_m));
    const int laps = static_cast<int>(std::ceil(duration_s * t.max_speed_mps / road.length())) + 2;
    const std::string route = "pfdrive_route_" + ov.id;
    detail::sumoCall("adding " + ov.id, [&] {
      Api::Route::add(route, detail::routeFrom(circuit_, closed_, ep.edge, laps));
      Api::Vehicle::add(ov.id, route, type, "now", std::to_string(simLane(road, ep.edge, ov.start.lane)),
                        detail::num(ep.pos_m), detail::num(ov.start.speed_mps));
      Api::Vehicle::setMaxSpeed(ov.id, std::max(ov.start.speed_mps, 0.0));
      Api::Vehicle::setLaneChangeMode(
          ov.id, t.sumo_lane_changes ? detail::kLaneChangeSumoDefault : detail::kLaneChangeOnlyRequested);
    });
    ov_cache_.push_back({ov.id, {t.length_m, t.width_m}});
    ov_cruise_speed_.push_back({ov.id, ov.start.speed_mps});
  }
}

template <class Api>
void BridgeImpl<Api>::addEgo(const road::Road& road, const model::State& x, const model::VehicleGeometry& g,
                             double sensing_range_m) {
  const EgoPlace place = egoPlace(road, x, g);
  ego_route_edge_ = place.at.edge;
  ego_route_ = detail::routeFrom(circuit_, closed_, place.at.edge, detail::kEgoRouteLaps);
  detail::sumoCall("adding the ego", [&] {
    Api::VehicleType::copy("DEFAULT_VEHTYPE", detail::kEgoType);
    Api::VehicleType::setLength(detail::kEgoType, g.length_m);
    Api::VehicleType::setWidth(detail::kEgoType, g.width_m);
    Api::VehicleType::setMinGap(detail::kEgoType, 0.0);
    Api::VehicleType::setColor(detail::kEgoType, libsumo::TraCIColor(255, 0, 0, 255));
    if (taken_over_) {
      // The demand's vehicle, in SUMO already: the ego's size and colour, its own route on from here.
      Api::Vehicle::setType(ego_id_, detail::kEgoType);
      Api::Vehicle::setRoute(ego_id_, ego_route_);
    } else {
      Api::Route::add("pfdrive_route_ego", ego_route_);
      Api::Vehicle::add(ego_id_, "pfdrive_route_ego", detail::kEgoType, "now", std::to_string(place.sim_lane),
                        detail::num(place.at.pos_m), detail::num(x[model::kVx]));
    }
    Api::Vehicle::setSpeedMode(ego_id_, 0);
    Api::Vehicle::setLaneChangeMode(ego_id_, 0);
    // What the ego sees: SUMO finds the vehicles near it in its own spatial index, whatever the network holds.
    Api::Vehicle::subscribeContext(
        ego_id_, libsumo::CMD_GET_VEHICLE_VARIABLE, sensing_range_m,
        {libsumo::VAR_POSITION, libsumo::VAR_ANGLE, libsumo::VAR_SPEED, libsumo::VAR_LANE_INDEX, libsumo::VAR_ROAD_ID,
         libsumo::VAR_LENGTH, libsumo::VAR_WIDTH});
  });
  // Insertion is delayed silently while the spot is blocked; a moveToXY before the next step forces it.
  placeEgo(road, x, g);
}

template <class Api>
typename SumoBridge::Departure BridgeImpl<Api>::awaitDeparture(const std::string& key) {
  const std::string& id = ego_id_;
  while (!present(id)) {
    const int expected =
        detail::sumoCall("Simulation.getMinExpectedNumber", [] { return Api::Simulation::getMinExpectedNumber(); });
    if (expected == 0 || time() > scenario::kMaxDurationS) {
      char now[32];
      std::snprintf(now, sizeof(now), "%g", time());
      throw InputError(key + ": SUMO's demand departs no vehicle \"" + id + "\" (none is left to depart at t = " + now +
                       " s; a flow's vehicles are \"<flow id>.<n>\")");
    }
    step();
  }
  Departure d;
  detail::sumoCall("taking over " + id, [&] {
    const std::vector<std::string> route = Api::Vehicle::getRoute(id);
    const int index = std::clamp(Api::Vehicle::getRouteIndex(id), 0, static_cast<int>(route.size()) - 1);
    d.route.assign(route.begin() + index, route.end());
    d.sim_lane = Api::Vehicle::getLaneIndex(id);
    d.front_pos_m = Api::Vehicle::getLanePosition(id);
    d.speed_mps = Api::Vehicle::getSpeed(id);
  });
  taken_over_ = true;
  return d;
}

template <class Api>
bool BridgeImpl<Api>::egoStartBlocked(const road::Road& road, const model::State& x,
                                      const model::VehicleGeometry& g) const {
  constexpr double kClearM = 1.0;
  const EgoPlace place = egoPlace(road, x, g);
  const std::string lane = circuit_[static_cast<std::size_t>(place.at.edge)] + "_" + std::to_string(place.sim_lane);
  const double front = place.at.pos_m;
  return detail::sumoCall("checking the ego's start", [&] {
    for (const std::string& id : Api::Lane::getLastStepVehicleIDs(lane)) {
      if (id == ego_id_) continue;
      const double pos = Api::Vehicle::getLanePosition(id);  // its front bumper
      if (pos + kClearM >= front - g.length_m && pos - Api::Vehicle::getLength(id) - kClearM <= front) return true;
    }
    return false;
  });
}

template <class Api>
typename BridgeImpl<Api>::EgoPlace BridgeImpl<Api>::egoPlace(const road::Road& road, const model::State& x,
                                                             const model::VehicleGeometry& g) const {
  EgoPlace p;
  p.front = x.head<2>() + g.frontOffset() * geometry::Vec2(std::cos(x[model::kPsi]), std::sin(x[model::kPsi]));
  const road::FrenetPoint f = road.toFrenet(p.front);
  p.at = road.edgePositionAt(f.s);
  p.sim_lane = simLane(road, p.at.edge, road.nearestLane(f.s, f.d));
  return p;
}

template <class Api>
void BridgeImpl<Api>::extendEgoRoute(int current_edge_index) {
  if (!closed_ || current_edge_index == ego_route_edge_) {
    return;
  }
  const int n = static_cast<int>(circuit_.size());
  // How far along the current route the ego is, in edges.
  const int start =
      static_cast<int>(std::find(circuit_.begin(), circuit_.end(), ego_route_.front()) - circuit_.begin());
  const int passed = ((current_edge_index - start) % n + n) % n;
  ego_route_edge_ = current_edge_index;
  if (passed == 0) {
    // A full lap since the route was set: renew it from the current edge.
    ego_route_ = detail::routeFrom(circuit_, closed_, current_edge_index, detail::kEgoRouteLaps);
    try {
      Api::Vehicle::setRoute(ego_id_, ego_route_);
    } catch (const libsumo::TraCIException&) {
      // The route still holds two more laps; the next edge change tries again.
    }
  }
}

template <class Api>
void BridgeImpl<Api>::placeEgo(const road::Road& road, const model::State& x, const model::VehicleGeometry& g) {
  if (!x.allFinite()) {
    throw SimulatorError("the ego state is not finite; refusing to hand it to SUMO");
  }
  const EgoPlace place = egoPlace(road, x, g);
  extendEgoRoute(place.at.edge);
  // keepRoute 3: stay on the route, keep the exact lateral position.
  detail::sumoCall("moveToXY(ego)", [&] {
    Api::Vehicle::moveToXY(ego_id_, circuit_[static_cast<std::size_t>(place.at.edge)], place.sim_lane, place.front.x(),
                           place.front.y(), detail::toNavigationalDeg(x[model::kPsi]), 3);
    // Without a speed of its own (speed mode 0: exactly this one), SUMO would take the distance it finds between
    // the two positions along its lanes, which jumps at lane changes and edge ends and is off on curves. fcd.xml,
    // the SSM device and every follower's car following read the ego's true speed instead.
    Api::Vehicle::setSpeed(ego_id_, std::max(0.0, x[model::kVx]));
  });
}

template <class Api>
void BridgeImpl<Api>::handEgoToSumo(const scenario::SumoDriverParams& p, const std::string& key) {
  if (!p.type.empty()) {
    const std::vector<std::string> types =
        detail::sumoCall("VehicleType.getIDList", [] { return Api::VehicleType::getIDList(); });
    if (std::find(types.begin(), types.end(), p.type) == types.end()) {
      throw InputError(key + ".type: \"" + p.type + "\" is not a vType of the scenario's SUMO demand");
    }
  }
  detail::sumoCall("handing the ego to SUMO", [&] {
    if (!p.type.empty()) {
      // The demand's type with the ego's own size.
      const double length = Api::VehicleType::getLength(detail::kEgoType);
      const double width = Api::VehicleType::getWidth(detail::kEgoType);
      Api::VehicleType::copy(p.type, "pfdrive_sumo_ego");
      Api::VehicleType::setLength("pfdrive_sumo_ego", length);
      Api::VehicleType::setWidth("pfdrive_sumo_ego", width);
      Api::VehicleType::setColor("pfdrive_sumo_ego", libsumo::TraCIColor(255, 0, 0, 255));
      Api::Vehicle::setType(ego_id_, "pfdrive_sumo_ego");
    }
    const std::string type = p.type.empty() ? detail::kEgoType : "pfdrive_sumo_ego";
    Api::VehicleType::setMinGap(type, p.min_gap_m.value_or(2.5));
    if (p.accel_mps2) Api::VehicleType::setAccel(type, *p.accel_mps2);
    if (p.decel_mps2) Api::VehicleType::setDecel(type, *p.decel_mps2);
    if (p.sigma) Api::VehicleType::setImperfection(type, *p.sigma);
    if (p.tau_s) Api::VehicleType::setTau(type, *p.tau_s);
    const std::pair<const char*, const std::optional<double>*> lc[] = {{"lcStrategic", &p.lc_strategic},
                                                                       {"lcCooperative", &p.lc_cooperative},
                                                                       {"lcSpeedGain", &p.lc_speed_gain},
                                                                       {"lcKeepRight", &p.lc_keep_right}};
    for (const auto& [name, value] : lc) {
      if (*value) Api::Vehicle::setParameter(ego_id_, std::string("laneChangeModel.") + name, detail::num(**value));
    }
    Api::Vehicle::setSpeedMode(ego_id_, 31);  // SUMO's defaults: every check on
    Api::Vehicle::setLaneChangeMode(ego_id_, detail::kLaneChangeSumoDefault);
    Api::Vehicle::setSpeed(ego_id_, -1.0);
  });
}

template <class Api>
void BridgeImpl<Api>::readEgo(const road::Road& road, model::State& x, const model::VehicleGeometry& g) {
  geometry::Vec2 front;  // SUMO's position of a vehicle is its front bumper
  detail::sumoCall("reading the ego", [&] {
    const libsumo::TraCIPosition p = Api::Vehicle::getPosition(ego_id_);
    const double psi = detail::fromNavigationalDeg(Api::Vehicle::getAngle(ego_id_));
    front = geometry::Vec2(p.x, p.y);
    x[model::kPX] = p.x - g.frontOffset() * std::cos(psi);
    x[model::kPY] = p.y - g.frontOffset() * std::sin(psi);
    x[model::kPsi] = psi;
    x[model::kVx] = Api::Vehicle::getSpeed(ego_id_);
  });
  extendEgoRoute(road.edgeAt(road.toFrenet(front).s));
}

template <class Api>
bool BridgeImpl<Api>::applyEvent(const road::Road& road, const scenario::OvSpec& ov, const scenario::OvEvent& event) {
  if (!present(ov.id)) {
    return false;
  }
  auto cruise =
      std::find_if(ov_cruise_speed_.begin(), ov_cruise_speed_.end(), [&](const auto& p) { return p.first == ov.id; });
  auto stopped =
      std::find_if(stopped_decel_.begin(), stopped_decel_.end(), [&](const auto& p) { return p.first == ov.id; });
  detail::sumoCall(
      [&] { return "event of " + ov.id; },
      [&] {
        switch (event.action) {
          case scenario::EventAction::kSetSpeed:
            Api::Vehicle::setMaxSpeed(ov.id, event.speed_mps);
            if (cruise != ov_cruise_speed_.end()) {
              cruise->second = event.speed_mps;
            }
            break;
          case scenario::EventAction::kStop:
            // setSpeed(0) brakes at the vehicle's decel and holds; the decel is the event's,
            // its own (its type's, SUMO's for a vehicle of the demand) comes back on resume.
            if (stopped == stopped_decel_.end()) {
              stopped_decel_.emplace_back(ov.id, Api::Vehicle::getDecel(ov.id));
            }
            Api::Vehicle::setDecel(ov.id, event.decel_mps2);
            Api::Vehicle::setSpeed(ov.id, 0.0);
            break;
          case scenario::EventAction::kResume:
            if (stopped != stopped_decel_.end()) {
              Api::Vehicle::setDecel(ov.id, stopped->second);
              stopped_decel_.erase(stopped);
            }
            Api::Vehicle::setSpeed(ov.id, -1.0);
            break;
          case scenario::EventAction::kChangeLane:
            Api::Vehicle::changeLane(ov.id, simLaneOfVehicle(road, ov.id, event.lane), event.duration_s);
            break;
          case scenario::EventAction::kRemove:
            Api::Vehicle::remove(ov.id);
            present_.erase(ov.id);  // SUMO lists a removed vehicle among the arrived ones only later
            break;
          case scenario::EventAction::kTeleport: {
            // Like addOvs: SUMO's position is the front bumper, s_m the body centre.
            const road::EdgePosition ep = road.edgePositionAt(road.wrap(event.s_m + 0.5 * ov.type.length_m));
            Api::Vehicle::moveTo(ov.id, circuit_[ep.edge] + "_" + std::to_string(simLane(road, ep.edge, event.lane)),
                                 ep.pos_m);
            break;
          }
        }
      });
  return true;
}

template <class Api>
void BridgeImpl<Api>::removeEgo() {
  // Its context subscription first: SUMO fails the next step on a subscription whose vehicle is gone.
  detail::sumoCall("removing the ego", [this] {
    Api::Vehicle::unsubscribeContext(ego_id_, libsumo::CMD_GET_VEHICLE_VARIABLE, 0.0);
    Api::Vehicle::remove(ego_id_);
  });
  present_.erase(ego_id_);
}

template <class Api>
void BridgeImpl<Api>::raiseError() {
  detail::sumoCall("injected fault", [] { Api::Vehicle::getSpeed("pfdrive_no_such_vehicle"); });
}

template <class Api>
void BridgeImpl<Api>::step() {
  detail::sumoCall("simulation step", [] { Api::Simulation::step(); });
  for (std::string& id :
       detail::sumoCall("Simulation.getDepartedIDList", [] { return Api::Simulation::getDepartedIDList(); })) {
    present_.insert(std::move(id));
  }
  last_collisions_ = detail::sumoCall("collisions", [this] { return Api::collidedWith(ego_id_); });
  arrived_ = detail::sumoCall("Simulation.getArrivedIDList", [] { return Api::Simulation::getArrivedIDList(); });
  for (const std::string& id : arrived_) present_.erase(id);
}

template <class Api>
double BridgeImpl<Api>::time() const {
  return Api::Simulation::getTime();
}

template <class Api>
void BridgeImpl<Api>::readOvs(std::vector<OvObservation>& out) const {
  std::size_t n = 0;
  for (const auto& entry : ov_cache_) {
    // Named references, not a structured binding: the lambdas below capture them (clang 14 refuses
    // capturing a binding).
    const std::string& id = entry.first;
    const OvCache& cache = entry.second;
    if (!present(id)) {
      continue;
    }
    if (n == out.size()) out.emplace_back();
    OvObservation& o = out[n++];
    o.id = id;
    o.length_m = cache.length_m;
    o.width_m = cache.width_m;
    detail::sumoCall([&] { return "reading " + id; },
                     [&] {
                       const libsumo::TraCIPosition p = Api::Vehicle::getPosition(id);
                       o.heading_rad = detail::fromNavigationalDeg(Api::Vehicle::getAngle(id));
                       o.speed_mps = Api::Vehicle::getSpeed(id);
                       o.lane = roadLane(Api::Vehicle::getRoadID(id), Api::Vehicle::getLaneIndex(id));
                       o.centre = detail::bodyCentre(p, o.heading_rad, cache.length_m);
                     });
  }
  out.resize(n);
}

namespace detail {

// One variable of a subscription's results; throws when SUMO did not deliver it as a T.
template <typename T>
const T& subscribed(const libsumo::TraCIResults& results, int variable) {
  const auto it = results.find(variable);
  const T* value = it == results.end() ? nullptr : dynamic_cast<const T*>(it->second.get());
  if (value == nullptr) {
    throw SimulatorError("SUMO: the ego's context subscription lacks variable " + std::to_string(variable));
  }
  return *value;
}

}  // namespace detail

template <class Api>
void BridgeImpl<Api>::readTraffic(std::vector<OvObservation>& out) const {
  const libsumo::SubscriptionResults seen = detail::sumoCall(
      "the ego's context subscription", [this] { return Api::Vehicle::getContextSubscriptionResults(ego_id_); });
  std::size_t n = 0;
  for (const auto& [id, results] : seen) {
    if (id == ego_id_) continue;
    if (n == out.size()) out.emplace_back();
    OvObservation& o = out[n++];
    o.id = id;
    const libsumo::TraCIPosition& p = detail::subscribed<libsumo::TraCIPosition>(results, libsumo::VAR_POSITION);
    o.heading_rad =
        detail::fromNavigationalDeg(detail::subscribed<libsumo::TraCIDouble>(results, libsumo::VAR_ANGLE).value);
    o.speed_mps = detail::subscribed<libsumo::TraCIDouble>(results, libsumo::VAR_SPEED).value;
    const std::string& edge = detail::subscribed<libsumo::TraCIString>(results, libsumo::VAR_ROAD_ID).value;
    o.lane = roadLane(edge, detail::subscribed<libsumo::TraCIInt>(results, libsumo::VAR_LANE_INDEX).value);
    o.on_other_link = !edge.empty() && edge.front() == ':' && road_links_.count(edge) == 0;
    o.length_m = detail::subscribed<libsumo::TraCIDouble>(results, libsumo::VAR_LENGTH).value;
    o.width_m = detail::subscribed<libsumo::TraCIDouble>(results, libsumo::VAR_WIDTH).value;
    o.centre = detail::bodyCentre(p, o.heading_rad, o.length_m);
  }
  out.resize(n);
}

template <class Api>
int BridgeImpl<Api>::roadLane(const std::string& edge_id, int sim_index) const {
  const auto it = edge_index_.find(edge_id);
  if (it == edge_index_.end()) return sim_index;
  const std::vector<int>& lanes = road_lane_of_sim_[it->second];
  return sim_index >= 0 && sim_index < static_cast<int>(lanes.size()) ? lanes[sim_index] : -1;
}

template <class Api>
int BridgeImpl<Api>::simLane(const road::Road& road, int edge, int lane) const {
  // Not on this edge: its nearest lane that is.
  const int first = road.firstLaneOfEdge(edge);
  const int count = static_cast<int>(road.edges()[edge].lanes.size());
  return road.simLaneIndex(edge, std::clamp(lane, first, first + count - 1));
}

template <class Api>
int BridgeImpl<Api>::simLaneOfVehicle(const road::Road& road, const std::string& id, int lane) const {
  const auto it = edge_index_.find(Api::Vehicle::getRoadID(id));
  return it == edge_index_.end() ? lane : simLane(road, it->second, lane);
}

template <class Api>
const typename BridgeImpl<Api>::JunctionLink* BridgeImpl<Api>::junctionLink(int edge, int sim_lane) {
  const std::size_t e = static_cast<std::size_t>(edge);
  if (junction_links_.size() != circuit_.size()) {
    junction_links_.assign(circuit_.size(), {});
    junction_links_known_.assign(circuit_.size(), {});
  }
  std::vector<std::optional<JunctionLink>>& links = junction_links_[e];
  std::vector<bool>& known = junction_links_known_[e];
  const std::size_t i = static_cast<std::size_t>(sim_lane);
  if (i >= known.size()) {
    known.resize(i + 1, false);
    links.resize(i + 1);
  }
  if (known[i]) return links[i] ? &*links[i] : nullptr;
  known[i] = true;
  const std::string& next = circuit_[(e + 1) % circuit_.size()];
  const std::string from = circuit_[e] + "_" + std::to_string(sim_lane);
  for (const auto& c : detail::sumoCall("Lane.getLinks", [&] { return Api::Lane::getLinks(from); })) {
    if (detail::sumoCall("Lane.getEdgeID", [&] { return Api::Lane::getEdgeID(c.approachedLane); }) != next) continue;
    JunctionLink* link = &links[i].emplace();
    link->from_lane = from;
    link->to_lane = c.approachedLane;
    link->id = from + " -> " + c.approachedLane;
    link->length_m = c.length;
    for (const std::string& foe :
         detail::sumoCall("Lane.getFoes", [&] { return Api::Lane::getFoes(from, c.approachedLane); })) {
      addFoeLanes(*link, foe, 0.0, 0);
    }
    if (!c.approachedInternal.empty()) {
      link->internal_foes =
          detail::sumoCall("Lane.getInternalFoes", [&] { return Api::Lane::getInternalFoes(c.approachedInternal); });
    }
    break;
  }
  return links[i] ? &*links[i] : nullptr;
}

template <class Api>
const std::vector<std::pair<std::string, std::string>>& BridgeImpl<Api>::incomingLanes(const std::string& lane) {
  if (!incoming_known_) {
    incoming_known_ = true;
    for (const std::string& edge : detail::sumoCall("Edge.getIDList", [] { return Api::Edge::getIDList(); })) {
      if (!edge.empty() && edge[0] == ':') continue;
      const int lanes = detail::sumoCall("Edge.getLaneNumber", [&] { return Api::Edge::getLaneNumber(edge); });
      for (int i = 0; i < lanes; ++i) {
        const std::string from = edge + "_" + std::to_string(i);
        for (const auto& c : detail::sumoCall("Lane.getLinks", [&] { return Api::Lane::getLinks(from); })) {
          incoming_[c.approachedLane].emplace_back(from, c.approachedInternal);
        }
      }
    }
  }
  static const std::vector<std::pair<std::string, std::string>> kNone;
  const auto it = incoming_.find(lane);
  return it == incoming_.end() ? kNone : it->second;
}

template <class Api>
void BridgeImpl<Api>::addFoeLanes(JunctionLink& link, const std::string& lane, double beyond_m, int depth) {
  constexpr int kMaxDepth = 8;
  const double length = detail::sumoCall("Lane.getLength", [&] { return Api::Lane::getLength(lane); });
  link.foe_lanes.push_back({lane, length, beyond_m});
  const double reach = beyond_m + length;
  if (reach >= kFoeLookBackM || depth >= kMaxDepth) return;
  for (const auto& entry : incomingLanes(lane)) {
    const std::string& via = entry.second;
    double via_length = 0.0;
    if (!via.empty()) {
      via_length = detail::sumoCall("Lane.getLength", [&] { return Api::Lane::getLength(via); });
      link.foe_lanes.push_back({via, via_length, reach});
    }
    addFoeLanes(link, entry.first, reach + via_length, depth + 1);
  }
}

template <class Api>
void BridgeImpl<Api>::junctionsAhead(const road::Road& road, double s_m, int lane, double range_m,
                                     std::vector<driver::JunctionApproach>& out) {
  out.clear();
  const int n = static_cast<int>(circuit_.size());
  int e = road.edgeAt(s_m);
  for (int visited = 0; visited < n; ++visited, e = (e + 1) % n) {
    if (!closed_ && e + 1 >= n) break;
    const double distance = road.deltaS(road.sAt({(e + 1) % n, 0.0}), s_m);
    if (distance > range_m) break;
    // The ego's lane on that edge, else the nearest one that leads on.
    const int first = road.firstLaneOfEdge(e);
    const int count = static_cast<int>(road.edges()[static_cast<std::size_t>(e)].lanes.size());
    const int own = std::clamp(lane, first, first + count - 1);
    const JunctionLink* link = nullptr;
    for (int k = 0; k < 2 * count && link == nullptr; ++k) {
      const int l = own + (k % 2 == 0 ? k / 2 : -(k + 1) / 2);
      if (l >= first && l < first + count) link = junctionLink(e, road.simLaneIndex(e, l));
    }
    if (link == nullptr) continue;
    driver::JunctionApproach& j = out.emplace_back();
    j.id = link->id;
    j.distance_m = distance;
    j.crossing_m = link->length_m;
    j.state = 'M';
    for (const auto& c : detail::sumoCall("Lane.getLinks", [&] { return Api::Lane::getLinks(link->from_lane); })) {
      if (c.approachedLane == link->to_lane && !c.state.empty()) j.state = c.state.front();
    }
    if (j.state == 'G' || j.state == 'M' || j.state == 'O') continue;
    const auto add_foes = [&](const std::string& on, double lane_length, double beyond, bool inside) {
      for (const std::string& id :
           detail::sumoCall("Lane.getLastStepVehicleIDs", [&] { return Api::Lane::getLastStepVehicleIDs(on); })) {
        if (id == ego_id_) continue;
        detail::sumoCall(
            [&] { return "reading " + id; },
            [&] {
              j.foes.push_back({inside ? 0.0 : std::max(lane_length - Api::Vehicle::getLanePosition(id), 0.0) + beyond,
                                Api::Vehicle::getSpeed(id), Api::Vehicle::getLength(id)});
            });
      }
    };
    for (const auto& foe : link->foe_lanes) add_foes(foe.lane, foe.length_m, foe.beyond_m, false);
    for (const std::string& internal : link->internal_foes) add_foes(internal, 0.0, 0.0, true);
  }
}

template <class Api>
std::vector<std::string> BridgeImpl<Api>::egoCollisions() const {
  return last_collisions_;
}

template <class Api>
bool BridgeImpl<Api>::egoPresent() const {
  return present(ego_id_);
}

template <class Api>
bool BridgeImpl<Api>::present(const std::string& id) const {
  return present_.contains(id);
}

}  // namespace pfdrive::sim
