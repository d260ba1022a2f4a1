// Algorithm 2 (one PF call) on the circuit, and its scaling over the particle count N and the OV count M.
// The figure of merit is ns per particle-step: wall time / (N * T).
#include <benchmark/benchmark.h>

#include <random>

#include "planner/pf/pf_kernel.hpp"
#include "planner/pf/pf_planner.hpp"
#include "stadium.hpp"

namespace {

using namespace pfdrive;

// M OVs spread over both lanes ahead of the ego on the bottom straight and beyond, 6-10 m/s.
std::vector<prediction::ObstacleState> traffic(int m) {
  std::vector<prediction::ObstacleState> ovs;
  for (int o = 0; o < m; ++o) {
    const double x = 70.0 + 35.0 * o;
    ovs.push_back({"ov" + std::to_string(o), geometry::Vec2(x, o % 2 == 0 ? 1.75 : -1.75), 0.0, 6.0 + o % 5, 4.5, 1.8});
  }
  return ovs;
}

// Algorithm 2 with `arithmetic`'s data-parallel stages (pf_lanes.hpp).
void pfCall(benchmark::State& state, planner::PfArithmetic arithmetic) {
  const int n = static_cast<int>(state.range(0));
  const int m = static_cast<int>(state.range(1));
  const road::Road road = test::stadiumRoad();
  model::VehicleParams vehicle;
  planner::PfParams params = planner::fullScalePreset();
  params.particles = n;
  const int steps = 17;  // T = T_f / T_s
  const prediction::ObstacleSets sets = prediction::predict(road, traffic(m), params.step_s, steps + 1);
  planner::ObstacleFrenet of;
  of.build(road, sets);
  planner::PfKernel kernel(params, vehicle, arithmetic);
  state.SetLabel(kernel.arithmetic());
  planner::PfCallInput in;
  in.x0 << 40.0, 1.75, 0.0, 11.0, 0.0;
  in.steps = steps;
  in.mode = planner::Mode::kChangeRight;
  in.target_lane = 0;
  in.v_target_mps = params.nominal_speed_mps;
  std::mt19937_64 rng(1);
  double resamples = 0.0;
  for (auto _ : state) {
    const planner::PfCallResult r = kernel.run(in, road, sets, of, rng);
    resamples += r.resamples;
    benchmark::DoNotOptimize(r);
  }
  state.counters["resamples/call"] = benchmark::Counter(resamples, benchmark::Counter::kAvgIterations);
  state.counters["particle_steps/s"] =
      benchmark::Counter(static_cast<double>(n) * steps, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ns/particle_step"] =
      benchmark::Counter(static_cast<double>(n) * steps * 1e-9,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
// The kernel in use (SIMD, the widest instruction set of the CPU) and its scalar reference, in one run.
void BM_PfCall(benchmark::State& state) { pfCall(state, planner::PfArithmetic::kSimd); }
void BM_PfCallScalar(benchmark::State& state) { pfCall(state, planner::PfArithmetic::kScalar); }
BENCHMARK(BM_PfCall)->ArgsProduct({{100, 1000, 10000}, {0, 2, 8}})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PfCallScalar)->ArgsProduct({{100, 1000, 10000}, {0, 2, 8}})->Unit(benchmark::kMicrosecond);

// One whole planning cycle (Algorithm 1) with the default deterministic budget: /1 as Algorithm 1 has it, one call
// after the other (the default); /T in waves of T calls on T threads.
void BM_PfPlanCycle(benchmark::State& state) {
  const road::Road road = test::stadiumRoad();
  model::VehicleParams vehicle;
  planner::PfParams params = planner::fullScalePreset();
  params.calls_per_wave = static_cast<int>(state.range(0));
  const prediction::ObstacleSets sets = prediction::predict(road, traffic(2), params.step_s, 18);
  planner::PfPlanner planner(params, vehicle, 1);
  planner.setThreads(static_cast<int>(state.range(0)));
  planner::PlanningProblem p;
  p.start << 40.0, 1.75, 0.0, 11.0, 0.0;
  p.road = &road;
  p.obstacles = &sets;
  p.preferred_lane = 1;
  p.nominal_speed_mps = params.nominal_speed_mps;
  p.budget = params.budget;
  for (auto _ : state) {
    planner.clear();
    benchmark::DoNotOptimize(planner.plan(p));
  }
}
BENCHMARK(BM_PfPlanCycle)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
