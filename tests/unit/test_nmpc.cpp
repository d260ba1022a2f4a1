// NMPC tracker: exact derivatives of the transcription, closed-loop tracking, limits, fallback, warm start.
#include <dlfcn.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#if defined(PFDRIVE_MUMPS_REUSE_ANALYSIS)
#include <dmumps_c.h>
#endif

#include "control/blas_libraries.hpp"
#include "control/mumps_calls.hpp"
#include "control/nmpc_tracker.hpp"
#include "control/nmpc_transcription.hpp"
#include "model/vehicle_model.hpp"
#include "planner/planner.hpp"

namespace pfdrive::control {
namespace {

using model::Input;
using model::State;

constexpr double kPeriod = 0.025;  // control period [s]

State makeState(double x, double y, double psi, double v, double delta) {
  State s;
  s << x, y, psi, v, delta;
  return s;
}

// A plan along +x at constant speed: x[k] = (v k dt, 0, 0, v, 0), zero inputs, 40 steps of 0.3 s (12 s).
planner::Trajectory straightPlan(double speed_mps) {
  planner::Trajectory plan;
  plan.t0_s = 0.0;
  plan.dt_s = 0.3;
  for (int k = 0; k <= 40; ++k) plan.x.push_back(makeState(speed_mps * plan.dt_s * k, 0.0, 0.0, speed_mps, 0.0));
  plan.u.assign(40, Input::Zero());
  return plan;
}

// A random transcription point: states near a 10 m/s drive, steering off zero, inputs inside the box.
struct RandomPoint {
  std::vector<double> z, lambda;
};
RandomPoint randomPoint(const NmpcTranscription& tr, std::mt19937& rng, bool straight) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomPoint p;
  p.z.resize(static_cast<std::size_t>(tr.variableCount()));
  p.lambda.resize(static_cast<std::size_t>(tr.constraintCount()));
  for (int j = 0; j <= tr.horizonSteps(); ++j) {
    const int o = NmpcTranscription::stateOffset(j);
    p.z[o + model::kPX] = 10.0 * j + u(rng);
    p.z[o + model::kPY] = u(rng);
    p.z[o + model::kPsi] = 0.5 * u(rng);
    p.z[o + model::kVx] = 10.0 + 3.0 * u(rng);
    p.z[o + model::kDelta] = straight ? 0.0 : 0.2 * u(rng);
    if (j < tr.horizonSteps()) {
      const int q = NmpcTranscription::inputOffset(j);
      p.z[q + model::kAccel] = 2.0 * u(rng);
      p.z[q + model::kSteerRate] = straight ? 0.0 : 0.15 * u(rng);
    }
  }
  for (double& l : p.lambda) l = 5.0 * u(rng);
  return p;
}

NmpcTranscription randomTranscription(std::mt19937& rng) {
  const int n_steps = 4;
  // Every weight different and non-zero, the input-change terms included (from a previous input of their own).
  NmpcTranscription tr(n_steps, 0.1, 2.7, model::VehicleLimits{}, NmpcWeights{1.3, 0.7, 0.9, 2.1, 0.3, 1.7, 0.8, 2.4});
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<State> x_ref;
  std::vector<Input> u_ref;
  for (int j = 0; j <= n_steps; ++j) x_ref.push_back(makeState(10.0 * j, u(rng), 0.3 * u(rng), 10.0, 0.1 * u(rng)));
  for (int j = 0; j < n_steps; ++j) u_ref.push_back(Input(u(rng), 0.1 * u(rng)));
  tr.setReference(x_ref.front(), x_ref, u_ref);
  tr.setPreviousInput(Input(u(rng), 0.1 * u(rng)));
  return tr;
}

Eigen::MatrixXd denseJacobian(const NmpcTranscription& tr, const std::vector<double>& z) {
  const int nnz = tr.jacobianNnz();
  std::vector<int> rows(nnz), cols(nnz);
  std::vector<double> vals(nnz);
  tr.jacobianStructure(rows.data(), cols.data());
  tr.jacobianValues(z.data(), vals.data());
  Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(tr.constraintCount(), tr.variableCount());
  for (int k = 0; k < nnz; ++k) jac(rows[k], cols[k]) += vals[k];
  return jac;
}

// The full symmetric Hessian from the lower-triangle triplets.
Eigen::MatrixXd denseHessian(const NmpcTranscription& tr, const std::vector<double>& z, double obj_factor,
                             const std::vector<double>& lambda) {
  const int nnz = tr.hessianNnz();
  std::vector<int> rows(nnz), cols(nnz);
  std::vector<double> vals(nnz);
  tr.hessianStructure(rows.data(), cols.data());
  tr.hessianValues(z.data(), obj_factor, lambda.data(), vals.data());
  Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(tr.variableCount(), tr.variableCount());
  for (int k = 0; k < nnz; ++k) {
    EXPECT_GE(rows[k], cols[k]) << "Ipopt wants the lower triangle";
    hess(rows[k], cols[k]) += vals[k];
    if (rows[k] != cols[k]) hess(cols[k], rows[k]) += vals[k];
  }
  return hess;
}

void expectDerivativesMatchFiniteDifferences(bool straight, unsigned seed) {
  std::mt19937 rng(seed);
  const NmpcTranscription tr = randomTranscription(rng);
  const RandomPoint p = randomPoint(tr, rng, straight);
  const int n = tr.variableCount();
  const int m = tr.constraintCount();
  const double obj_factor = 0.8;

  // Constraint Jacobian against central differences of g: error O(h^2) ~ 1e-12 plus roundoff ~ 1e-10.
  const Eigen::MatrixXd jac = denseJacobian(tr, p.z);
  Eigen::MatrixXd jac_fd(m, n);
  const double h1 = 1e-6;
  std::vector<double> gp(m), gm(m);
  for (int i = 0; i < n; ++i) {
    std::vector<double> zp = p.z, zm = p.z;
    zp[i] += h1;
    zm[i] -= h1;
    tr.constraints(zp.data(), gp.data());
    tr.constraints(zm.data(), gm.data());
    for (int r = 0; r < m; ++r) jac_fd(r, i) = (gp[r] - gm[r]) / (2.0 * h1);
  }
  EXPECT_LT((jac - jac_fd).cwiseAbs().maxCoeff(), 1e-6);

  // Objective gradient against central differences of f.
  std::vector<double> grad(n);
  tr.objectiveGradient(p.z.data(), grad.data());
  for (int i = 0; i < n; ++i) {
    std::vector<double> zp = p.z, zm = p.z;
    zp[i] += h1;
    zm[i] -= h1;
    EXPECT_NEAR(grad[i], (tr.objective(zp.data()) - tr.objective(zm.data())) / (2.0 * h1), 1e-4) << "i=" << i;
  }

  // Lagrangian Hessian against second central differences of L = obj_factor f + lambda^T g, computed in
  // plain doubles: truncation O(h^2) ~ 1e-8, roundoff ~ eps |L| / h^2 ~ 1e-6 for h = 1e-4.
  auto lagrangian = [&](const std::vector<double>& z) {
    std::vector<double> g(m);
    tr.constraints(z.data(), g.data());
    double l = obj_factor * tr.objective(z.data());
    for (int r = 0; r < m; ++r) l += p.lambda[r] * g[r];
    return l;
  };
  const Eigen::MatrixXd hess = denseHessian(tr, p.z, obj_factor, p.lambda);
  const double h2 = 1e-4;
  double max_err = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k <= i; ++k) {
      auto at = [&](double si, double sk) {
        std::vector<double> z = p.z;
        z[i] += si * h2;
        z[k] += sk * h2;
        return lagrangian(z);
      };
      const double fd = (at(1, 1) - at(1, -1) - at(-1, 1) + at(-1, -1)) / (4.0 * h2 * h2);
      max_err = std::max(max_err, std::abs(fd - hess(i, k)));
    }
  }
  EXPECT_LT(max_err, 1e-3);
  // And the exact Hessian is not trivially zero in the dynamics part.
  EXPECT_GT(hess.cwiseAbs().maxCoeff(), 1.0);
}

