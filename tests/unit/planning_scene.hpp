#pragma once
// A planning problem on the synthetic stadium, shared by the planner tests. Lane 0's centre is the
// reference (d = 0, y = -1.75 on the bottom straight), lane 1 (inner, preferred) is at d = 3.5
// (y = +1.75); the bottom straight runs east.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "planner/common/safety.hpp"
#include "planner/pf/pf_kernel.hpp"
#include "planner/pf/pf_params.hpp"
#include "planner/planner.hpp"
#include "prediction/prediction.hpp"
#include "stadium.hpp"

namespace pfdrive::test {

struct PlanningScene {
  road::Road road = stadiumRoad();
  model::VehicleParams vehicle;
  planner::PfParams params = planner::fullScalePreset();

  // Ego with its body centre at x on the bottom straight in `lane`, heading east.
  model::State egoAt(double x, int lane, double v) const {
    model::State s;
    s << x - vehicle.geometry.centreOffset(), (lane == 0 ? -1.75 : 1.75), 0.0, v, 0.0;
    return s;
  }
  static prediction::ObstacleState ov(const std::string& id, double x, int lane, double v) {
    return {id, geometry::Vec2(x, lane == 0 ? -1.75 : 1.75), 0.0, v, 4.5, 1.8};
  }
  // S_k over the horizon, k = 0 .. T_f / T_s.
  prediction::ObstacleSets sets(const std::vector<prediction::ObstacleState>& ovs) const {
    return prediction::predict(road, ovs, params.step_s, static_cast<int>(params.horizon_s / params.step_s) + 1);
  }
  // Algorithm 2 from `in` among the OVs `ovs` (standing where they are given, or moving along their lanes).
  planner::PfCallResult runAmong(planner::PfKernel& kernel, const planner::PfCallInput& in,
                                 const std::vector<prediction::ObstacleState>& ovs, std::uint64_t seed) const {
    const prediction::ObstacleSets s = sets(ovs);
    planner::ObstacleFrenet of;
    of.build(road, s);
    std::mt19937_64 rng(seed);
    return kernel.run(in, road, s, of, rng);
  }
  planner::PlanningProblem problem(const model::State& x, const prediction::ObstacleSets& s) const {
    planner::PlanningProblem p;
    p.t0_s = 0.0;
    p.start = x;
    p.road = &road;
    p.obstacles = &s;
    p.preferred_lane = 1;
    p.nominal_speed_mps = params.nominal_speed_mps;
    p.budget = params.budget;  // deterministic, 12 calls
    return p;
  }
  // Lateral offset of the trajectory's last body centre.
  double finalOffset(const planner::Trajectory& t) const {
    return road.toFrenet(planner::egoBox(t.x.back(), vehicle.geometry).centre).d;
  }
};

}  // namespace pfdrive::test
