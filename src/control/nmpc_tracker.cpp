#include "control/nmpc_tracker.hpp"

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "control/nmpc_transcription.hpp"

// Ipopt's clocks, for its timing statistics and its max_cpu_time test. Ipopt 3.11 reads its CPU and system time
// (getrusage, a system call) at the start and end of every timed task, dozens of times per iteration: a fifth
// of a closed-loop run's wall time went there. This executable's definitions take the place of libipopt's,
// and no clock is read: the statistics are not used, and max_cpu_time (set to 1e6 s below) decides nothing. The
// real-time budget of a solve is kept by intermediate_callback with its own clock.
namespace Ipopt {
Number CpuTime() { return 0.0; }
Number SysTime() { return 0.0; }
Number WallclockTime() { return 0.0; }
}  // namespace Ipopt

namespace pfdrive::control {

const char* trackStatusName(TrackStatus s) {
  switch (s) {
    case TrackStatus::kSolved:
      return "solved";
    case TrackStatus::kHeld:
      return "held";
    case TrackStatus::kFallbackShifted:
      return "fallback_shifted";
    case TrackStatus::kFallbackFeedforward:
      return "fallback_feedforward";
  }
  return "?";
}

namespace {

using Ipopt::Index;
using Ipopt::Number;
constexpr int kNx = model::kStateDim;
constexpr int kNu = model::kInputDim;
constexpr int kNz = NmpcTranscription::kNodeDim;
constexpr double kInf = 1e20;  // beyond Ipopt's nlp_{lower,upper}_bound_inf (1e19): no bound
// The cold start's barrier parameter and how far inside its bounds it puts a variable. 1e-3 measured
// best over 1e-1..1e-5 on BM_NmpcFirstSolve: smaller is faster on the plan and slower 0.7 m off it.
constexpr double kColdMu = 1e-3;
constexpr double kColdBoundPush = 1e-4;

// A primal-dual point of the NLP, in Ipopt's layout.
struct PrimalDual {
  std::vector<double> z, z_lo, z_hi, lambda;
  void resize(int n, int m) {
    z.assign(static_cast<std::size_t>(n), 0.0);
    z_lo.assign(static_cast<std::size_t>(n), 0.0);
    z_hi.assign(static_cast<std::size_t>(n), 0.0);
    lambda.assign(static_cast<std::size_t>(m), 0.0);
  }
  bool allFinite() const {
    auto finite = [](const std::vector<double>& v) {
      return std::all_of(v.begin(), v.end(), [](double d) { return std::isfinite(d); });
    };
    return finite(z) && finite(z_lo) && finite(z_hi) && finite(lambda);
  }
};

// The Ipopt view of the transcription: forwards every callback, takes its start point from `start` and
// writes the final iterate to `solution`.
class TrackingNlp final : public Ipopt::TNLP {
 public:
  TrackingNlp(const NmpcTranscription& tr, const PrimalDual& start, PrimalDual& solution)
      : tr_(tr), start_(start), solution_(solution) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = tr_.variableCount();
    m = tr_.constraintCount();
    nnz_jac_g = tr_.jacobianNnz();
    nnz_h_lag = tr_.hessianNnz();
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    tr_.bounds(x_l, x_u, g_l, g_u, kInf);
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override {
    if (init_x) std::copy_n(start_.z.begin(), n, x);
    if (init_z) {
      std::copy_n(start_.z_lo.begin(), n, z_L);
      std::copy_n(start_.z_hi.begin(), n, z_U);
    }
    if (init_lambda) std::copy_n(start_.lambda.begin(), m, lambda);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    obj_value = tr_.objective(x);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad_f) override {
    tr_.objectiveGradient(x, grad_f);
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    tr_.constraints(x, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* iRow, Index* jCol, Number* values) override {
    if (values == nullptr) {
      tr_.jacobianStructure(iRow, jCol);
    } else {
      tr_.jacobianValues(x, values);
    }
    return true;
  }
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool, Index, Index* iRow,
              Index* jCol, Number* values) override {
    if (values == nullptr) {
      tr_.hessianStructure(iRow, jCol);
    } else {
      tr_.hessianValues(x, obj_factor, lambda, values);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_L, const Number* z_U, Index m,
                         const Number*, const Number* lambda, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    std::copy_n(x, n, solution_.z.begin());
    std::copy_n(z_L, n, solution_.z_lo.begin());
    std::copy_n(z_U, n, solution_.z_hi.begin());
    std::copy_n(lambda, m, solution_.lambda.begin());
    has_solution_ = true;
  }

  // Ipopt calls this once per iteration: returning false stops it (User_Requested_Stop). In real-time
  // mode this keeps the limit on the solve's process CPU time that Ipopt's own max_cpu_time would (that
  // one accumulates across ReOptimizeTNLP calls in Ipopt 3.11); otherwise no clock is read here.
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number, Number, Number,
                             Number, Index, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (burn_s_ > 0.0) {
      const std::clock_t until = std::clock() + static_cast<std::clock_t>(burn_s_ * CLOCKS_PER_SEC);
      while (std::clock() < until) {
      }
    }
    return !capped_ || std::clock() < deadline_;
  }

