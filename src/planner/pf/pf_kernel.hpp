#pragma once
// Algorithm 2: particle filter for trajectory generation, for one driving mode.
//
// Particles start at one tree node; at every step k each draws its input from the proposal (14), moves by
// the model (1), and is weighed by eq. (15) with the driving requirements of eqs. (8)-(11) as
// measurements; a particle that leaves the road (3) or enters the obstacle set (5) gets weight zero
// (eq. (16)). When every weight is zero the call fails. Resampling when N_eff = 1/sum(q^2) <= gamma N.
// The result is the MMSE input sequence of eq. (17), simulated through the model so that states and
// inputs agree (the paper does the same).
//
// Proposal. The process noise of the planning model sits on the inputs around a feedback law that
// tracks the requirements: a_fb from the Intelligent Driver Model towards v_target behind the nearest
// predicted OV in the target lane (safety distance), delta_dot_fb from pure pursuit towards the centre of
// the mode's lane. u = clamp(u_fb + w), w ~ N(0, diag(sigma_a^2, sigma_delta_dot^2)), correlated across steps
// (w_k = rho w_k-1 + sqrt(1 - rho^2) e_k, rho = exp(-T_s / tau), PfParams::comfort), the acceleration moving
// from the previous step's by at most the comfort jerk times T_s, and the steering rate held to the comfort
// lateral jerk: |delta_dot| <= j_lat L / v^2. Because the
// proposal is this transition density itself, p(x_k | x_k-1) / pi(x_k | ...) = 1 and eq. (15) reduces to
// q_k = p(y_k | x_k) q_k-1: the weights stay the likelihood of the requirements. Sampling the inputs
// blindly in the box (2) wastes almost every particle on a road 7 m wide.
//
// Memory: particles are struct-of-arrays over N (particles.hpp), histories are (T+1) x N, all sized once and
// reused; a call allocates nothing.
//
// Each step is data-parallel passes (pf_lanes.hpp) over the particles: the car following and the proposal, the model
// step, the Frenet frame, eq. (10) and the checks of eq. (16), the weight update, the noise draws. Scalar passes
// remain for the look-ahead where a lane ends or a junction is near, for a particle whose road cell is neither its
// last nor the next, and for eq. (16) where lanes end or the paved strip varies along the road.
#include <array>
#include <limits>
#include <random>
#include <vector>

#include "model/vehicle_model.hpp"
#include "planner/common/cost.hpp"
#include "planner/pf/fast_noise.hpp"
#include "planner/pf/particles.hpp"
#include "planner/pf/pf_lanes.hpp"
#include "planner/pf/pf_params.hpp"
#include "planner/planner.hpp"
#include "prediction/prediction.hpp"
#include "road/road.hpp"

namespace pfdrive::planner {

// What one call needs to know.
struct PfCallInput {
  model::State x0 = model::State::Zero();
  model::Input u0 = model::Input::Zero();  // the input applied up to x0: the proposal's acceleration starts there
  int k0 = 0;                              // step index of x0 in the obstacle sets
  int steps = 0;                           // T: steps to generate
  Mode mode = Mode::kStayLane;
  int target_lane = 0;        // the lane the mode drives to
  double v_target_mps = 0.0;  // v_nom, or 0 for the stop mode
  // Eq. (16)'s margin to the OV boxes, at most SafetyMargins::obstacle_m (startObstacleMargin).
  double obstacle_margin_m = std::numeric_limits<double>::infinity();
};

struct PfCallResult {
  bool ok = false;  // false when every weight became zero (Algorithm 2, line 9)
  int steps_done = 0;
  std::vector<model::State> x;  // MMSE trajectory, steps + 1 states (x[0] = x0)
  std::vector<model::Input> u;  // MMSE inputs, steps
  double min_ess = 0.0;         // smallest N_eff seen
  int resamples = 0;
};

// Systematic resampling (Algorithm 2, line 14): N pointers u0 + i/N, u0 in [0, 1/N), into the cumulative
// normalised weights. Each index j is drawn floor(N q_j) or ceil(N q_j) times. out_indices has n + 8 entries (the
// last 8 are scratch).
void systematicResample(const double* weights, int n, double u0, int* out_indices);

class PfKernel {
 public:
  // `vehicle` is the vehicle itself: the kernel plans with planningVehicle(params, vehicle). `arithmetic`: SIMD,
  // or the scalar reference (pf_lanes.hpp).
  PfKernel(const PfParams& params, const model::VehicleParams& vehicle, PfArithmetic arithmetic = PfArithmetic::kSimd);
  // The instruction set of the data-parallel stages ("scalar", "sse2", "avx2", "avx512").
  const char* arithmetic() const { return lanes_->isa; }

  // Runs Algorithm 2. `obstacles` and `frenet` describe the same S_k.
  PfCallResult run(const PfCallInput& in, const road::Road& road, const prediction::ObstacleSets& obstacles,
                   const ObstacleFrenet& frenet, std::mt19937_64& rng);

