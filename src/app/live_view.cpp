#include "app/live_view.hpp"

namespace pfdrive::app {

namespace {

// Layers above the road (0); the particles on top of the plan, which they surround.
constexpr int kPlanLayer = 11;
constexpr int kParticleLayer = 12;
constexpr double kPlanWidth_m = 0.4;
constexpr double kParticleSize_m = 0.5;

sim::Colour planColour(planner::PlanStatus s) {
  switch (s) {
    case planner::PlanStatus::kOk:
      return {0, 200, 0, 255};
    case planner::PlanStatus::kKeptCommitted:
      return {255, 160, 0, 255};
    case planner::PlanStatus::kFallbackBrake:
      break;
  }
  return {230, 0, 0, 255};
}

}  // namespace

void LiveView::show(const planner::PlanResult& plan) {
  points_.clear();
  for (const model::State& x : plan.trajectory.x) points_.emplace_back(x[model::kPX], x[model::kPY]);
  bridge_.drawLine("pfdrive_plan", points_, planColour(plan.status), kPlanWidth_m, kPlanLayer);

  // Every stride-th particle point: an even subset over the particles and the steps.
  const std::size_t stride = (plan.particles.size() + kMaxParticleDots - 1) / kMaxParticleDots;
  points_.clear();
  for (std::size_t i = 0; i < plan.particles.size(); i += stride) {
    points_.emplace_back(plan.particles[i].x_m, plan.particles[i].y_m);
  }
  bridge_.drawPoints("pfdrive_particle", points_, {30, 120, 255, 160}, kParticleSize_m, kParticleLayer);
}

}  // namespace pfdrive::app