  // The CPU-time limit of the next solve (real-time mode), or none.
  void startSolve(bool capped, double limit_s, double burn_s) {
    capped_ = capped;
    burn_s_ = burn_s;
    if (capped_) deadline_ = std::clock() + static_cast<std::clock_t>(limit_s * CLOCKS_PER_SEC);
  }
  void clearSolution() { has_solution_ = false; }
  bool hasSolution() const { return has_solution_; }

 private:
  const NmpcTranscription& tr_;
  const PrimalDual& start_;
  PrimalDual& solution_;
  bool has_solution_ = false;
  bool capped_ = false;
  double burn_s_ = 0.0;  // test hook: CPU time burnt per iteration
  std::clock_t deadline_ = 0;
};

// Linear interpolation of a per-node quantity at fractional node r in [0, last], clamped at both ends.
template <typename Get>
auto interpolateNodes(double r, int last, Get get) {
  const double rc = std::clamp(r, 0.0, static_cast<double>(last));
  const int i = std::min(static_cast<int>(std::floor(rc)), std::max(0, last - 1));
  const double a = std::clamp(rc - i, 0.0, 1.0);
  if (last == 0) return decltype(get(0))(get(0));
  return decltype(get(0))((1.0 - a) * get(i) + a * get(i + 1));
}

void check(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error("NmpcTracker: Ipopt rejected option " + what);
}

NmpcWeights weightsOf(const NmpcParams& p) {
  return {p.w_position, p.w_heading,    p.w_speed,        p.w_steer,
          p.w_accel,    p.w_steer_rate, p.w_accel_change, p.w_steer_rate_change};
}

// The vehicle's limits with the tracker's lateral-acceleration limit, where it is the lower.
model::VehicleLimits trackingLimits(const NmpcParams& p, model::VehicleLimits limits) {
  limits.max_lat_accel_mps2 = std::min(limits.max_lat_accel_mps2, p.max_lat_accel_mps2);
  return limits;
}

}  // namespace

struct NmpcTracker::Impl {
  NmpcParams params;
  model::VehicleParams vehicle;
  NmpcTranscription tr;
  PrimalDual start;     // the point the next solve starts from
  PrimalDual solution;  // Ipopt's final iterate
  PrimalDual previous;  // the last converged solution, at time previous_t_s
  double previous_t_s = 0.0;
  double previous_plan_t0_s = 0.0;  // the plan the previous solution tracked (its start and length)
  std::size_t previous_plan_size = 0;
  bool have_previous = false;
  model::Input last_u = model::Input::Zero();  // the input the last period applied
  bool have_last_u = false;
  bool holding = false;  // the brake is held at a standstill (track)
  bool warm_ok = false;  // false after a failure: the next solve starts cold
  long failures = 0;
  int forced_failures = 0;  // test hook: solves still to run with max_iter 0
  int slow_solves = 0;      // test hook: solves still to run slowly, burning slow_cpu_s per iteration
  double slow_cpu_s = 0.0;
  bool optimized_once = false;  // OptimizeTNLP has run: later solves use ReOptimizeTNLP
  bool same_structure = false;  // a solve has iterated: later solves keep Ipopt's structures
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<TrackingNlp> nlp;
  std::vector<model::State> x_ref;
  std::vector<model::Input> u_ref;
  std::vector<double> z_lo_bound, z_hi_bound, g_bound;  // the bounds, for the cold start's duals