TEST(NmpcTranscription, DerivativesMatchFiniteDifferencesAtARandomPoint) {
  expectDerivativesMatchFiniteDifferences(/*straight=*/false, 7u);
  expectDerivativesMatchFiniteDifferences(/*straight=*/false, 12345u);
}

TEST(NmpcTranscription, DerivativesMatchFiniteDifferencesWhenDrivingStraight) {
  // delta = 0 and delta_dot = 0: the model's sinc takes its small-argument branch.
  expectDerivativesMatchFiniteDifferences(/*straight=*/true, 99u);
}

TEST(NmpcTranscription, FixesTheMeasuredStateAndBoundsInputsAndStates) {
  const model::VehicleLimits lim;
  NmpcTranscription tr(3, 0.1, 2.7, lim, NmpcWeights{});
  const State x0 = makeState(1, 2, 3, 4, 0.1);
  tr.setReference(x0, std::vector<State>(4, x0), std::vector<Input>(3, Input::Zero()));
  std::vector<double> lo(tr.variableCount()), hi(tr.variableCount()), glo(tr.constraintCount()),
      ghi(tr.constraintCount());
  tr.bounds(lo.data(), hi.data(), glo.data(), ghi.data(), 1e20);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(lo[i], x0[i]);
    EXPECT_EQ(hi[i], x0[i]);
  }
  EXPECT_EQ(lo[NmpcTranscription::inputOffset(1) + model::kAccel], -lim.max_decel_mps2);
  EXPECT_EQ(hi[NmpcTranscription::inputOffset(1) + model::kSteerRate], lim.max_steer_rate_rad_s);
  EXPECT_EQ(hi[NmpcTranscription::stateOffset(2) + model::kDelta], lim.max_steer_rad);
  EXPECT_EQ(lo[NmpcTranscription::stateOffset(2) + model::kVx], 0.0);
  EXPECT_EQ(hi[NmpcTranscription::stateOffset(2) + model::kVx], lim.max_speed_mps);
}

