#pragma once
// The trajectory cost C that every planner minimises, so that costs are comparable across planners,
// and the per-OV road-frame quantities it (and the PF kernel) reads.
//
// C = sum over the steps k of T_s * [ ((v_k - v_nom) / sigma_v)^2 + u_k ((d_k - d_pref) / sigma_pref)^2
//                                    + sum_o (g_o,k / sigma_g)^2 ]  + cost_mode_change per change of mode,
// with g of eq. (9) (safetyTermFrenet) and d_pref the preferred lane's centre. u_k = 1 + w (1 - run / need)
// while the ego's lane ends within need = laneRunNeeded(v) (run: how far it goes on), else 1: out of a lane
// that is running out (an acceleration lane, a lane drop) the preferred lane weighs up to 1 + w times more.
// While an OV slower than v_nom - 1 leads the ego in the preferred lane, within d_min + 3 s of driving, the
// preferred lane's term is scaled by cost_overtake_preference (keep to the preferred lane except to pass; not
// past a leader that brakes):
// with a scale of 1 the ego follows any leader that costs less than being out of the lane, (3.5 / 2)^2 =
// 3.1 per second against ((v_nom - v_lead) / 1.5)^2, which holds it behind a leader 2.6 m/s slower.
#include <vector>

#include "common/lanes.hpp"
#include "model/vehicle_model.hpp"
#include "planner/common/lane_following.hpp"
#include "planner/planner.hpp"
#include "prediction/prediction.hpp"
#include "road/road.hpp"

namespace pfdrive::planner {

// What C weighs, and d_min of eq. (9). They are the PF planner's driving requirements (eqs. (8)-(10)), by
// which every planner is priced: PfParams is a CostParams.
struct CostParams {
  double sigma_speed_mps = 1.5;              // sqrt(R) on v_x - v_nom
  double sigma_gap_m = 1.5;                  // sqrt(R) on g_o (eq. (9))
  double safety_distance_m = 8.0;            // d_min of eq. (9), bumper to bumper along the road
  double safety_headway_s = 1.0;             // d_min grows by this time times the ego speed
  double safety_lateral_m = 1.0;             // d_min across the road, for an OV beside the ego
  double cost_sigma_preferred_lane_m = 2.0;  // C only: deviation from the preferred lane's centre
  double cost_mode_change = 2.0;             // C only: added once per change of mode along a branch
  double cost_lane_end_weight = 10.0;        // C only: w of u_k above
  double cost_overtake_preference = 0.25;    // C only: the preferred lane's weight while passing a slower leader
};

// Per-OV quantities along the road at each step of the obstacle sets, computed once per cycle.
struct ObstacleFrenet {
  int steps = 0;
  int count = 0;
  std::vector<double> s, d, speed, half_length, half_width;  // [k * count + o]
  double reach_m = 0.0;  // largest OV half-diagonal: beyond ego + this no box test is needed
  void build(const road::Road& road, const prediction::ObstacleSets& sets);
  // Step k's row of every OV: [o] for o < count.
  struct Row {
    const double* s;  // arc length of the box centre [m]
    const double* d;  // offset across the road [m]
    const double* half_length;
    const double* half_width;
    const double* speed;  // [m/s]
  };
  Row row(int k) const {
    const std::size_t i = static_cast<std::size_t>(k) * count;
    return {s.data() + i, d.data() + i, half_length.data() + i, half_width.data() + i, speed.data() + i};
  }
  // OV o's box at step k.
  RoadBox box(int k, int o) const {
    const std::size_t i = static_cast<std::size_t>(k) * count + o;
    return {s[i], d[i], half_length[i], half_width[i]};
  }
};

// g of eq. (9): 0 beyond d_min, d_min - d inside.
// d_min of eq. (9) at speed v: distance_m + headway_s v (v no less than 0). Over a double or a SIMD batch
// (common/lanes.hpp), as the two below.
template <typename V>
V safetyDistanceOf(const V& v, double distance_m, double headway_s) {
  return distance_m + headway_s * lanes::maxV(v, V(0.0));
}

template <typename V>
V safetyTerm(const V& distance_m, const V& d_min_m) {
  using pfdrive::lanes::select;
  // Eq. (9) with f the identity: zero beyond d_min, growing linearly as the gap closes.
  return select(distance_m > d_min_m, V(0.0), d_min_m - distance_m);
}
inline double safetyTerm(double distance_m, double d_min_m) { return safetyTerm<double>(distance_m, d_min_m); }
// g for one OV from the separations of the two boxes along the road (gs) and across it (gd), both
// bumper to bumper (negative when they overlap in that direction): an OV in the ego's strip must be
// d_min_long away along the road, one beside it (overlapping along the road) d_min_lat across it.
template <typename V>
V safetyTermFrenet(const V& gs_m, const V& gd_m, const V& d_min_long_m, double d_min_lat_m) {
  using pfdrive::lanes::maxV;
  using pfdrive::lanes::select;
  const V zero(0.0);
  const V longitudinal = select(gd_m < V(d_min_lat_m), safetyTerm<V>(gs_m, d_min_long_m), zero);
  const V lateral = select(gs_m < zero, safetyTerm<V>(gd_m, V(d_min_lat_m)), zero);
  return maxV(longitudinal, lateral);
}
inline double safetyTermFrenet(double gs_m, double gd_m, double d_min_long_m, double d_min_lat_m) {
  return safetyTermFrenet<double>(gs_m, gd_m, d_min_long_m, d_min_lat_m);
}

class TrajectoryCost {
 public:
  // step_s: T_s, the time one step of C stands for.
  TrajectoryCost(const CostParams& params, double step_s, const model::VehicleParams& vehicle);
  // The term of step k: the ego at x, the OVs at step k of `of` (clamped to the last step). `hint` (optional,
  // in/out) as for road::Road::toFrenet: along a trajectory, the cell of the state before.
  double stage(const model::State& x, int k, const road::Road& road, const ObstacleFrenet& of, int preferred_lane,
               double v_nom, int* hint = nullptr) const;
  // C of a whole trajectory whose state i is at obstacle step i + k0 (mode changes are not counted).
  double total(const Trajectory& t, int k0, const road::Road& road, const ObstacleFrenet& of, int preferred_lane,
               double v_nom) const;
  // d_min of eq. (9) at speed v: safety_distance + safety_headway * v.
  double safetyDistance(double v) const { return safetyDistanceOf(v, p_.safety_distance_m, p_.safety_headway_s); }
  double modeChangeCost() const { return p_.cost_mode_change; }

  // u_k above, for the body centre at f moving at v.
  double laneEndUrgency(const road::Road& road, const road::FrenetPoint& f, double v) const;
  // Whether a leader slower than v_nom - 1 is in the preferred lane ahead of the body centre at f (moving at
  // v) at obstacle step kk, within d_min + 3 s of driving at max(v, v_nom). A leader braking harder than
  // 1 m/s^2 there, or a box as wide as a lane (a stop wall across the road), is no vehicle to pass.
  bool passingSlowerLeader(const road::Road& road, const road::FrenetPoint& f, double v, int kk,
                           const ObstacleFrenet& of, int preferred_lane, double v_nom) const;

 private:
  CostParams p_;
  double step_s_;
  model::VehicleGeometry g_;
};

}  // namespace pfdrive::planner
