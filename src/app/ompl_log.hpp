#pragma once
// The bench as an OMPL benchmark log (the text of ompl::tools::Benchmark::saveResultsToStream, OMPL 1.5), so
// that OMPL's ompl_benchmark_statistics.py turns it into a Planner Arena database: one planner per pfdrive
// planner, one run per scenario, seed and budget, and per run its anytime curve as progress properties.
//
// Run properties (in the log's type names): scenario and outcome (ENUM), seed (INTEGER), budget (REAL: calls
// per cycle or delta-t [s]), solved (BOOLEAN: expectations met, no collision, no road departure), time (REAL:
// the mean compute time per planning cycle [s], Planner Arena's time axis), cost (the mean cost C of the chosen
// plans), min_ttc [s], mean_speed [m/s], collisions, road_departures, fallbacks, score, wall_time [s] (the run's
// process). Progress properties: time [s] and best_cost after the j-th call of a cycle, averaged over the
// cycles (PlannerSummary::anytime), and found_share (the share of cycles with a plan by then).
#include <filesystem>
#include <string>
#include <vector>

#include "app/bench.hpp"

namespace pfdrive::app {

// `experiment`: the experiment's name (spaces become '_'); `setup`: free text for the log's setup block.
std::string omplBenchmarkLog(const std::vector<BenchRecord>& records, const std::string& experiment,
                             const std::string& setup);
void writeOmplBenchmarkLog(const std::vector<BenchRecord>& records, const std::string& experiment,
                           const std::string& setup, const std::filesystem::path& file);

}  // namespace pfdrive::app