  Impl(const NmpcParams& p, const model::VehicleParams& v)
      : params(p),
        vehicle(v),
        tr(p.horizon_steps, p.step_s, v.geometry.wheelbase_m, trackingLimits(p, v.limits), weightsOf(p),
           p.steer_lag_s) {
    const int n = tr.variableCount();
    const int m = tr.constraintCount();
    start.resize(n, m);
    solution.resize(n, m);
    previous.resize(n, m);
    x_ref.resize(static_cast<std::size_t>(p.horizon_steps + 1));
    z_lo_bound.resize(static_cast<std::size_t>(n));
    z_hi_bound.resize(static_cast<std::size_t>(n));
    g_bound.resize(static_cast<std::size_t>(m));
    u_ref.resize(static_cast<std::size_t>(p.horizon_steps));

    app = IpoptApplicationFactory();
    Ipopt::OptionsList& o = *app->Options();
    check(o.SetIntegerValue("print_level", 0), "print_level");
    check(o.SetStringValue("sb", "yes"), "sb");
    check(o.SetStringValue("linear_solver", "mumps"), "linear_solver");
    check(o.SetStringValue("hessian_approximation", "exact"), "hessian_approximation");
    check(o.SetIntegerValue("max_iter", p.max_iterations), "max_iter");
    // The time limit is kept by TrackingNlp::intermediate_callback.
    check(o.SetNumericValue("max_cpu_time", 1e6), "max_cpu_time");
    // tol bounds the KKT error, in practice its dual part; the constraints and the complementarity keep
    // Ipopt's own 1e-4, set here so that a change of tol leaves them.
    check(o.SetNumericValue("tol", p.tolerance), "tol");
    check(o.SetNumericValue("constr_viol_tol", 1e-4), "constr_viol_tol");
    check(o.SetNumericValue("compl_inf_tol", 1e-4), "compl_inf_tol");
    // Measured on the lane-change bench (bench_nmpc.cpp): the problem is already well scaled (unit-order
    // weights, SI units), and Ipopt's gradient scaling and MUMPS's own scaling/permutation cost ~20% of a
    // one-iteration solve without changing the iteration counts. Each MUMPS call has a large fixed cost
    // here, so the one mandatory refinement solve per step goes too (refinement still runs when the
    // residual asks for it: max_refinement_steps stays 10), another ~14%.
    check(o.SetStringValue("nlp_scaling_method", "none"), "nlp_scaling_method");
    check(o.SetIntegerValue("mumps_scaling", 0), "mumps_scaling");
    check(o.SetIntegerValue("mumps_permuting_scaling", 0), "mumps_permuting_scaling");
    check(o.SetIntegerValue("min_refinement_steps", 0), "min_refinement_steps");
    // The warm-start pushes: the shifted point is already close to optimal and its active bounds are
    // real; the default pushes (1e-2) would throw it back into the interior.
    check(o.SetNumericValue("warm_start_bound_push", 1e-6), "warm_start_bound_push");
    check(o.SetNumericValue("warm_start_bound_frac", 1e-6), "warm_start_bound_frac");
    check(o.SetNumericValue("warm_start_slack_bound_push", 1e-6), "warm_start_slack_bound_push");
    check(o.SetNumericValue("warm_start_slack_bound_frac", 1e-6), "warm_start_slack_bound_frac");
    check(o.SetNumericValue("warm_start_mult_bound_push", 1e-6), "warm_start_mult_bound_push");
    // An empty stream: never read an ipopt.opt lying in the working directory.
    std::istringstream no_options_file;
    const Ipopt::ApplicationReturnStatus init = app->Initialize(no_options_file);
    if (init != Ipopt::Solve_Succeeded) {
      throw std::runtime_error("NmpcTracker: Ipopt Initialize failed with status " + std::to_string(init));
    }
    nlp = new TrackingNlp(tr, start, solution);
  }

  // Both starts are full primal-dual points (warm: the shifted solution; cold: the plan).
  void setStartMode(bool warm) {
    Ipopt::OptionsList& o = *app->Options();
    o.SetStringValue("warm_start_init_point", "yes");
    // A small barrier parameter keeps the warm start near the (shifted) central path of the last solve.
    o.SetNumericValue("mu_init", warm ? 1e-5 : kColdMu);
  }

