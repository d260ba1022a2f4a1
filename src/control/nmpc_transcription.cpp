#include "control/nmpc_transcription.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "geometry/box.hpp"

// Eigen 3.4's abs() of a nested AutoDiffScalar (second derivatives) multiplies the derivative vector by an
// int and does not compile; model::sinc's small-argument test needs it. This overload, found by
// argument-dependent lookup in namespace Eigen, takes the sign from the value instead.
namespace Eigen {
template <typename Inner, int Rows>
AutoDiffScalar<Matrix<AutoDiffScalar<Inner>, Rows, 1>> abs(
    const AutoDiffScalar<Matrix<AutoDiffScalar<Inner>, Rows, 1>>& x) {
  using Nested = AutoDiffScalar<Matrix<AutoDiffScalar<Inner>, Rows, 1>>;
  return x.value().value() < 0.0 ? Nested(-x) : x;
}

}  // namespace Eigen

namespace pfdrive::control {

namespace {

using model::kAccel;
using model::kDelta;
using model::kPsi;
using model::kPX;
using model::kPY;
using model::kSteerRate;
using model::kVx;
constexpr int kNx = model::kStateDim;
constexpr int kNu = model::kInputDim;
constexpr int kNz = NmpcTranscription::kNodeDim;

// Derivatives w.r.t. the stage vector (x_j, u_j); second derivatives by AutoDiff of the AutoDiff type.
using Vec7 = Eigen::Matrix<double, kNz, 1>;
using Ad = Eigen::AutoDiffScalar<Vec7>;
using Ad2 = Eigen::AutoDiffScalar<Eigen::Matrix<Ad, kNz, 1>>;

// Structural non-zeros of d step / d(x, u), row by row (columns: px py psi v delta a ddot). px and py
// enter their own rows linearly; v and delta are linear in their own input.
struct JacEntry {
  int row;
  int col;
};
constexpr std::array<JacEntry, 21> kStepJacPattern = {{
    {kPX, 0},  {kPX, 2},  {kPX, 3},  {kPX, 4}, {kPX, 5}, {kPX, 6},    {kPY, 1},
    {kPY, 2},  {kPY, 3},  {kPY, 4},  {kPY, 5}, {kPY, 6}, {kPsi, 2},   {kPsi, 3},
    {kPsi, 4}, {kPsi, 5}, {kPsi, 6}, {kVx, 3}, {kVx, 5}, {kDelta, 4}, {kDelta, 6},
}};

// Hessian pattern of one stage (lower triangle, local indices): the cost diagonal on px, py, and the
// dense lower triangle over (psi, v, delta, a, ddot), where step is non-linear (and the cost diagonal).
struct HessPattern {
  std::array<int, NmpcTranscription::kHessNnzPerStage> row{};
  std::array<int, NmpcTranscription::kHessNnzPerStage> col{};
};
constexpr HessPattern makeHessPattern() {
  HessPattern p;
  int k = 0;
  p.row[k] = 0, p.col[k] = 0, ++k;
  p.row[k] = 1, p.col[k] = 1, ++k;
  for (int r = 2; r < kNz; ++r) {
    for (int c = 2; c <= r; ++c) {
      p.row[k] = r, p.col[k] = c, ++k;
    }
  }
  return p;
}
constexpr HessPattern kHessPattern = makeHessPattern();

// f(s) and d f / d s at the stage vector s = (x, u).
void stepJacobian(const Vec7& s, double h, double wheelbase, model::State* f, Eigen::Matrix<double, kNx, kNz>* jac) {
  model::StateT<Ad> x;
  model::InputT<Ad> u;
  for (int i = 0; i < kNz; ++i) {
    Ad v(s[i], kNz, i);
    if (i < kNx) {
      x[i] = v;
    } else {
      u[i - kNx] = v;
    }
  }
  const model::StateT<Ad> next = model::step<Ad>(x, u, h, wheelbase);
  for (int r = 0; r < kNx; ++r) {
    (*f)[r] = next[r].value();
    jac->row(r) = next[r].derivatives().transpose();
  }
}

// Hessian of mu^T step(s) w.r.t. the stage vector s = (x, u).
Eigen::Matrix<double, kNz, kNz> stepWeightedHessian(const Vec7& s, double h, double wheelbase,
                                                    const Eigen::Matrix<double, kNx, 1>& mu) {
  model::StateT<Ad2> x;
  model::InputT<Ad2> u;
  for (int i = 0; i < kNz; ++i) {
    Ad2 v;
    v.value() = Ad(s[i], kNz, i);
    v.derivatives() = Eigen::Matrix<Ad, kNz, 1>::Constant(Ad(0.0, Vec7::Zero()));
    v.derivatives()[i] = Ad(1.0, Vec7::Zero());
    if (i < kNx) {
      x[i] = v;
    } else {
      u[i - kNx] = v;
    }
  }
  const model::StateT<Ad2> next = model::step<Ad2>(x, u, h, wheelbase);
  Eigen::Matrix<double, kNz, kNz> hess = Eigen::Matrix<double, kNz, kNz>::Zero();
  for (int r = 0; r < kNx; ++r) {
    if (mu[r] == 0.0) continue;
    for (int a = 0; a < kNz; ++a) {
      hess.row(a) += mu[r] * next[r].derivatives()[a].derivatives().transpose();
    }
  }
  return hess;
}

Vec7 stageVector(const double* z, int j) { return Eigen::Map<const Vec7>(z + NmpcTranscription::stateOffset(j)); }

}  // namespace

NmpcTranscription::NmpcTranscription(int horizon_steps, double step_s, double wheelbase_m,
                                     const model::VehicleLimits& limits, const NmpcWeights& weights, double steer_lag_s)
    : n_steps_(std::max(1, horizon_steps)),
      h_(step_s),
      steer_lag_s_(std::max(0.0, steer_lag_s)),
      wheelbase_m_(wheelbase_m),
      limits_(limits),
      w_(weights),
      x_ref_(static_cast<std::size_t>(n_steps_ + 1), model::State::Zero()),
      u_ref_(static_cast<std::size_t>(n_steps_), model::Input::Zero()) {}

void NmpcTranscription::setReference(const model::State& measured, const std::vector<model::State>& x_ref,
                                     const std::vector<model::Input>& u_ref) {
  assert(x_ref.size() == x_ref_.size() && u_ref.size() == u_ref_.size());
  x0_ = measured;
  x_ref_ = x_ref;
  u_ref_ = u_ref;
  // Unwrap: the first reference heading within pi of the measured one, each next within pi of the last.
  double prev = measured[kPsi];
  for (model::State& r : x_ref_) {
    r[kPsi] = prev + geometry::wrapAngle(r[kPsi] - prev);
    prev = r[kPsi];
  }
}

void NmpcTranscription::bounds(double* z_lo, double* z_hi, double* g_lo, double* g_hi, double inf) const {
  for (int j = 0; j <= n_steps_; ++j) {
    const int o = stateOffset(j);
    if (j == 0) {
      for (int i = 0; i < kNx; ++i) z_lo[o + i] = z_hi[o + i] = x0_[i];
    } else {
      // A measured state outside the limits (sensor noise, a plant that overshoots) must not make the
      // problem infeasible: widen the bound to what the fastest admissible input can reach by node j.
      const double tj = h_ * j;
      // delta within the lateral-acceleration limit (a box bound) at the speed the car will have: the
      // plan's, or the plan's speed change from the measured speed where the car is faster than the plan.
      const double v_plan = x_ref_[static_cast<std::size_t>(j)][kVx];
      const double v_bound = std::max({v_plan, x0_[kVx] + v_plan - x_ref_.front()[kVx], 0.0});
      const double limit = model::steerLimit(v_bound, limits_, wheelbase_m_);
      // The wheels lag the command: while it turns at ddot they are steer_lag ddot behind it, and they go
      // on turning by that much once it holds. Bounding delta_j + steer_lag ddot_-1 (the angle the
      // command holds, with the lead of the rate applied last) keeps the wheels, not just the model, inside.
      const double lead = steer_lag_s_ * u_prev_[kSteerRate];
      const double reach = tj * limits_.max_steer_rate_rad_s;
      z_lo[o + kDelta] = std::min(-limit - lead, x0_[kDelta] + reach);
      z_hi[o + kDelta] = std::max(limit - lead, x0_[kDelta] - reach);
      z_lo[o + kPX] = -inf, z_hi[o + kPX] = inf;
      z_lo[o + kPY] = -inf, z_hi[o + kPY] = inf;
      z_lo[o + kPsi] = -inf, z_hi[o + kPsi] = inf;
      z_lo[o + kVx] = std::min(0.0, x0_[kVx] + tj * limits_.max_accel_mps2);
      z_hi[o + kVx] = std::max(limits_.max_speed_mps, x0_[kVx] - tj * limits_.max_decel_mps2);
    }
    if (j < n_steps_) {
      const int q = inputOffset(j);
      z_lo[q + kAccel] = -limits_.max_decel_mps2, z_hi[q + kAccel] = limits_.max_accel_mps2;
      z_lo[q + kSteerRate] = -limits_.max_steer_rate_rad_s, z_hi[q + kSteerRate] = limits_.max_steer_rate_rad_s;
    }
  }
  std::fill(g_lo, g_lo + constraintCount(), 0.0);
  std::fill(g_hi, g_hi + constraintCount(), 0.0);
}

model::Input NmpcTranscription::inputChange(const double* z, int j) const {
  const double* u = z + inputOffset(j);
  const double* before = j == 0 ? u_prev_.data() : z + inputOffset(j - 1);
  return model::Input(u[kAccel] - before[kAccel], u[kSteerRate] - before[kSteerRate]);
}

double NmpcTranscription::objective(const double* z) const {
  double f = 0.0;
  for (int j = 1; j <= n_steps_; ++j) {
    const double* x = z + stateOffset(j);
    const model::State& r = x_ref_[j];
    f += w_.position * ((x[kPX] - r[kPX]) * (x[kPX] - r[kPX]) + (x[kPY] - r[kPY]) * (x[kPY] - r[kPY])) +
         w_.heading * (x[kPsi] - r[kPsi]) * (x[kPsi] - r[kPsi]) + w_.speed * (x[kVx] - r[kVx]) * (x[kVx] - r[kVx]) +
         w_.steer * (x[kDelta] - r[kDelta]) * (x[kDelta] - r[kDelta]);
  }
  for (int j = 0; j < n_steps_; ++j) {
    const double* u = z + inputOffset(j);
    const model::Input& r = u_ref_[j];
    f += w_.accel * (u[kAccel] - r[kAccel]) * (u[kAccel] - r[kAccel]) +
         w_.steer_rate * (u[kSteerRate] - r[kSteerRate]) * (u[kSteerRate] - r[kSteerRate]);
    const model::Input d = inputChange(z, j);
    f += w_.accel_change * d[kAccel] * d[kAccel] + w_.steer_rate_change * d[kSteerRate] * d[kSteerRate];
  }
  return f;
}

void NmpcTranscription::objectiveGradient(const double* z, double* grad) const {
  std::fill(grad, grad + variableCount(), 0.0);
  for (int j = 1; j <= n_steps_; ++j) {
    const int o = stateOffset(j);
    const model::State& r = x_ref_[j];
    grad[o + kPX] = 2.0 * w_.position * (z[o + kPX] - r[kPX]);
    grad[o + kPY] = 2.0 * w_.position * (z[o + kPY] - r[kPY]);
    grad[o + kPsi] = 2.0 * w_.heading * (z[o + kPsi] - r[kPsi]);
    grad[o + kVx] = 2.0 * w_.speed * (z[o + kVx] - r[kVx]);
    grad[o + kDelta] = 2.0 * w_.steer * (z[o + kDelta] - r[kDelta]);
  }
  for (int j = 0; j < n_steps_; ++j) {
    const int q = inputOffset(j);
    const model::Input& r = u_ref_[j];
    grad[q + kAccel] = 2.0 * w_.accel * (z[q + kAccel] - r[kAccel]);
    grad[q + kSteerRate] = 2.0 * w_.steer_rate * (z[q + kSteerRate] - r[kSteerRate]);
  }
  // The input-change terms: + on u_j, - on u_j-1.
  const model::Input change_weight(w_.accel_change, w_.steer_rate_change);
  for (int j = 0; j < n_steps_; ++j) {
    const model::Input d = 2.0 * change_weight.cwiseProduct(inputChange(z, j));
    for (int i = 0; i < kNu; ++i) {
      grad[inputOffset(j) + i] += d[i];
      if (j > 0) grad[inputOffset(j - 1) + i] -= d[i];
    }
  }
}

void NmpcTranscription::constraints(const double* z, double* g) const {
  for (int j = 0; j < n_steps_; ++j) {
    const model::State x = Eigen::Map<const model::State>(z + stateOffset(j));
    const model::Input u = Eigen::Map<const model::Input>(z + inputOffset(j));
    const model::State next = model::step<double>(x, u, h_, wheelbase_m_);
    for (int i = 0; i < kNx; ++i) g[kNx * j + i] = z[stateOffset(j + 1) + i] - next[i];
  }
}

void NmpcTranscription::jacobianStructure(int* rows, int* cols) const {
  int k = 0;
  for (int j = 0; j < n_steps_; ++j) {
    for (const JacEntry& e : kStepJacPattern) {
      rows[k] = kNx * j + e.row;
      cols[k] = stateOffset(j) + e.col;
      ++k;
    }
    for (int i = 0; i < kNx; ++i) {
      rows[k] = kNx * j + i;
      cols[k] = stateOffset(j + 1) + i;
      ++k;
    }
  }
}

void NmpcTranscription::jacobianValues(const double* z, double* values) const {
  int k = 0;
  model::State f;
  Eigen::Matrix<double, kNx, kNz> jac;
  for (int j = 0; j < n_steps_; ++j) {
    stepJacobian(stageVector(z, j), h_, wheelbase_m_, &f, &jac);
    for (const JacEntry& e : kStepJacPattern) values[k++] = -jac(e.row, e.col);
    for (int i = 0; i < kNx; ++i) values[k++] = 1.0;
  }
}

void NmpcTranscription::hessianStructure(int* rows, int* cols) const {
  int k = 0;
  for (int j = 0; j < n_steps_; ++j) {
    for (int e = 0; e < kHessNnzPerStage; ++e) {
      rows[k] = stateOffset(j) + kHessPattern.row[e];
      cols[k] = stateOffset(j) + kHessPattern.col[e];
      ++k;
    }
  }
  for (int i = 0; i < kNx; ++i) {
    rows[k] = cols[k] = stateOffset(n_steps_) + i;
    ++k;
  }
  for (int j = 1; j < n_steps_; ++j) {
    for (int i = 0; i < kNu; ++i) {
      rows[k] = inputOffset(j) + i;
      cols[k] = inputOffset(j - 1) + i;
      ++k;
    }
  }
}

void NmpcTranscription::hessianValues(const double* z, double obj_factor, const double* lambda, double* values) const {
  // Cost: constant diagonal 2 w. The state cost starts at node 1 (x_0 is fixed).
  Vec7 stage_cost;
  stage_cost << w_.position, w_.position, w_.heading, w_.speed, w_.steer, w_.accel, w_.steer_rate;
  stage_cost *= 2.0 * obj_factor;
  // The input-change terms: 2 w on u_j's diagonal from its own change, 2 w more from the next one's (every
  // u_j but the last), -2 w between neighbours.
  model::Input change;
  change << w_.accel_change, w_.steer_rate_change;
  change *= 2.0 * obj_factor;
  int k = 0;
  for (int j = 0; j < n_steps_; ++j) {
    const Eigen::Matrix<double, kNx, 1> mu = Eigen::Map<const Eigen::Matrix<double, kNx, 1>>(lambda + kNx * j);
    // g_j = x_{j+1} - step(x_j, u_j): the constraint part is minus the Hessian of mu^T step.
    Eigen::Matrix<double, kNz, kNz> hess = -stepWeightedHessian(stageVector(z, j), h_, wheelbase_m_, mu);
    for (int i = (j == 0 ? kNx : 0); i < kNz; ++i) hess(i, i) += stage_cost[i];
    for (int i = 0; i < kNu; ++i) hess(kNx + i, kNx + i) += (j + 1 < n_steps_ ? 2.0 : 1.0) * change[i];
    for (int e = 0; e < kHessNnzPerStage; ++e) values[k++] = hess(kHessPattern.row[e], kHessPattern.col[e]);
  }
  for (int i = 0; i < kNx; ++i) values[k++] = stage_cost[i];
  for (int j = 1; j < n_steps_; ++j) {
    for (int i = 0; i < kNu; ++i) values[k++] = -change[i];
  }
}

}  // namespace pfdrive::control
