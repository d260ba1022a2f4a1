// libFuzzer target for the net path: arbitrary bytes as a SUMO net file, taken the way `pfdrive run` takes
// a scenario's net: loaded by headless SUMO through the bridge, the circuit chained from the first edge,
// the road built and checked, and, on a road with lanes, the ego inserted at its start and placed by
// moveToXY for one step. Every input must end in a road or in InputError / SimulatorError; anything else
// (a crash or an abort inside libsumo, another exception, a sanitizer report) is a bug. See README,
// "Fuzzing".
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/errors.hpp"
#include "model/vehicle_model.hpp"
#include "road/road.hpp"
#include "sim/sumo_bridge.hpp"

namespace {

using namespace pfdrive;

// The ego at the start of lane 0, heading along it, as the run places it.
model::State startOnLaneZero(const road::Road& road, const model::VehicleGeometry& g) {
  const road::Pose centre = road.toWorld(road.wrap(0.5 * g.length_m), 0.0);
  model::State x = model::State::Zero();
  x[model::kPX] = centre.position.x() - g.centreOffset() * std::cos(centre.heading_rad);
  x[model::kPY] = centre.position.y() - g.centreOffset() * std::sin(centre.heading_rad);
  x[model::kPsi] = centre.heading_rad;
  x[model::kVx] = 5.0;
  return x;
}

void takeNet(const std::filesystem::path& file) {
  sim::SumoOptions o;
  o.net = file;
  o.net_display = "fuzz.yaml: net";
  auto bridge = sim::SumoBridge::start(o);
  const std::vector<std::string> edges = bridge->circuitEdges({}, "fuzz.yaml: route");
  const road::Road road = bridge->buildRoad(edges, "fuzz.yaml: net");
  // What the planners ask of a road, at points along it.
  for (double s = 0.0; s < road.length(); s += std::max(1.0, 0.1 * road.length())) {
    const road::Pose p = road.toWorld(s, 0.5 * road.laneOffset(s, road.lastLane(s)));
    const road::FrenetPoint f = road.toFrenet(p.position);
    if (!std::isfinite(f.s) || !std::isfinite(f.d) || !std::isfinite(road.curvatureAt(s))) __builtin_trap();
  }
  const model::VehicleGeometry g;
  const model::State x = startOnLaneZero(road, g);
  bridge->addEgo(road, x, g, 150.0);
  bridge->step();
  bridge->placeEgo(road, x, g);
  bridge->step();
  bridge->close();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::filesystem::path file =
      std::filesystem::temp_directory_path() / ("pfdrive_fuzz_net_" + std::to_string(getpid()) + ".net.xml");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    takeNet(file);
  } catch (const InputError&) {
    // Bad input, reported: fine.
  } catch (const SimulatorError&) {
    // SUMO refused a call on this net, reported: fine.
  }
  return 0;
}
