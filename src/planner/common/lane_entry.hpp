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
#include "planner/common/cost.hpp"
#include "planner/common/lane_following.hpp"
#include "planner/common/safety.hpp"
#include "road/road.hpp"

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

}  // namespace pfdrive::planner
