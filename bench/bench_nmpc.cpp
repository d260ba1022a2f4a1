// NMPC tracker: one track() call, cold (no previous solution) and warm (the previous solution, 25 ms
// earlier, shifted), and a 10 s closed loop reporting per-call percentiles, for several horizons N (step
// 0.1 s). Scenario: 12 m/s through a lane-change plan (~2.5 m to the left in ~2.4 s), the ego 0.2 m off
// the plan. Timings are for information; nothing gates on them.
#include <algorithm>
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "control/nmpc_tracker.hpp"
#include "model/vehicle_model.hpp"
#include "planner/planner.hpp"

namespace {

using pfdrive::control::NmpcParams;
using pfdrive::control::NmpcTracker;
using pfdrive::control::TrackResult;
using pfdrive::control::TrackStatus;
using pfdrive::model::Input;
using pfdrive::model::State;
using pfdrive::model::VehicleParams;

constexpr double kPeriod = 0.025;

// 12 m/s, 0.9 s straight, then a steering-rate doublet (+r, -r, -r, +r for 0.6 s each, r = 60 % of the
// limit) that moves the car one lane to the left and back to heading 0; 60 steps of 0.3 s (18 s).
pfdrive::planner::Trajectory laneChangePlan(const VehicleParams& vp) {
  pfdrive::planner::Trajectory plan;
  plan.dt_s = 0.3;
  State x;
  x << 0.0, 0.0, 0.0, 12.0, 0.0;
  plan.x.push_back(x);
  const double r = 0.6 * vp.limits.max_steer_rate_rad_s;
  for (int k = 0; k < 60; ++k) {
    const int seg = (k - 3) / 2;
    double rate = 0.0;
    if (k >= 3 && seg < 4) rate = (seg == 0 || seg == 3) ? r : -r;
    const Input u(0.0, rate);
    plan.u.push_back(u);
    x = pfdrive::model::step(x, u, plan.dt_s, vp);
    plan.x.push_back(x);
  }
  return plan;
}

NmpcParams paramsFor(int horizon_steps) {
  NmpcParams p;
  p.horizon_steps = horizon_steps;
  return p;
}

// Mid-manoeuvre: 1.5 s into the plan, 0.2 m to the right of it.
constexpr double kT = 1.5;
State representativeState(const pfdrive::planner::Trajectory& plan) {
  State x = plan.stateAt(kT);
  x[pfdrive::model::kPY] -= 0.2;
  return x;
}

// Ipopt's iterations and the failed solves of a benchmark's loop, reported as its counters.
struct SolveCounts {
  long iterations = 0;
  long failed = 0;
  void add(const TrackResult& r, bool ok) {
    iterations += r.iterations;
    failed += !ok;
    benchmark::DoNotOptimize(r.u);
  }
  void report(benchmark::State& state) const {
    state.counters["ipopt_iter"] =
        benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
    state.counters["failed"] = static_cast<double>(failed);
  }
};

void BM_NmpcTrackCold(benchmark::State& state) {
  const VehicleParams vp;
  const auto plan = laneChangePlan(vp);
  const State x = representativeState(plan);
  NmpcTracker tracker(paramsFor(static_cast<int>(state.range(0))), vp);
  SolveCounts counts;
  for (auto _ : state) {
    tracker.reset();
    const TrackResult r = tracker.solve(kT, x, plan);
    counts.add(r, r.status == TrackStatus::kSolved);
  }
  counts.report(state);
}
BENCHMARK(BM_NmpcTrackCold)->Arg(10)->Arg(15)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond);

// The very first solve of a new tracker: cold, and Ipopt's set-up (OptimizeTNLP) on top. The state is
// 0.2 m off the plan (representativeState); `off_m` adds to that.
void BM_NmpcFirstSolve(benchmark::State& state) {
  const VehicleParams vp;
  const auto plan = laneChangePlan(vp);
  State x = representativeState(plan);
  x[pfdrive::model::kPY] -= 0.1 * static_cast<double>(state.range(1));
  const NmpcParams params = paramsFor(static_cast<int>(state.range(0)));
  SolveCounts counts;
  for (auto _ : state) {
    state.PauseTiming();
    auto tracker = std::make_unique<NmpcTracker>(params, vp);
    state.ResumeTiming();
    const TrackResult r = tracker->solve(kT, x, plan);
    counts.add(r, r.status == TrackStatus::kSolved);
    state.PauseTiming();
    tracker.reset();
    state.ResumeTiming();
  }
  counts.report(state);
}
BENCHMARK(BM_NmpcFirstSolve)
    ->ArgsProduct({{10, 20}, {0, 5}})
    ->ArgNames({"N", "extra_off_dm"})
    ->Unit(benchmark::kMillisecond);

void BM_NmpcTrackWarm(benchmark::State& state) {
  const VehicleParams vp;
  const auto plan = laneChangePlan(vp);
  const State x = representativeState(plan);
  NmpcTracker tracker(paramsFor(static_cast<int>(state.range(0))), vp);
  SolveCounts counts;
  for (auto _ : state) {
    state.PauseTiming();
    tracker.reset();
    const TrackResult first = tracker.solve(kT, x, plan);
    const State x_next = pfdrive::model::step(x, first.u, kPeriod, vp);
    state.ResumeTiming();
    const TrackResult r = tracker.solve(kT + kPeriod, x_next, plan);
    counts.add(r, r.status == TrackStatus::kSolved && r.warm_started);
  }
  counts.report(state);
}
BENCHMARK(BM_NmpcTrackWarm)->Arg(8)->Arg(10)->Arg(15)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond);

// A whole run: 400 periods (10 s) of closed loop through the lane change from 0.3 m off the plan, the
// model as the plant. Reports the per-call percentiles of track()'s own wall time (TrackResult::solve_ms).
void BM_NmpcClosedLoop(benchmark::State& state) {
  const VehicleParams vp;
  const auto plan = laneChangePlan(vp);
  const NmpcParams params = paramsFor(static_cast<int>(state.range(0)));
  std::vector<double> ms;
  std::vector<int> iters;
  long failed = 0;
  for (auto _ : state) {
    NmpcTracker tracker(params, vp);
    State x = plan.x.front();
    x[pfdrive::model::kPY] += 0.3;
    for (int k = 0; k < 400; ++k) {
      const TrackResult r = tracker.solve(k * kPeriod, x, plan);
      ms.push_back(r.solve_ms);
      iters.push_back(r.iterations);
      failed += r.status != TrackStatus::kSolved;
      x = pfdrive::model::step(x, r.u, kPeriod, vp);
    }
    benchmark::DoNotOptimize(x);
  }
  auto pct = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  std::vector<double> it(iters.begin(), iters.end());
  state.counters["call_p50_ms"] = pct(ms, 0.5);
  state.counters["call_p99_ms"] = pct(ms, 0.99);
  state.counters["call_max_ms"] = pct(ms, 1.0);
  state.counters["iter_p50"] = pct(it, 0.5);
  state.counters["iter_p99"] = pct(it, 0.99);
  state.counters["failed"] = static_cast<double>(failed);
}
BENCHMARK(BM_NmpcClosedLoop)->Arg(8)->Arg(10)->Arg(15)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