  // The cold start is the plan itself: x_1..x_N the plan's states (x_0 the measured one; headings moved
  // by the multiple of 2 pi that puts them next to it), u_j the plan's inputs, each pushed inside its
  // bounds. The duals are those of that point on the central path of mu_init: zero for the dynamics
  // (exact when the ego is on the plan, where the plan is the optimum) and mu / slack for the bounds.
  // Ipopt then starts near the solution as from a warm start: on a lane-change plan 0.2 m off, 2
  // iterations instead of 6 from the rollout with Ipopt's own multipliers (bench_nmpc,
  // BM_NmpcFirstSolve).
  void coldStart(const model::State& measured) {
    const int n_steps = tr.horizonSteps();
    for (int j = 0; j <= n_steps; ++j) {
      model::State xj = j == 0 ? measured : x_ref[static_cast<std::size_t>(j)];
      xj[model::kPsi] += 2.0 * M_PI * std::round((measured[model::kPsi] - xj[model::kPsi]) / (2.0 * M_PI));
      std::copy_n(xj.data(), kNx, start.z.begin() + NmpcTranscription::stateOffset(j));
      if (j < n_steps) {
        const model::Input& u = u_ref[static_cast<std::size_t>(j)];
        std::copy_n(u.data(), kNu, start.z.begin() + NmpcTranscription::inputOffset(j));
      }
    }
    tr.bounds(z_lo_bound.data(), z_hi_bound.data(), g_bound.data(), g_bound.data(), kInf);
    for (std::size_t i = 0; i < start.z.size(); ++i) {
      const double lo = z_lo_bound[i];
      const double hi = z_hi_bound[i];
      if (lo == hi) {  // x_0: fixed, no multiplier
        start.z[i] = lo;
        start.z_lo[i] = start.z_hi[i] = 0.0;
        continue;
      }
      const bool has_lo = lo > -kInf;
      const bool has_hi = hi < kInf;
      const double push = has_lo && has_hi ? std::min(kColdBoundPush, 0.25 * (hi - lo)) : kColdBoundPush;
      if (has_lo) start.z[i] = std::max(start.z[i], lo + push);
      if (has_hi) start.z[i] = std::min(start.z[i], hi - push);
      start.z_lo[i] = has_lo ? kColdMu / (start.z[i] - lo) : 0.0;
      start.z_hi[i] = has_hi ? kColdMu / (hi - start.z[i]) : 0.0;
    }
    std::fill(start.lambda.begin(), start.lambda.end(), 0.0);
  }

  // The previous solution's input at time previous_t_s + shift_s (u_j is held over [t_j, t_j + h]).
  model::Input previousInputAt(double shift_s) const {
    const int n_steps = tr.horizonSteps();
    return interpolateNodes(shift_s / params.step_s, n_steps - 1, [&](int i) {
      return model::Input(Eigen::Map<const model::Input>(previous.z.data() + NmpcTranscription::inputOffset(i)));
    });
  }

