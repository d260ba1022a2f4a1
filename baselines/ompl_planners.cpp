#include "baselines/ompl_planners.hpp"

#include <mutex>
#include <stdexcept>

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "baselines/ompl_common.hpp"

namespace pfdrive::baselines {

namespace {
// OMPL accepts the global seed only before its first generator exists, and only once per process; every
// generator we reach is seeded locally afterwards (see ompl_planners.hpp), so later seeds still repeat.
void setupOmplOnce(std::uint64_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(detail::mixSeed(seed, 0, 0));
  });
}
}  // namespace

std::vector<std::string> omplPlannerNames() { return {"rrt", "sst", "rrtstar"}; }

std::unique_ptr<planner::Planner> makeOmplPlanner(const std::string& name, const planner::PfParams& params,
                                                  const model::VehicleParams& vehicle, std::uint64_t seed,
                                                  const OmplParams& ompl) {
  if (name != "rrt" && name != "sst" && name != "rrtstar") {
    throw std::invalid_argument("unknown OMPL planner '" + name + "' (expected rrt, sst or rrtstar)");
  }
  setupOmplOnce(seed);
  if (name == "rrtstar") return detail::makeRrtStarPlanner(params, vehicle, ompl, seed);
  return detail::makeControlPlanner(name == "sst", params, vehicle, ompl, seed);
}

}  // namespace pfdrive::baselines
