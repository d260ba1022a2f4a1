// SUMO stepping alone, as pfdrive runs it (libsumo, pfdrive's SUMO options) but with no ego: the reference of
// scripts/scale_bench.sh. Prints the wall time per simulated second of the steps.
// Usage: pfdrive_sumo_alone NET SUMOCFG DURATION_S [FCD_OUTPUT]
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <stdexcept>
#include <string>

#include "common/errors.hpp"
#include "sim/sumo_bridge.hpp"

int main(int argc, char** argv) {
  if (argc < 4 || argc > 5) {
    std::fprintf(stderr, "usage: %s NET SUMOCFG DURATION_S [FCD_OUTPUT]\n", argv[0]);
    return 2;
  }
  try {
    pfdrive::sim::SumoOptions options;
    options.net = argv[1];
    options.net_display = argv[1];
    options.demand.config = argv[2];
    options.demand_display = argv[2];
    if (argc == 5) options.fcd_output = argv[4];
    std::size_t used = 0;
    const double duration_s = std::stod(argv[3], &used);
    if (used != std::strlen(argv[3]) || !(duration_s > 0.0)) {
      throw pfdrive::InputError(std::string("DURATION_S: not a positive number: ") + argv[3]);
    }
    const std::unique_ptr<pfdrive::sim::SumoBridge> sumo = pfdrive::sim::SumoBridge::start(options);
    const auto t0 = std::chrono::steady_clock::now();
    while (sumo->time() < duration_s - 0.5 * options.step_s) sumo->step();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%.4f\n", wall_s / duration_s);
  } catch (const pfdrive::InputError& e) {
    std::fprintf(stderr, "pfdrive_sumo_alone: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "pfdrive_sumo_alone: DURATION_S: not a number: %s\n", argv[3]);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pfdrive_sumo_alone: %s\n", e.what());
    return 1;
  }
  return 0;
}