  // The warm start: the previous primal-dual solution moved shift_s later along its own time grid, by
  // linear interpolation between its nodes (shift_s is usually control_period_s, a fraction of step_s).
  // Nodes past its horizon are propagated with the model; x_0 is the measured state, and the headings
  // are moved by the multiple of 2 pi that puts them next to the measured one.
  void warmStart(double shift_s, const model::State& measured) {
    const int n_steps = tr.horizonSteps();
    const double r0 = shift_s / params.step_s;
    const auto& p = previous;
    for (int j = 0; j <= n_steps; ++j) {
      const double r = r0 + j;
      const int o = NmpcTranscription::stateOffset(j);
      for (int i = 0; i < kNx; ++i) {
        auto node_val = [&](const std::vector<double>& v) {
          return interpolateNodes(
              r, n_steps, [&](int k) { return v[static_cast<std::size_t>(NmpcTranscription::stateOffset(k) + i)]; });
        };
        start.z[o + i] = node_val(p.z);
        start.z_lo[o + i] = node_val(p.z_lo);
        start.z_hi[o + i] = node_val(p.z_hi);
      }
      if (j < n_steps) {
        const int q = NmpcTranscription::inputOffset(j);
        for (int i = 0; i < kNu; ++i) {
          auto input_val = [&](const std::vector<double>& v) {
            return interpolateNodes(r, n_steps - 1, [&](int k) {
              return v[static_cast<std::size_t>(NmpcTranscription::inputOffset(k) + i)];
            });
          };
          start.z[q + i] = input_val(p.z);
          start.z_lo[q + i] = input_val(p.z_lo);
          start.z_hi[q + i] = input_val(p.z_hi);
        }
        // The multipliers of x_{j+1} = step(x_j, u_j) belong to interval j.
        for (int i = 0; i < kNx; ++i) {
          start.lambda[kNx * j + i] =
              interpolateNodes(r, n_steps - 1, [&](int k) { return p.lambda[static_cast<std::size_t>(kNx * k + i)]; });
        }
      }
      if (r > n_steps && j > 0) {
        // Past the previous horizon: continue with the (held) last input.
        const model::State xp = Eigen::Map<const model::State>(start.z.data() + NmpcTranscription::stateOffset(j - 1));
        const model::Input up = Eigen::Map<const model::Input>(start.z.data() + NmpcTranscription::inputOffset(j - 1));
        const model::State xn = model::step(xp, up, params.step_s, vehicle);
        std::copy_n(xn.data(), kNx, start.z.begin() + o);
      }
    }
    const double turns = std::round((measured[model::kPsi] - start.z[model::kPsi]) / (2.0 * M_PI));
    for (int j = 0; j <= n_steps; ++j) start.z[NmpcTranscription::stateOffset(j) + model::kPsi] += 2.0 * M_PI * turns;
    std::copy_n(measured.data(), kNx, start.z.begin());
  }

  // One control period: hold the last solution (solve_period_s), or solve and accept the solution or
  // fall back.
  TrackResult track(double t_s, const model::State& measured, const planner::Trajectory& plan) {
    const auto t_start = std::chrono::steady_clock::now();
    TrackResult res;
    const double shift_s = t_s - previous_t_s;
    // A previous solution is usable while the new time lies within its horizon (not in its past).
    const bool previous_usable = have_previous && shift_s >= 0.0 && shift_s < tr.horizonSteps() * params.step_s;
    const bool same_plan = plan.t0_s == previous_plan_t0_s && plan.x.size() == previous_plan_size;
    if (previous_usable && warm_ok && same_plan && shift_s + 1e-9 < params.solve_period_s && measured.allFinite()) {
      res.status = TrackStatus::kHeld;
      res.u = model::clampInput(measured, previousInputAt(shift_s), params.control_period_s, vehicle);
    } else {
      const bool solved =
          measured.allFinite() && !plan.x.empty() && solve(t_s, shift_s, previous_usable, measured, plan, res);
      if (solved) {
        accept(t_s, plan, res);
      } else {
        fallBack(shift_s, previous_usable, plan.inputAt(t_s), res);
      }
      // Ipopt's bounds are relaxed by ~1e-8 and the measured state may sit on a limit: clamp (also maps a
      // non-finite entry to 0).
      const model::State x_now = measured.allFinite() ? measured : model::State::Zero();
      res.u = model::clampInput(x_now, res.u, params.control_period_s, vehicle);
    }
    last_u = res.u;
    have_last_u = true;
    res.solve_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_start).count();
    return res;
  }

