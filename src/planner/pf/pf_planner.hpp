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
#include <memory>
#include <random>
#include <vector>

#include "common/thread_pool.hpp"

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
  // The threads a wave of calls runs on (1: the caller's only). A deterministic run gives the same plans
  // on any number.
  void setThreads(int threads);
  int threads() const { return pool_->threads(); }
  const PfKernel& kernel() const { return kernels_.front(); }
  const PfParams& params() const { return p_; }

  // Eq. (7): transition probabilities from `current` given the context; zero for modes that make no
  // sense here (no lane on that side that leads on: left_ok, right_ok). Uniform over the feasible modes
  // when the context says nothing.
  std::array<double, kModeCount> modeProbabilities(Mode current, int lane, bool left_ok, bool right_ok, bool blocked,
                                                   int preferred_lane) const;

 private:
  // One call of Algorithm 1's loop (lines 8-10): where it starts, in which mode, and what it found.
  struct Call {
    int from = Tree::kRoot;
    Mode mode = Mode::kStayLane;
    int target = 0;
    PfCallInput in;
    double t0_s = 0.0;  // of the start node
    bool selected = false;
    bool safe = false;  // an obstacle-free MMSE trajectory, held to eq. (16)'s checks
    PfCallResult result;
    std::vector<ParticlePoint> particles;
  };

  PfParams p_;
  model::VehicleParams vehicle_;
  std::uint64_t seed_;
  std::uint64_t cycle_ = 0;        // plan() calls since construction or clear()
  std::mt19937_64 rng_;            // the calls' engine in waves of one call
  std::vector<PfKernel> kernels_;  // one per thread
  std::unique_ptr<ThreadPool> pool_;
  TrajectoryCost cost_;
  Tree tree_;
  ObstacleFrenet frenet_;
  Trajectory committed_;  // the last plan handed out
  bool record_particles_ = false;
  double lateral_reserve_mps2_;  // the lateral acceleration the lateral-motion check of eq. (16) counts on
  // This cycle's margin to the OVs: SafetyMargins::obstacle_m, or less where an OV is nearer to the ego now.
  double obstacle_margin_m_ = 0.0;
  std::vector<std::vector<ParticlePoint>> call_particles_;  // this cycle's, per call

  int horizonSteps() const;
  bool blockedAhead(const model::State& x, int lane, const road::Road& road) const;
  void rerootAt(const PlanningProblem& problem);
  void revalidate(const PlanningProblem& problem);
  // The lane-entry rule for the body at obstacle step k, from the band `start` the trajectory began in.
  bool entryClear(const road::Road& road, const BodyFrenet& body, int k, const LateralStrip& start) const;
  // Each call's random stream in waves of more than one call: from the seed, the cycle and the call's index,
  // whatever thread runs it. Waves of one call (sequential, as the paper) draw from rng_ one after the other.
  std::mt19937_64 callStream(std::uint64_t call) const;
  // Lines 8-9 and Algorithm 2's line 1 for one call, from the tree as it is.
  void select(const PlanningProblem& problem, std::vector<int>& candidates, std::mt19937_64& rng, Call& c) const;
  // Algorithm 2 and the checks of its MMSE trajectory (line 10), on `kernel`; reads the tree only.
  void run(const PlanningProblem& problem, PfKernel& kernel, std::mt19937_64& rng, Call& c) const;
  // Lines 11-12: a safe call's trajectory into the tree. False when it was not safe or the tree is full.
  bool add(const PlanningProblem& problem, Call& c);
  // Whether node n is at the horizon's last step (a branch to it is a whole plan).
  bool reachesHorizon(const TreeNode& n, double horizon_end) const;
  int bestLeaf(double horizon_end) const;
};

}  // namespace pfdrive::planner