  // The particles of the last call at step k (for plots): positions of the rear axle.
  int lastSteps() const { return last_steps_; }
  double particleX(int k, int i) const { return hx_[idx(k, i)]; }
  double particleY(int k, int i) const { return hy_[idx(k, i)]; }
  int particles() const { return n_; }
  // The normalised weight of particle i at the end of the last call (0: it did not survive).
  double weight(int i) const { return w_[static_cast<std::size_t>(i)]; }

 private:
  struct CallContext;  // what a call fixes before its first step (pf_kernel.cpp)

  PfParams p_;
  model::VehicleParams vehicle_;
  double lateral_reserve_mps2_;
  const lanes::LaneKernels* lanes_;
  int n_ = 0;
  int lanes_n_ = 0;  // n_ padded to whole SIMD blocks: the length of every array below
  int cap_steps_ = 0;
  int last_steps_ = 0;
  Particles particles_;
  Particles scratch_;  // resampling's gather target
  // Per step, not resampled: the input each particle applies and the speed its leader allows (from the
  // proposal), its weight, and its requirement distance.
  std::vector<double> ua_, udd_, v_allowed_, w_, dist_;
  // The proposal's scalar pass to its data-parallel ones: the look-ahead, the target lane's curvature there,
  // whether the particle steers before it rolls, the noise innovations; the car following's to the rest: the
  // longitudinal feedback. The model step's to the Frenet pass: the body centre.
  std::vector<double> a_fb_, lookahead_, kappa_ahead_, steer_first_, innov_accel_, innov_steer_, body_x_, body_y_;
  // The body's pass to eq. (16)'s scalar one (pf_lanes.hpp, BodyLanes).
  std::vector<double> cos_rel_, sin_rel_, extent_, v_lat_, band_lo_, band_hi_;
  // The cell test's to the cell search: 1 where the particle's last cell still holds it.
  std::vector<double> held_;
  // Eq. (16)'s paved strip for each particle, where the road has more than one.
  std::vector<double> paved_right_, paved_left_;
  // Histories [k * n + i] of what plots and the MMSE read (rear axle, inputs), and the ancestors.
  std::vector<double> hx_, hy_, ha_, hdd_;
  std::vector<int> anc_;
  std::vector<int> scratch_idx_;
  std::vector<double> near_;       // [o * lanes + i]: OV o near enough to particle i for the box test
  std::vector<double> eq_gap_;     // per step and OV: Idm::equilibriumGap behind it
  std::vector<double> ov_box_;     // per step: the OV boxes' centre, forward(), half extents [f * m + o]
  std::vector<double> clear_;      // per step and particle: 1 where eq. (16) finds it clear of the OVs
  std::vector<double> curve_cap_;  // per call: the speed cap of tight curves ahead, every kCapStepM
  std::vector<double> even_;       // 1 for the even particles, 0 for the odd ones
  NoiseStreams noise_;             // the proposal's noise, seeded at every call

  std::size_t idx(int k, int i) const { return static_cast<std::size_t>(k) * lanes_n_ + i; }
  void ensureCapacity(int steps, int m);

  // Algorithm 2's stages. Each loops over the particles.
  CallContext setUp(const PfCallInput& in, const road::Road& road, int steps);
  void initialise(const PfCallInput& in, const CallContext& c);
  // Eq. (14): each particle's input from the feedback law and the correlated noise.
  void propose(const PfCallInput& in, const CallContext& c, int k, const road::Road& road, const ObstacleFrenet& of,
               int m);
  // Eq. (1): the model step, the heading's cos and sin, the histories, the body centre's road frame.
  void propagate(const CallContext& c, int k, const road::Road& road);
  // The proposal's car following at step k_now of the OVs, and its arithmetic after that (pf_lanes.hpp).
  void follow(const PfCallInput& in, const CallContext& c, int k_now, const road::Road& road, const ObstacleFrenet& of,
              int m);
  void proposeLanes(const PfCallInput& in, const CallContext& c, const road::Road& road);
  // Eqs. (15)-(16): the requirement distance of each live particle, zero weight on violation; returns the
  // smallest distance (infinite when none is left).
  double weigh(const PfCallInput& in, const CallContext& c, int k, const road::Road& road,
               const prediction::ObstacleSets& obstacles, const ObstacleFrenet& of, int m);
  // Eq. (16) against the OVs at step k_next (the box tests and the lane-entry rule: clear_), and its verdict, the
  // smallest distance of the survivors.
  void clearOfObstacles(const CallContext& c, int k_next, const road::Road& road,
                        const prediction::ObstacleSets& obstacles, const ObstacleFrenet& of, int m);
  double survivors(const CallContext& c, const road::Road& road);
  // Algorithm 2, lines 8-16: the weights normalised (false when they all vanished), resampled at N_eff <=
  // gamma N; the ancestors of step k + 1.
  bool normaliseAndResample(double min_dist, int k, PfCallResult& out, std::mt19937_64& rng);
  void resample(std::mt19937_64& rng);
  // Eq. (17): the MMSE input sequence, simulated through the model.
  void mmse(const PfCallInput& in, int steps, PfCallResult& out) const;
};

}  // namespace pfdrive::planner