// The steering bound allows for the wheels' lag behind a turning command, and for a car faster than its plan.
TEST(NmpcTranscription, SteeringBoundHoldsTheWheelsThroughTheLagAndAtTheCarsOwnSpeed) {
  model::VehicleLimits lim;
  lim.max_lat_accel_mps2 = 4.0;
  const double lag_s = 0.1;
  const double plan_v = 14.0;
  const double limit = model::steerLimit(plan_v, lim, 2.7);
  auto steerBounds = [&](double measured_v, double rate_applied) {
    NmpcTranscription tr(3, 0.1, 2.7, lim, NmpcWeights{}, lag_s);
    tr.setReference(makeState(0, 0, 0, measured_v, 0.0), std::vector<State>(4, makeState(0, 0, 0, plan_v, 0.0)),
                    std::vector<Input>(3, Input::Zero()));
    Input applied = Input::Zero();
    applied[model::kSteerRate] = rate_applied;
    tr.setPreviousInput(applied);
    std::vector<double> lo(tr.variableCount()), hi(tr.variableCount()), glo(tr.constraintCount()),
        ghi(tr.constraintCount());
    tr.bounds(lo.data(), hi.data(), glo.data(), ghi.data(), 1e20);
    const int o = NmpcTranscription::stateOffset(2) + model::kDelta;
    return std::pair{lo[o], hi[o]};
  };
  // At the plan's speed with the command holding: the limit itself.
  EXPECT_DOUBLE_EQ(steerBounds(plan_v, 0.0).second, limit);
  EXPECT_DOUBLE_EQ(steerBounds(plan_v, 0.0).first, -limit);
  // Turning left at 0.05 rad/s: the wheels will go on by lag * rate, so the model's angle stops that much short.
  EXPECT_NEAR(steerBounds(plan_v, 0.05).second, limit - lag_s * 0.05, 1e-12);
  EXPECT_NEAR(steerBounds(plan_v, 0.05).first, -limit - lag_s * 0.05, 1e-12);
  // 0.5 m/s faster than the plan: the limit at the car's speed, the tighter.
  EXPECT_NEAR(steerBounds(plan_v + 0.5, 0.0).second, model::steerLimit(plan_v + 0.5, lim, 2.7), 1e-12);
  // Slower than the plan: still the plan's.
  EXPECT_DOUBLE_EQ(steerBounds(plan_v - 0.5, 0.0).second, limit);
}

struct LoopSummary {
  State final_state;
  std::vector<Input> applied;
  long solved = 0;
  bool inputs_within_limits = true;
  bool states_admissible = true;
};

// Closed loop: the tracker's input applied for one control period with the model, `steps` times.
LoopSummary runClosedLoop(NmpcTracker& tracker, State x, const planner::Trajectory& plan, int steps,
                          const model::VehicleParams& vp) {
  LoopSummary s;
  const auto& lim = vp.limits;
  constexpr double kTol = 1e-12;
  for (int k = 0; k < steps; ++k) {
    const TrackResult r = tracker.solve(k * kPeriod, x, plan);
    s.solved += r.status == TrackStatus::kSolved;
    const Input& u = r.u;
    s.applied.push_back(u);
    if (!u.allFinite() || u[model::kAccel] > lim.max_accel_mps2 + kTol ||
        u[model::kAccel] < -lim.max_decel_mps2 - kTol ||
        std::abs(u[model::kSteerRate]) > lim.max_steer_rate_rad_s + kTol) {
      s.inputs_within_limits = false;
    }
    x = model::step(x, u, kPeriod, vp);
    if (!model::isAdmissible(x, vp)) s.states_admissible = false;
  }
  s.final_state = x;
  return s;
}

