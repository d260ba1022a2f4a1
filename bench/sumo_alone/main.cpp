// SUMO stepping alone, as pfdrive runs it (libsumo, pfdrive's SUMO options) but with no ego: the reference of
// scripts/scale_bench.sh. Prints the wall time per simulated second of the steps.
// Usage: pfdrive_sumo_alone NET SUMOCFG DURATION_S [FCD_OUTPUT]
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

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
    const double duration_s = std::stod(argv[3]);
    const std::unique_ptr<pfdrive::sim::SumoBridge> sumo = pfdrive::sim::SumoBridge::start(options);
    const auto t0 = std::chrono::steady_clock::now();
    while (sumo->time() < duration_s - 0.5 * options.step_s) sumo->step();
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%.4f\n", wall_s / duration_s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pfdrive_sumo_alone: %s\n", e.what());
    return 1;
  }
  return 0;
}
