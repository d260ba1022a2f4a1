#pragma once
// Algorithm 1: the particle-filter planner.
//
// Each cycle: re-root the tree at the node closest to the state predicted delta-t ahead and delete what
// does not descend from it (lines 2-4); re-check what was kept against the new obstacle sets and re-price
// it (line 5: the OVs may have changed speed since the tree was grown); then, until the budget ends, draw
// a mode from the Markov model (7), run Algorithm 2 from a node of that mode, and add the MMSE trajectory
// when it is obstacle-free (lines 7-14); finally return the lowest-cost safe branch (line 15). With no safe
// branch it keeps the previous plan if that is still safe, else brakes in lane — counted in the status.
#include <array>
#include <chrono>
#include <cstdint>
#include <random>

#include "planner/common/lane_following.hpp"
#include "planner/pf/pf_kernel.hpp"
#include "planner/pf/pf_params.hpp"
#include "planner/pf/tree.hpp"
#include "planner/planner.hpp"

namespace pfdrive::planner {

class PfPlanner final : public Planner {
 public:
  PfPlanner(const PfParams& params, const model::VehicleParams& vehicle, std::uint64_t seed);
  std::string name() const override { return "pf"; }
  PlanResult plan(const PlanningProblem& problem) override;
  void clear() override;

  const Tree& tree() const { return tree_; }
  // Keep the particles of every call so that PlanResult::particles holds those of the chosen branch.
  void recordParticles(bool on) { record_particles_ = on; }
  const PfKernel& kernel() const { return kernel_; }
  const PfParams& params() const { return p_; }

  // Eq. (7): transition probabilities from `current` given the context; zero for modes that make no
  // sense here (no lane on that side that leads on: left_ok, right_ok). Uniform over the feasible modes
  // when the context says nothing.
  std::array<double, kModeCount> modeProbabilities(Mode current, int lane, bool left_ok, bool right_ok, bool blocked,
                                                   int preferred_lane) const;

 private:
  PfParams p_;
  model::VehicleParams vehicle_;
  PfKernel kernel_;
  TrajectoryCost cost_;
  Tree tree_;
  ObstacleFrenet frenet_;
  std::mt19937_64 rng_;
  Trajectory committed_;  // the last plan handed out
  bool record_particles_ = false;
  double lateral_reserve_mps2_;  // the lateral acceleration the lateral-motion check of eq. (16) counts on
  std::vector<std::vector<ParticlePoint>> call_particles_;  // this cycle's, per call

  int horizonSteps() const;
  bool blockedAhead(const model::State& x, int lane, const road::Road& road) const;
  void rerootAt(const PlanningProblem& problem);
  void revalidate(const PlanningProblem& problem);
  // The lane-entry rule for the body at obstacle step k, from the band `start` the trajectory began in.
  bool entryClear(const road::Road& road, const BodyFrenet& body, int k, const LateralStrip& start) const;
  bool expandOnce(const PlanningProblem& problem, std::vector<int>& candidates);
  // Whether node n is at the horizon's last step (a branch to it is a whole plan).
  bool reachesHorizon(const TreeNode& n, double horizon_end) const;
  int bestLeaf(double horizon_end) const;
};

}  // namespace pfdrive::planner
