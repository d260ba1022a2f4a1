#pragma once
// plans.csv: every planning cycle's chosen trajectory, one row per state, with the cycle's mode, status
// and diagnostics. Flushed after every cycle.
#include <filesystem>
#include <fstream>

#include "planner/planner.hpp"

namespace pfdrive::eval {

class PlanWriter {
 public:
  // Throws InputError when the file cannot be created.
  // `particles_file` (optional) receives each cycle's particles: particles.csv.
  explicit PlanWriter(const std::filesystem::path& file, const std::filesystem::path& particles_file = {});
  void write(double t_cycle_s, const planner::PlanResult& r);

 private:
  std::ofstream out_;
  std::ofstream particles_;
  int cycle_ = 0;
};

// Percentile q in [0, 1] of the values (nearest rank); 0 for none.
double percentile(std::vector<double> values, double q);

}  // namespace pfdrive::eval
