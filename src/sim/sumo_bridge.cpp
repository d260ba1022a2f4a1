// The headless back end: SUMO inside this process through libsumo, and what both back ends share.
#include "sim/sumo_bridge.hpp"

#include <libsumo/libsumo.h>

#include <cstdlib>

#include "sim/sumo_bridge_impl.hpp"

namespace pfdrive::sim {

namespace {

struct LibsumoApi {
  using Simulation = libsumo::Simulation;
  using Edge = libsumo::Edge;
  using Lane = libsumo::Lane;
  using Route = libsumo::Route;
  using Vehicle = libsumo::Vehicle;
  using VehicleType = libsumo::VehicleType;

  static std::vector<std::string> collidedWith(const std::string& id) {
    std::vector<std::string> out;
    for (const libsumo::TraCICollision& c : libsumo::Simulation::getCollisions()) {
      if (c.collider == id) {
        out.push_back(c.victim);
      } else if (c.victim == id) {
        out.push_back(c.collider);
      }
    }
    return out;
  }
};

}  // namespace

geometry::OrientedBox OvObservation::box() const {
  return {centre, heading_rad, 0.5 * length_m, 0.5 * width_m};
}

std::vector<std::string> detail::sumoArguments(const SumoOptions& options) {
  std::vector<std::string> args = {"--net-file", options.net.string(),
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
    args.insert(args.end(), {"--fcd-output", options.fcd_output.string()});
  }
  if (!options.ssm_output.empty()) {
    args.insert(args.end(), {"--device.ssm.explicit", SumoBridge::kEgoId, "--device.ssm.file", options.ssm_output.string(),
                             "--device.ssm.measures", "TTC DRAC PET", "--device.ssm.trajectories", "false"});
  }
  if (!options.log_file.empty()) {
    args.insert(args.end(), {"--log", options.log_file.string()});
  }
  return args;
}

std::unique_ptr<SumoBridge> SumoBridge::start(const SumoOptions& options) {
  if (std::getenv("SUMO_HOME") == nullptr) {
    setenv("SUMO_HOME", PFDRIVE_SUMO_HOME, 0);
  }
  if (!std::filesystem::is_regular_file(options.net)) {
    throw InputError(options.net_display + ": net file not found: " + options.net.string());
  }
  if (options.gui) {
    return detail::startGui(options);
  }
  std::vector<std::string> cmd = {"sumo"};
  const std::vector<std::string> args = detail::sumoArguments(options);
  cmd.insert(cmd.end(), args.begin(), args.end());
  try {
    libsumo::Simulation::start(cmd);
  } catch (const std::exception& e) {
    throw InputError(options.net_display + ": SUMO cannot load the net " + options.net.string() + ": " +
                     e.what());
  }
  if (!libsumo::Simulation::isLoaded()) {
    throw InputError(options.net_display + ": SUMO cannot load the net " + options.net.string());
  }
  return std::make_unique<BridgeImpl<LibsumoApi>>();
}

}  // namespace pfdrive::sim