  // The references from the plan, the start point, one Ipopt run; true when it converged to a finite point.
  bool solve(double t_s, double shift_s, bool previous_usable, const model::State& measured,
             const planner::Trajectory& plan, TrackResult& res) {
    const int n_steps = tr.horizonSteps();
    for (int j = 0; j <= n_steps; ++j) {
      const double tj = t_s + j * params.step_s;
      x_ref[static_cast<std::size_t>(j)] = plan.stateAt(tj);
      if (j < n_steps) u_ref[static_cast<std::size_t>(j)] = plan.inputAt(tj);
    }
    tr.setReference(measured, x_ref, u_ref);
    // Before the first period, the plan's own input stands for the one applied.
    tr.setPreviousInput(have_last_u ? last_u : u_ref.front());
    res.warm_started = params.warm_start && warm_ok && previous_usable;
    if (res.warm_started) {
      warmStart(shift_s, measured);
    } else {
      coldStart(measured);
    }
    setStartMode(res.warm_started);
    app->Options()->SetIntegerValue("max_iter", forced_failures > 0 ? 0 : params.max_iterations);
    forced_failures = std::max(0, forced_failures - 1);
    nlp->clearSolution();
    Ipopt::ApplicationReturnStatus status = Ipopt::Internal_Error;
    try {
      // The NLP's structure never changes: after the first solve, ReOptimizeTNLP keeps Ipopt's set-up
      // (the problem's sizes, structures and algorithm objects) and saves ~10 % of a warm solve.
      nlp->startSolve(params.cpu_cap, params.max_cpu_s, slow_solves > 0 ? slow_cpu_s : 0.0);
      slow_solves = std::max(0, slow_solves - 1);
      if (optimized_once) {
        status = app->ReOptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
      } else {
        status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
        optimized_once = true;
      }
    } catch (...) {
      // Ipopt converts its own exceptions into a status; anything else is a failed cycle, not a crash.
      status = Ipopt::NonIpopt_Exception_Thrown;
    }
    const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
    res.iterations = Ipopt::IsValid(stats) ? stats->IterationCount() : 0;
    // Once a solve has iterated, its linear solver holds the matrices' structure, and later solves keep it
    // (warm_start_same_structure): ~3 % of a closed-loop run. Set earlier, a solve would find no structure to
    // keep. The solver's analysis is kept by mumps_calls.hpp.
    if (!same_structure && res.iterations > 0) {
      same_structure = true;
      app->Options()->SetStringValue("warm_start_same_structure", "yes");
    }
    return (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level) && nlp->hasSolution() &&
           solution.allFinite();
  }

  // The solution becomes the previous one (warm start, held and shifted inputs); u is its first input.
  void accept(double t_s, const planner::Trajectory& plan, TrackResult& res) {
    const int n_steps = tr.horizonSteps();
    res.status = TrackStatus::kSolved;
    std::swap(previous, solution);
    previous_t_s = t_s;
    previous_plan_t0_s = plan.t0_s;
    previous_plan_size = plan.x.size();
    have_previous = true;
    warm_ok = true;
    res.predicted_x.resize(static_cast<std::size_t>(n_steps + 1));
    res.predicted_u.resize(static_cast<std::size_t>(n_steps));
    for (int j = 0; j <= n_steps; ++j) {
      res.predicted_x[static_cast<std::size_t>(j)] =
          Eigen::Map<const model::State>(previous.z.data() + NmpcTranscription::stateOffset(j));
      if (j < n_steps) {
        res.predicted_u[static_cast<std::size_t>(j)] =
            Eigen::Map<const model::Input>(previous.z.data() + NmpcTranscription::inputOffset(j));
      }
    }
    res.u = res.predicted_u.front();
  }

  // A failed solve: the previous solution's input at this time, else the plan's; counted.
  void fallBack(double shift_s, bool previous_usable, const model::Input& u_ff, TrackResult& res) {
    ++failures;
    warm_ok = false;  // the shifted point may be what failed: start the next solve cold
    if (previous_usable) {
      res.status = TrackStatus::kFallbackShifted;
      res.u = previousInputAt(shift_s);
    } else {
      res.status = TrackStatus::kFallbackFeedforward;
      res.u = u_ff;
    }
  }
};

namespace {
// MUMPS allocates its factorisation workspace anew at every solve and frees it after. Above glibc's default
// mmap threshold (128 kB, raised dynamically to at most 32 MB) those blocks are mapped and unmapped each
// time, and the page faults of the fresh mappings were ~20 % of a one-iteration warm solve (bench_nmpc,
// BM_NmpcTrackWarm/10: 1.10 -> 0.87 ms). With the thresholds below they stay in the heap and are reused.
// Process-wide, once; results do not change.
void keepSolverMemoryMapped() {
  static std::once_flag once;
  std::call_once(once, [] {
    constexpr int kMmapThresholdBytes = 64 << 20;
    constexpr int kTrimThresholdBytes = 256 << 20;
    mallopt(M_MMAP_THRESHOLD, kMmapThresholdBytes);
    mallopt(M_TRIM_THRESHOLD, kTrimThresholdBytes);
  });
}
}  // namespace

