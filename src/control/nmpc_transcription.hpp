#pragma once
// The NMPC tracking problem, transcribed by multiple shooting into a sparse NLP. Eigen only: the Ipopt
// adapter in nmpc_tracker.cpp forwards to it, and the unit tests check its derivatives directly.
//
//   variables  z = [x_0, u_0, x_1, u_1, ..., x_{N-1}, u_{N-1}, x_N]   (7N + 5; interleaved, so the KKT
//              matrix is block-banded)
//   min        sum_{j=1..N} w_p |p_j - p_ref,j|^2 + w_psi (psi_j - psi_ref,j)^2 + w_v (v_j - v_ref,j)^2
//                           + w_delta (delta_j - delta_ref,j)^2
//            + sum_{j=0..N-1} w_a (a_j - a_ref,j)^2 + w_rate (ddot_j - ddot_ref,j)^2
//                           + w_da (a_j - a_j-1)^2 + w_dddot (ddot_j - ddot_j-1)^2     (u_-1: the input applied
//                                                                                       before, fixed)
//   s.t.       x_{j+1} - model::step(x_j, u_j, h, wheelbase) = 0      j = 0..N-1   (5N rows)
//              x_0 = measured                     (as equal lower and upper bounds)
//              |ddot_j| <= max_steer_rate,  -max_decel <= a_j <= max_accel
//              |delta_j + tau ddot_-1| <= min(max_steer, atan(max_lat_accel L / v_b,j^2)),  0 <= v_j <= max_speed
//                                                                                             j = 1..N
//              (v_b,j = max(v_ref,j, v_0 + v_ref,j - v_ref,0); tau the steering actuator's lag, ddot_-1 the
//              steering rate applied last: the angle the wheels come to once the command holds)
//
// The heading reference is unwrapped beforehand (see setReference), so the heading residual is a plain
// difference: smooth, and equal to the wrapped difference near the solution.
// First derivatives of the dynamics by Eigen AutoDiff on model::step<T>; the Lagrangian Hessian by nested
// AutoDiff (the cost Hessian is diagonal and constant).
#include <vector>

#include <Eigen/Core>

#include "model/vehicle_model.hpp"

namespace pfdrive::control {

// Cost weights of the tracking objective (per squared residual in SI units: m, rad, m/s, m/s^2, rad/s).
struct NmpcWeights {
  double position = 1.0;    // per m^2
  double heading = 1.0;     // per rad^2
  double speed = 1.0;       // per (m/s)^2
  double steer = 1.0;       // per rad^2 (delta against the plan's steering angle)
  double accel = 0.1;       // per (m/s^2)^2
  double steer_rate = 1.0;  // per (rad/s)^2
  // On the change of the input from one interval to the next (and from the input applied before u_0).
  double accel_change = 0.0;       // per (m/s^2)^2
  double steer_rate_change = 0.0;  // per (rad/s)^2
};

class NmpcTranscription {
 public:
  static constexpr int kNodeDim = model::kStateDim + model::kInputDim;  // 7
  static constexpr int kJacNnzPerStage = 26;   // 21 dynamics entries + 5 for the identity on x_{j+1}
  static constexpr int kHessNnzPerStage = 17;  // lower triangle of the (psi, v, delta, a, ddot) block + px, py
  // The input-change terms couple u_j with u_j-1: one entry per input and pair of neighbouring intervals.
  static constexpr int kHessNnzPerInputPair = model::kInputDim;

  // steer_lag_s: the time constant of the steering actuator the bounds allow for (0: wheels follow at once).
  NmpcTranscription(int horizon_steps, double step_s, double wheelbase_m, const model::VehicleLimits& limits,
                    const NmpcWeights& weights, double steer_lag_s = 0.0);

  int horizonSteps() const { return n_steps_; }
  double stepSeconds() const { return h_; }
  int variableCount() const { return kNodeDim * n_steps_ + model::kStateDim; }
  int constraintCount() const { return model::kStateDim * n_steps_; }
  int jacobianNnz() const { return kJacNnzPerStage * n_steps_; }
  int hessianNnz() const {
    return kHessNnzPerStage * n_steps_ + model::kStateDim + kHessNnzPerInputPair * (n_steps_ - 1);
  }

  // Offsets of x_j (j = 0..N) and u_j (j = 0..N-1) in z.
  static int stateOffset(int j) { return kNodeDim * j; }
  static int inputOffset(int j) { return kNodeDim * j + model::kStateDim; }

  // Sets the measured state and the references x_ref[0..N], u_ref[0..N-1]. The reference headings are
  // unwrapped into one continuous sequence starting within pi of measured[kPsi].
  void setReference(const model::State& measured, const std::vector<model::State>& x_ref,
                    const std::vector<model::Input>& u_ref);
  // The input applied before u_0 (the input-change term of u_0); zero until set.
  void setPreviousInput(const model::Input& u) { u_prev_ = u; }
  const model::State& measured() const { return x0_; }
  const std::vector<model::State>& stateReference() const { return x_ref_; }

  // Variable bounds (x_0 fixed; later state bounds widened where the measured state is outside the limits
  // and the limits cannot be reached in time) and constraint bounds (all zero). `inf` marks no bound.
  void bounds(double* z_lo, double* z_hi, double* g_lo, double* g_hi, double inf) const;

  double objective(const double* z) const;
  void objectiveGradient(const double* z, double* grad) const;
  void constraints(const double* z, double* g) const;
  // Triplet structure (0-based) and values in the same order.
  void jacobianStructure(int* rows, int* cols) const;
  void jacobianValues(const double* z, double* values) const;
  // Lower triangle of obj_factor * Hess(f) + sum_i lambda_i Hess(g_i).
  void hessianStructure(int* rows, int* cols) const;
  void hessianValues(const double* z, double obj_factor, const double* lambda, double* values) const;

 private:
  int n_steps_;
  double h_;
  double steer_lag_s_;
  double wheelbase_m_;
  model::VehicleLimits limits_;
  NmpcWeights w_;
  model::State x0_ = model::State::Zero();
  std::vector<model::State> x_ref_;
  std::vector<model::Input> u_ref_;
  model::Input u_prev_ = model::Input::Zero();

  // The input change u_j - u_j-1 (u_-1 = u_prev_).
  model::Input inputChange(const double* z, int j) const;
};

}  // namespace pfdrive::control
