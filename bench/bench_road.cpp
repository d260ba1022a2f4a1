// Road and geometry kernels the planner calls per particle and step: Frenet projection (with and without
// a hint) and box overlap. Timings are for information; nothing gates on them.
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "geometry/box.hpp"
#include "road/road.hpp"
// The synthetic stadium circuit shared with the unit tests (header-only).
#include "../tests/unit/stadium.hpp"

namespace {

using pfdrive::geometry::OrientedBox;
using pfdrive::geometry::Vec2;

// 1000 points round a lap, weaving across both lanes, in driving order (what a rollout produces).
std::vector<Vec2> lapPoints(const pfdrive::road::Road& road) {
  std::vector<Vec2> pts;
  for (int k = 0; k < 1000; ++k) {
    const double s = 0.37 + k * road.length() / 1000.0;
    const double d = -1.6 + 6.7 * (0.5 + 0.5 * std::sin(0.05 * k));
    pts.push_back(road.toWorld(s, d).position);
  }
  return pts;
}

void BM_ToFrenetHinted(benchmark::State& state) {
  const pfdrive::road::Road road = pfdrive::test::stadiumRoad();
  const std::vector<Vec2> pts = lapPoints(road);
  int hint = -1;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(road.toFrenet(pts[i], &hint));
    i = i + 1 == pts.size() ? 0 : i + 1;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ToFrenetHinted);

void BM_ToFrenetUnhinted(benchmark::State& state) {
  const pfdrive::road::Road road = pfdrive::test::stadiumRoad();
  const std::vector<Vec2> pts = lapPoints(road);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(road.toFrenet(pts[i]));
    i = i + 1 == pts.size() ? 0 : i + 1;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ToFrenetUnhinted);

void BM_ToWorld(benchmark::State& state) {
  const pfdrive::road::Road road = pfdrive::test::stadiumRoad();
  double s = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(road.toWorld(s, 1.75));
    s += 0.787;
    s = s >= road.length() ? s - road.length() : s;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ToWorld);

// 1024 random box pairs within 10 m of each other (about a third overlap).
std::vector<std::pair<OrientedBox, OrientedBox>> boxPairs() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-5.0, 5.0);
  std::uniform_real_distribution<double> ang(-3.14159, 3.14159);
  std::vector<std::pair<OrientedBox, OrientedBox>> pairs;
  for (int k = 0; k < 1024; ++k) {
    OrientedBox a{Vec2(pos(rng), pos(rng)), ang(rng), 2.25, 0.9};
    OrientedBox b{Vec2(pos(rng), pos(rng)), ang(rng), 2.25, 0.9};
    pairs.emplace_back(a, b);
  }
  return pairs;
}

void BM_BoxOverlaps(benchmark::State& state) {
  const auto pairs = boxPairs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pfdrive::geometry::overlaps(pairs[i].first, pairs[i].second));
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BoxOverlaps);

void BM_BoxDistance(benchmark::State& state) {
  const auto pairs = boxPairs();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pfdrive::geometry::distance(pairs[i].first, pairs[i].second));
    i = (i + 1) & 1023;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BoxDistance);

}  // namespace