TEST(NmpcTracker, ConvergesToAStraightLineFromALateralOffset) {
  // Plan along +x at 10 m/s; start 0.5 m to the left of it. After 200 periods (5 s) |y| < 5 cm and
  // v = 10 m/s, with every solve converged.
  const model::VehicleParams vp;
  NmpcTracker tracker(NmpcParams{}, vp);
  const LoopSummary s = runClosedLoop(tracker, makeState(0, 0.5, 0, 10, 0), straightPlan(10.0), 200, vp);
  EXPECT_LT(std::abs(s.final_state[model::kPY]), 0.05);
  EXPECT_NEAR(s.final_state[model::kVx], 10.0, 0.05);
  EXPECT_NEAR(s.final_state[model::kPsi], 0.0, 0.01);
  EXPECT_EQ(s.solved, 200);
  EXPECT_EQ(tracker.failures(), 0);
}

#if defined(PFDRIVE_MUMPS_NO_SAVE_SIZE)
// MUMPS's calls of its save-file size reach this executable's replacement (nmpc_tracker.cpp), not libdmumps's own,
// and the solves above converge with it.
TEST(NmpcTracker, MumpsSaveSizeIsThisExecutablesReplacement) {
  void* found = dlsym(RTLD_DEFAULT, "__dmumps_save_restore_MOD_dmumps_compute_memory_save");
  ASSERT_NE(found, nullptr);
  Dl_info where{};
  ASSERT_NE(dladdr(found, &where), 0);
  ASSERT_NE(where.dli_fname, nullptr);
  EXPECT_EQ(std::string(where.dli_fname).find("mumps"), std::string::npos) << where.dli_fname;
}
#endif

#if defined(PFDRIVE_MUMPS_REUSE_ANALYSIS)
// Ipopt asks MUMPS for a new analysis at every solve; all but the first are answered with the last one
// (mumps_calls.hpp), and the closed loop applies the same inputs, bit for bit, as with MUMPS's own analysis at
// every solve.
// The build pins Netlib's reference BLAS and LAPACK (control/blas_libraries.hpp), and they are what MUMPS and
// Ipopt call in this executable, whatever libblas.so.3 and liblapack.so.3 point at.
TEST(NmpcTracker, RunsOnTheReferenceBlasAndLapackTheBuildPinned) {
  const control::LinearAlgebraLibraries libs = control::linearAlgebraLibraries();
  ASSERT_FALSE(libs.reference_blas.empty()) << "the build found no reference BLAS (Debian: libblas3)";
  ASSERT_FALSE(libs.reference_lapack.empty()) << "the build found no reference LAPACK (Debian: liblapack3)";
  EXPECT_EQ(libs.blas, libs.reference_blas);
  EXPECT_EQ(libs.lapack, libs.reference_lapack);
  EXPECT_TRUE(libs.reference);
}

TEST(NmpcTracker, RepeatedMumpsAnalysesAreAnsweredWithTheLastOneAndChangeNothing) {
  ASSERT_TRUE(mumps::analysisReuseBuilt());
  const model::VehicleParams vp;
  constexpr int kSteps = 120;
  const auto loop = [&](bool reuse) {
    mumps::setAnalysisReuse(reuse);
    NmpcTracker tracker(NmpcParams{}, vp);
    const mumps::AnalysisCounts before = mumps::analysisCounts();
    LoopSummary s = runClosedLoop(tracker, makeState(0, 1.0, 0.05, 9, 0), straightPlan(11.0), kSteps, vp);
    const mumps::AnalysisCounts after = mumps::analysisCounts();
    mumps::setAnalysisReuse(true);
    return std::tuple{s, after.run - before.run, after.reused - before.reused};
  };
  const auto [own, own_run, own_reused] = loop(false);
  const auto [kept, kept_run, kept_reused] = loop(true);
  EXPECT_GE(own_run, kSteps);
  EXPECT_EQ(own_reused, 0);
  EXPECT_LE(kept_run, 2);
  EXPECT_GE(kept_reused, kSteps - 2);
  EXPECT_EQ(kept.solved, kSteps);
  EXPECT_EQ(kept.solved, own.solved);
  ASSERT_EQ(kept.applied.size(), own.applied.size());
  for (std::size_t k = 0; k < own.applied.size(); ++k) {
    ASSERT_EQ(kept.applied[k], own.applied[k]) << "period " << k;
  }
  EXPECT_EQ(kept.final_state, own.final_state);
}