NmpcTracker::NmpcTracker(const NmpcParams& params, const model::VehicleParams& vehicle) {
  keepSolverMemoryMapped();
  if (params.horizon_steps < 1) throw std::invalid_argument("NmpcParams::horizon_steps must be >= 1");
  if (!(params.step_s > 0.0)) throw std::invalid_argument("NmpcParams::step_s must be > 0");
  if (!(params.control_period_s > 0.0)) throw std::invalid_argument("NmpcParams::control_period_s must be > 0");
  if (!(params.solve_period_s >= 0.0)) throw std::invalid_argument("NmpcParams::solve_period_s must be >= 0");
  if (params.max_iterations < 0) throw std::invalid_argument("NmpcParams::max_iterations must be >= 0");
  if (!(params.max_cpu_s > 0.0)) throw std::invalid_argument("NmpcParams::max_cpu_s must be > 0");
  if (!(params.max_lat_accel_mps2 > 0.0)) throw std::invalid_argument("NmpcParams::max_lat_accel_mps2 must be > 0");
  if (!(params.steer_lag_s >= 0.0)) throw std::invalid_argument("NmpcParams::steer_lag_s must be >= 0");
  if (!(params.tolerance > 0.0)) throw std::invalid_argument("NmpcParams::tolerance must be > 0");
  const NmpcWeights w = weightsOf(params);
  for (double v :
       {w.position, w.heading, w.speed, w.steer, w.accel, w.steer_rate, w.accel_change, w.steer_rate_change}) {
    if (!(v >= 0.0)) throw std::invalid_argument("NmpcParams: cost weights must be >= 0");
  }
  impl_ = std::make_unique<Impl>(params, vehicle);
}

NmpcTracker::~NmpcTracker() = default;
NmpcTracker::NmpcTracker(NmpcTracker&&) noexcept = default;
NmpcTracker& NmpcTracker::operator=(NmpcTracker&&) noexcept = default;

TrackResult NmpcTracker::solve(double t_s, const model::State& measured, const planner::Trajectory& plan) {
  return impl_->track(t_s, measured, plan);
}

TrackOutput NmpcTracker::track(double t_s, const model::State& measured, const planner::Trajectory& plan) {
  const TrackResult r = impl_->track(t_s, measured, plan);
  TrackOutput out;
  out.u = r.u;
  // A plan that stands for the next second, with the car (nearly) standing: the brake is held. The solver's
  // interior point keeps the speed a few mm/s above its bound v >= 0 otherwise, and a car waiting for a
  // gap at the end of a lane crept into it. Once held, the brake stays on until the plan moves off (or the
  // car rolls faster than a held brake lets it): with the measured speed's noise around the threshold it
  // went on and off every few periods.
  constexpr double kStandingMps = 0.05;
  constexpr double kReleaseMps = 0.3;
  constexpr double kHoldDecelMps2 = 1.0;
  const bool plan_stands = !plan.empty() && plan.stateAt(t_s)[model::kVx] <= kStandingMps &&
                           plan.stateAt(t_s + 1.0)[model::kVx] <= kStandingMps;
  const double v = measured[model::kVx];
  impl_->holding = plan_stands && (v <= kStandingMps || (impl_->holding && v <= kReleaseMps));
  if (impl_->holding) out.u[model::kAccel] = -std::min(kHoldDecelMps2, impl_->vehicle.limits.max_decel_mps2);
  out.solved = r.status == TrackStatus::kSolved || r.status == TrackStatus::kHeld;
  out.solve_ran = r.status != TrackStatus::kHeld;
  out.solve_ms = r.solve_ms;
  if (r.predicted_x.size() > 1) {
    out.has_prediction = true;
    out.predicted_steer_rad = r.predicted_x[1][model::kDelta];
    out.predicted_speed_mps = r.predicted_x[1][model::kVx];
  }
  return out;
}

void NmpcTracker::reset() {
  impl_->have_previous = false;
  impl_->have_last_u = false;
  impl_->warm_ok = false;
  impl_->holding = false;
}

long NmpcTracker::failures() const { return impl_->failures; }
void NmpcTracker::forceFailures(int calls) { impl_->forced_failures = std::max(0, calls); }
void NmpcTracker::slowSolves(int calls, double cpu_s) {
  impl_->slow_solves = std::max(0, calls);
  impl_->slow_cpu_s = std::max(0.0, cpu_s);
}
const NmpcParams& NmpcTracker::params() const { return impl_->params; }

}  // namespace pfdrive::control
