#pragma once
// Entering the path of an OV: the worst-case braking rule for lane changes.
//
// With the steering-rate limit (10.5 deg/s) a lane change is committed about a second before the body
// reaches the next lane: lateral motion that has begun cannot be reversed in time. So the body may move
// across into the lateral band of an OV (one whose band it did not reach where the trajectory began) only
// where neither can run into the other if it brakes:
// * behind the OV, the ego must be able to stop behind it should the OV brake at rule.ov_decel from
//   rule.commit_s before the entry (or from now, if sooner):
//     s_e + L_e/2 + L_o/2 + margin + rho v_e + v_e^2 / (2 b_e)  <=  s_o(t_b) + v_o(t_b)^2 / (2 b_o),
//   t_b = max(0, t - commit_s), with s_o, v_o the OV's predicted arc length and speed (the right side is
//   where an OV that brakes at b_o from t_b comes to rest, which no OV braking at most b_o undercuts),
//   rho the ego's reaction time and b_e its own braking;
// * in front of the OV, the bumper gap must let the OV stop behind the ego braking at b_e when it reacts
//   after rho_f and brakes at b_f (rule.follower_*):
//     gap >= margin + max(0, rho_f v_o + v_o^2 / (2 b_f) - v_e^2 / (2 b_e)),
//   so that, among other things, the ego never squeezes in beside an OV it has not yet passed.
// OVs whose band the body already reached are left to the car-following feedback and the obstacle set (5).
#include <algorithm>

#include "common/lanes.hpp"
#include "planner/common/cost.hpp"
#include "planner/common/lane_following.hpp"
#include "planner/common/safety.hpp"
#include "road/road.hpp"
#include "road/road_lanes.hpp"

namespace pfdrive::planner {

// The band across the road that the body covers, widened by margin_m on each side.
inline LateralStrip bodyBand(const BodyFrenet& body, double margin_m) {
  return {body.d_m - body.half_extent_m - margin_m, body.d_m + body.half_extent_m + margin_m};
}

// The rule for the body at obstacle step k (k_commit = rule.commit_s in steps): false when it enters the
// band of an OV too close ahead or behind. `start` is bodyBand() where the trajectory began; `margin_m`
// widens the body across the road and is kept along it; b_e = ego_decel_mps2.
bool laneEntryClear(const road::Road& road, const ObstacleFrenet& of, int k, int k_commit, const BodyFrenet& body,
                    const LateralStrip& start, double ego_decel_mps2, double margin_m, const LaneEntryRule& rule);

// The OVs the rule reads: ObstacleFrenet's rows of step k (s, d, half extents, speed) and of the commit step kb
// (s_b, speed_b), `count` of each.
struct LaneEntryOvs {
  const double* s;
  const double* d;
  const double* half_length;
  const double* half_width;
  const double* speed;
  const double* s_b;
  const double* speed_b;
  int count;
};
// Those rows of `of` for obstacle step k, the commit step k - k_commit (both clamped to its steps). Where the rule
// has nothing to read (it is off, or there are no OVs or no steps), count is 0.
LaneEntryOvs laneEntryOvs(const ObstacleFrenet& of, int k, int k_commit, const LaneEntryRule& rule);
// The same for a body at (s, d) of half extent across the road half_extent and speed v (a double, or a SIMD batch
// of bodies: common/lanes.hpp), half_length_m along it, on a road that is `closed` of `length`: true, or the mask
// of the bodies, where it is clear. laneEntryClear is this over a double.
template <typename V>
auto laneEntryClearOf(const V& s, const V& d, const V& half_extent, const V& v, double half_length_m,
                      const LaneEntryOvs& ov, bool closed, double length, const LateralStrip& start,
                      double ego_decel_mps2, double margin_m, const LaneEntryRule& rule) {
  using pfdrive::lanes::any;
  using pfdrive::lanes::maxV;
  using pfdrive::lanes::negV;
  using M = decltype(V(0.0) < V(0.0));
  const V zero(0.0);
  M clear(true);
  const V lo = d - half_extent - margin_m;
  const V hi = d + half_extent + margin_m;
  const V v_e = maxV(zero, v);
  const V ego_rest = v_e * v_e * (0.5 / std::max(ego_decel_mps2, 0.1));
  const V ego_stop = rule.reaction_s * v_e + ego_rest;
  const double b_o = std::max(rule.ov_decel_mps2, 0.1);
  const double b_f = std::max(rule.follower_decel_mps2, 0.1);
  for (int o = 0; o < ov.count; ++o) {
    // Entering: the body reaches the OV's band now and did not at the start.
    if (start.reaches(ov.d[o], ov.half_width[o])) continue;
    const M entering = (V(ov.d[o] + ov.half_width[o]) >= lo) & (V(ov.d[o] - ov.half_width[o]) <= hi);
    if (!any(entering)) continue;
    const V ds = road::deltaSOf(V(ov.s[o]), s, closed, length);
    const double lengths = half_length_m + ov.half_length[o] + margin_m;
    // In front of the OV: clear of it along the road, by what it needs to stop behind the ego braking at the
    // limit when it reacts after follower_reaction_s and brakes at follower_decel.
    const double v_f = std::max(0.0, ov.speed[o]);
    const V need = maxV(zero, rule.follower_reaction_s * v_f + v_f * v_f / (2.0 * b_f) - ego_rest);
    const M short_behind = negV(ds) - lengths < need;
    // Behind the OV: where the OV would rest, along the road from the body's centre.
    const double v_o = ov.speed_b[o];
    const V ov_rest = road::deltaSOf(V(ov.s_b[o]), s, closed, length) + v_o * v_o / (2.0 * b_o);
    const M short_ahead = lengths + ego_stop > ov_rest;
    const M in_front = ds <= zero;
    clear = clear & !(entering & ((in_front & short_behind) | ((!in_front) & short_ahead)));
  }
  return clear;
}

}  // namespace pfdrive::planner