// Measured states that jump 6 m across the plan, 0.6 rad and down to 2 m/s every 0.5 s: Ipopt's restoration phase
// runs (its own MUMPS instance), every solve still converges, and the inputs are those with MUMPS's own analysis
// at every call.
// MUMPS's analysis amalgamates the tree of the KKT matrix more than its own default does (mumps_calls.hpp):
// fewer nodes, every solve converges, and the inputs are those of MUMPS's own setting but for rounding.
TEST(NmpcTracker, MumpsAmalgamatesTheKktTreeAndTracksAsWithItsOwnSetting) {
  ASSERT_TRUE(mumps::analysisReuseBuilt());
  const model::VehicleParams vp;
  constexpr int kSteps = 120;
  const auto loop = [&](int nemin) {
    mumps::setNodeAmalgamation(nemin);
    NmpcTracker tracker(NmpcParams{}, vp);
    LoopSummary s = runClosedLoop(tracker, makeState(0, 1.0, 0.05, 9, 0), straightPlan(11.0), kSteps, vp);
    mumps::setNodeAmalgamation(mumps::kNodeAmalgamation);
    return std::pair{s, mumps::analysisCounts().last_tree_nodes};
  };
  const auto [own, own_nodes] = loop(0);
  const auto [merged, merged_nodes] = loop(mumps::kNodeAmalgamation);
  EXPECT_GT(own_nodes, 0);
  EXPECT_LT(merged_nodes, own_nodes);  // 47 against 69 at N = 10
  EXPECT_EQ(own.solved, kSteps);
  EXPECT_EQ(merged.solved, kSteps);
  EXPECT_TRUE(merged.inputs_within_limits);
  ASSERT_EQ(merged.applied.size(), own.applied.size());
  double max_diff = 0.0;
  for (std::size_t k = 0; k < own.applied.size(); ++k) {
    max_diff = std::max(max_diff, (merged.applied[k] - own.applied[k]).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(max_diff, 1e-9);  // 1.2e-14 measured
  EXPECT_LT((merged.final_state - own.final_state).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(NmpcTracker, JumpsOfTheMeasuredStateConvergeAndAnalysisReuseChangesNothing) {
  ASSERT_TRUE(mumps::analysisReuseBuilt());
  const model::VehicleParams vp;
  const auto loop = [&](bool reuse) {
    mumps::setAnalysisReuse(reuse);
    NmpcTracker tracker(NmpcParams{}, vp);
    const planner::Trajectory plan = straightPlan(10.0);
    State x = makeState(0, 0, 0, 10, 0);
    std::vector<Input> applied;
    long solved = 0;
    for (int k = 0; k < 200; ++k) {
      if (k % 20 == 10) {
        x[model::kPY] += k % 40 == 10 ? 6.0 : -6.0;
        x[model::kPsi] += 0.6;
        x[model::kVx] = 2.0;
      }
      const TrackResult r = tracker.solve(k * kPeriod, x, plan);
      solved += r.status == TrackStatus::kSolved;
      applied.push_back(r.u);
      x = model::step(x, r.u, kPeriod, vp);
    }
    mumps::setAnalysisReuse(true);
    EXPECT_EQ(tracker.failures(), 0);
    return std::pair{solved, applied};
  };
  const auto [own_solved, own] = loop(false);
  const auto [kept_solved, kept] = loop(true);
  EXPECT_EQ(own_solved, 200);
  EXPECT_EQ(kept_solved, 200);
  ASSERT_EQ(kept.size(), own.size());
  for (std::size_t k = 0; k < own.size(); ++k) ASSERT_EQ(kept[k], own[k]) << "period " << k;
}

// The interposed dmumps_c on a matrix of its own: an analysis of the same entries is answered with the last one,
// one of other entries or other controls is MUMPS's, and every solve is right.
TEST(NmpcTracker, MumpsAnalysisIsKeptOnlyForTheSameEntriesAndControls) {
  DMUMPS_STRUC_C id{};
  id.sym = 2;  // symmetric, not necessarily definite
  id.par = 1;
  id.comm_fortran = -987654;  // MUMPS's USE_COMM_WORLD
  id.job = -1;
  dmumps_c(&id);
  ASSERT_EQ(id.info[0], 0);
  id.icntl[0] = -1;  // no output
  id.icntl[1] = -1;
  id.icntl[2] = -1;
  id.icntl[3] = 0;
  id.icntl[5] = 0;
  id.icntl[7] = 0;
  // [[4, 1, 0], [1, 3, 0], [0, 0, 2]], the lower triangle; then a second structure with the (3, 1) entry.
  std::vector<MUMPS_INT> irn{1, 2, 2, 3}, jcn{1, 1, 2, 3};
  std::vector<double> a{4.0, 1.0, 3.0, 2.0};
  id.n = 3;
  id.nz = 4;
  id.irn = irn.data();
  id.jcn = jcn.data();
  id.a = a.data();
  const auto analyse = [&] {
    const mumps::AnalysisCounts before = mumps::analysisCounts();
    id.job = 1;
    dmumps_c(&id);
    EXPECT_EQ(id.info[0], 0);
    const mumps::AnalysisCounts after = mumps::analysisCounts();
    return std::pair{after.run - before.run, after.reused - before.reused};
  };
  const auto solve = [&](std::vector<double> rhs) {
    id.job = 2;
    dmumps_c(&id);
    EXPECT_EQ(id.info[0], 0);
    id.rhs = rhs.data();
    id.job = 3;
    dmumps_c(&id);
    EXPECT_EQ(id.info[0], 0);
    return rhs;
  };
  EXPECT_EQ(analyse(), (std::pair<std::int64_t, std::int64_t>{1, 0}));
  std::vector<double> x = solve({5.0, 4.0, 2.0});  // x = (1, 1, 1)
  for (double v : x) EXPECT_NEAR(v, 1.0, 1e-14);
  // The same entries in new arrays, new values: kept, and the factorisation is of the new values.
  std::vector<MUMPS_INT> irn2 = irn, jcn2 = jcn;
  id.irn = irn2.data();
  id.jcn = jcn2.data();
  a = {2.0, 0.0, 1.0, 4.0};
  EXPECT_EQ(analyse(), (std::pair<std::int64_t, std::int64_t>{0, 1}));
  x = solve({2.0, 3.0, 8.0});  // x = (1, 3, 2)
  EXPECT_NEAR(x[0], 1.0, 1e-14);
  EXPECT_NEAR(x[1], 3.0, 1e-14);
  EXPECT_NEAR(x[2], 2.0, 1e-14);
  // Another entry: MUMPS's own analysis.
  irn2 = {1, 2, 2, 3, 3};
  jcn2 = {1, 1, 2, 1, 3};
  a = {4.0, 1.0, 3.0, 1.0, 2.0};
  id.nz = 5;
  id.irn = irn2.data();
  id.jcn = jcn2.data();
  id.a = a.data();
  EXPECT_EQ(analyse(), (std::pair<std::int64_t, std::int64_t>{1, 0}));
  x = solve({6.0, 4.0, 3.0});  // x = (1, 1, 1)
  for (double v : x) EXPECT_NEAR(v, 1.0, 1e-14);
  // Other controls (the memory margin): MUMPS's own again; then the same once more: kept.
  id.icntl[13] += 10;
  EXPECT_EQ(analyse(), (std::pair<std::int64_t, std::int64_t>{1, 0}));
  EXPECT_EQ(analyse(), (std::pair<std::int64_t, std::int64_t>{0, 1}));
  // A value-based permutation reads the values: never kept.
  id.icntl[5] = 7;
  EXPECT_EQ(analyse(), (std::pair<std::int64_t, std::int64_t>{1, 0}));
  EXPECT_EQ(analyse(), (std::pair<std::int64_t, std::int64_t>{1, 0}));
  id.job = -2;
  dmumps_c(&id);
}
#endif

TEST(NmpcTracker, AppliedInputsStayWithinTheLimits) {
  const model::VehicleParams vp;
  const auto& lim = vp.limits;
  {
    NmpcTracker tracker(NmpcParams{}, vp);
    const LoopSummary s = runClosedLoop(tracker, makeState(0, 0.5, 0, 10, 0), straightPlan(10.0), 200, vp);
    EXPECT_TRUE(s.inputs_within_limits);
    EXPECT_TRUE(s.states_admissible);
  }
  {
    // A plan that demands more than the limits: 3x the acceleration and steering rate, from a start 2 m
    // off the plan; its states are the unconstrained rollout (so they leave the speed and steer limits).
    planner::Trajectory plan;
    plan.dt_s = 0.3;
    State x = makeState(0, 0, 0, 12, 0);
    plan.x.push_back(x);
    for (int k = 0; k < 20; ++k) {
      const Input u(3.0 * lim.max_accel_mps2, (k < 10 ? 3.0 : -3.0) * lim.max_steer_rate_rad_s);
      plan.u.push_back(u);
      x = model::step<double>(x, u, plan.dt_s, vp.geometry.wheelbase_m);
      plan.x.push_back(x);
    }
    NmpcTracker tracker(NmpcParams{}, vp);
    const LoopSummary s = runClosedLoop(tracker, makeState(0, -2.0, 0.1, 12, 0), plan, 200, vp);
    EXPECT_TRUE(s.inputs_within_limits);
    EXPECT_TRUE(s.states_admissible);
    EXPECT_TRUE(s.final_state.allFinite());
  }
}

TEST(NmpcTracker, ForcedIpoptFailureFallsBackAndIsCounted) {
  const model::VehicleParams vp;
  const planner::Trajectory plan = straightPlan(10.0);
  const State x0 = makeState(0, 0.5, 0, 10, 0);
  {
    // max_iterations = 0: Ipopt stops before its first iteration. Without a previous solution the plan's
    // feed-forward input is applied (here zero).
    NmpcParams p;
    p.max_iterations = 0;
    NmpcTracker tracker(p, vp);
    const TrackResult r = tracker.solve(0.0, x0, plan);
    EXPECT_EQ(r.status, TrackStatus::kFallbackFeedforward);
    EXPECT_TRUE(r.u.allFinite());
    EXPECT_EQ(r.u, model::clampInput(x0, plan.inputAt(0.0), kPeriod, vp));
    EXPECT_EQ(tracker.failures(), 1);
    tracker.solve(kPeriod, x0, plan);
    EXPECT_EQ(tracker.failures(), 2);
  }
  {
    // After a converged solve, a forced failure applies that solution's input one period later.
    NmpcTracker tracker(NmpcParams{}, vp);
    const TrackResult first = tracker.solve(0.0, x0, plan);
    ASSERT_EQ(first.status, TrackStatus::kSolved);
    tracker.forceFailures(1);
    const State x1 = model::step(x0, first.u, kPeriod, vp);
    const TrackResult r = tracker.solve(kPeriod, x1, plan);
    EXPECT_EQ(r.status, TrackStatus::kFallbackShifted);
    EXPECT_TRUE(r.u.allFinite());
    // u_0 is held over the first 0.1 s interval, so 25 ms later the shifted input is 3/4 u_0 + 1/4 u_1.
    const Input expected = 0.75 * first.predicted_u[0] + 0.25 * first.predicted_u[1];
    EXPECT_NEAR((r.u - model::clampInput(x1, expected, kPeriod, vp)).norm(), 0.0, 1e-12);
    EXPECT_EQ(tracker.failures(), 1);
    // The next solve (cold, as the warm start is dropped after a failure) converges again.
    EXPECT_EQ(tracker.solve(2 * kPeriod, model::step(x1, r.u, kPeriod, vp), plan).status, TrackStatus::kSolved);
    EXPECT_EQ(tracker.failures(), 1);
  }
  {
    // A non-finite measurement is a failure as well, and still gives finite inputs.
    NmpcTracker tracker(NmpcParams{}, vp);
    State bad = x0;
    bad[model::kPY] = std::nan("");
    const TrackResult r = tracker.solve(0.0, bad, plan);
    EXPECT_NE(r.status, TrackStatus::kSolved);
    EXPECT_TRUE(r.u.allFinite());
    EXPECT_EQ(tracker.failures(), 1);
  }
}

TEST(NmpcTracker, SolvePeriodHoldsTheLastSolutionBetweenSolves) {
  const model::VehicleParams vp;
  const planner::Trajectory plan = straightPlan(10.0);
  const State x0 = makeState(0, 0.5, 0, 10, 0);
  NmpcParams p;
  p.solve_period_s = 0.05;  // every other period of 25 ms
  NmpcTracker tracker(p, vp);
  const TrackResult first = tracker.solve(0.0, x0, plan);
  ASSERT_EQ(first.status, TrackStatus::kSolved);
  // 25 ms later: no solve; the solution's input 1/4 of the way from u_0 to u_1 (as the shifted fallback).
  const State x1 = model::step(x0, first.u, kPeriod, vp);
  const TrackResult held = tracker.solve(kPeriod, x1, plan);
  EXPECT_EQ(held.status, TrackStatus::kHeld);
  EXPECT_EQ(held.iterations, 0);
  const Input expected = 0.75 * first.predicted_u[0] + 0.25 * first.predicted_u[1];
  EXPECT_NEAR((held.u - model::clampInput(x1, expected, kPeriod, vp)).norm(), 0.0, 1e-12);
  // 50 ms after the solve: a new one.
  EXPECT_EQ(tracker.solve(2 * kPeriod, model::step(x1, held.u, kPeriod, vp), plan).status, TrackStatus::kSolved);
  // A new plan is solved for at once.
  planner::Trajectory next = plan;
  next.t0_s = 3 * kPeriod;
  EXPECT_EQ(tracker.solve(3 * kPeriod, x1, next).status, TrackStatus::kSolved);
  EXPECT_EQ(tracker.failures(), 0);
}

TEST(NmpcTracker, WarmStartNeedsFewerIterationsThanCold) {
  const model::VehicleParams vp;
  const planner::Trajectory plan = straightPlan(10.0);
  const State x0 = makeState(0, 0.5, 0, 10, 0);
  auto secondCall = [&](bool warm) {
    NmpcParams p;
    p.warm_start = warm;
    NmpcTracker tracker(p, vp);
    const TrackResult first = tracker.solve(0.0, x0, plan);
    EXPECT_EQ(first.status, TrackStatus::kSolved);
    EXPECT_FALSE(first.warm_started);
    const TrackResult second = tracker.solve(kPeriod, model::step(x0, first.u, kPeriod, vp), plan);
    EXPECT_EQ(second.status, TrackStatus::kSolved);
    EXPECT_EQ(second.warm_started, warm);
    return second.iterations;
  };
  const int warm = secondCall(true);
  const int cold = secondCall(false);
  EXPECT_LT(warm, cold) << "warm " << warm << " cold " << cold;
}

TEST(NmpcTracker, ResetForgetsTheWarmStart) {
  const model::VehicleParams vp;
  NmpcTracker tracker(NmpcParams{}, vp);
  const planner::Trajectory plan = straightPlan(10.0);
  const State x0 = makeState(0, 0.5, 0, 10, 0);
  tracker.solve(0.0, x0, plan);
  EXPECT_TRUE(tracker.solve(kPeriod, x0, plan).warm_started);
  tracker.reset();
  EXPECT_FALSE(tracker.solve(2 * kPeriod, x0, plan).warm_started);
}

TEST(NmpcTracker, SlowSolvesChangeNothingWithoutTheCpuCap) {
  // Deterministic mode (no cpu_cap): 40 periods whose every Ipopt iteration also burns 15 ms of CPU, 1.5x
  // the 10 ms cap, give bit for bit the inputs of the same loop at full speed, with no failure.
  const model::VehicleParams vp;
  const planner::Trajectory plan = straightPlan(10.0);
  NmpcTracker fast(NmpcParams{}, vp);
  NmpcTracker slow(NmpcParams{}, vp);
  slow.slowSolves(40, 0.015);
  State xf = makeState(0, 0.5, 0, 10, 0);
  State xs = xf;
  for (int k = 0; k < 40; ++k) {
    const TrackResult a = fast.solve(k * kPeriod, xf, plan);
    const TrackResult b = slow.solve(k * kPeriod, xs, plan);
    ASSERT_EQ(a.status, TrackStatus::kSolved) << "period " << k;
    ASSERT_EQ(b.status, TrackStatus::kSolved) << "period " << k;
    ASSERT_EQ(a.u, b.u) << "period " << k;
    ASSERT_EQ(a.iterations, b.iterations) << "period " << k;
    xf = model::step(xf, a.u, kPeriod, vp);
    xs = model::step(xs, b.u, kPeriod, vp);
  }
  EXPECT_EQ(slow.failures(), 0);
}

TEST(NmpcTracker, SlowSolvesRunOutOfTheCpuCapInRealTimeMode) {
  // Real-time mode (cpu_cap): the first Ipopt iteration of each slowed solve burns 1 s against a 0.5 s cap,
  // so each of the 2 slowed solves stops and falls back; the solves before and after them (a few ms of CPU)
  // converge. The cap is wide: a loaded or virtual machine may charge a solve far more CPU time than it used.
  const model::VehicleParams vp;
  const planner::Trajectory plan = straightPlan(10.0);
  NmpcParams p;
  p.cpu_cap = true;
  p.max_cpu_s = 0.5;
  NmpcTracker tracker(p, vp);
  State x = makeState(0, 0.5, 0, 10, 0);
  const TrackResult first = tracker.solve(0.0, x, plan);
  ASSERT_EQ(first.status, TrackStatus::kSolved);
  x = model::step(x, first.u, kPeriod, vp);
  tracker.slowSolves(2, 1.0);
  for (int k = 1; k <= 2; ++k) {
    const TrackResult r = tracker.solve(k * kPeriod, x, plan);
    EXPECT_EQ(r.status, TrackStatus::kFallbackShifted) << "period " << k;
    x = model::step(x, r.u, kPeriod, vp);
  }
  EXPECT_EQ(tracker.failures(), 2);
  EXPECT_EQ(tracker.solve(3 * kPeriod, x, plan).status, TrackStatus::kSolved);
}

TEST(NmpcTracker, FirstSolveConvergesFromThePlanInFewIterations) {
  // The cold first solve starts from the plan: 0.2 m off a lane-change plan it converges in a handful of
  // iterations, not the dozens an uninformed start needs.
  const model::VehicleParams vp;
  const planner::Trajectory plan = straightPlan(10.0);
  NmpcTracker tracker(NmpcParams{}, vp);
  const TrackResult r = tracker.solve(0.0, makeState(0, 0.2, 0, 10, 0), plan);
  ASSERT_EQ(r.status, TrackStatus::kSolved);
  EXPECT_FALSE(r.warm_started);
  EXPECT_LE(r.iterations, 8);
}

}  // namespace
}  // namespace pfdrive::control
