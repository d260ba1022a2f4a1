#pragma once
// The live view of `pfdrive run --gui`: every planning cycle, the chosen plan and a subset of the particles
// of the PF call behind it are drawn in sumo-gui, replacing the previous cycle's.
#include "planner/planner.hpp"
#include "sim/sumo_bridge.hpp"

namespace pfdrive::app {

class LiveView {
 public:
  explicit LiveView(sim::SumoBridge& bridge) : bridge_(bridge) {}
  // The plan as a line (green: new, orange: the previous plan kept, red: braking in lane) and its particles
  // as blue dots on top, at most kMaxParticleDots of them, spread over the particles and the steps k.
  void show(const planner::PlanResult& plan);

  static constexpr std::size_t kMaxParticleDots = 200;

 private:
  sim::SumoBridge& bridge_;
  std::vector<geometry::Vec2> points_;  // reused between cycles
};

}  // namespace pfdrive::app
