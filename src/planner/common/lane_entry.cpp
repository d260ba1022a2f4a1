#include "planner/common/lane_entry.hpp"

#include <algorithm>

namespace pfdrive::planner {

bool laneEntryClear(const road::Road& road, const ObstacleFrenet& of, int k, int k_commit, const BodyFrenet& body,
                    const LateralStrip& start, double ego_decel_mps2, double margin_m, const LaneEntryRule& rule) {
  if (!rule.enabled || of.steps == 0 || of.count == 0) return true;
  const int kk = std::clamp(k, 0, of.steps - 1);
  const int kb = std::clamp(k - std::max(0, k_commit), 0, of.steps - 1);
  const LateralStrip reach = bodyBand(body, margin_m);
  const double v_e = std::max(0.0, body.speed_mps);
  const double ego_stop = rule.reaction_s * v_e + v_e * v_e / (2.0 * std::max(ego_decel_mps2, 0.1));
  const double b_o = std::max(rule.ov_decel_mps2, 0.1);
  const double b_f = std::max(rule.follower_decel_mps2, 0.1);
  const double ego_rest = v_e * v_e / (2.0 * std::max(ego_decel_mps2, 0.1));
  for (int o = 0; o < of.count; ++o) {
    const std::size_t i = static_cast<std::size_t>(kk) * of.count + o;
    // Entering: the body reaches the OV's band now and did not at the start.
    if (!reach.reaches(of.d[i], of.half_width[i]) || start.reaches(of.d[i], of.half_width[i])) continue;
    const double ds = road.deltaS(of.s[i], body.s_m);
    const double lengths = body.half_length_m + of.half_length[i] + margin_m;
    if (ds <= 0.0) {
      // In front of the OV: clear of it along the road, by what it needs to stop behind the ego braking
      // at the limit when it reacts after follower_reaction_s and brakes at follower_decel.
      const double v_f = std::max(0.0, of.speed[i]);
      const double need = std::max(0.0, rule.follower_reaction_s * v_f + v_f * v_f / (2.0 * b_f) - ego_rest);
      if (-ds - lengths < need) return false;
      continue;
    }
    const std::size_t b = static_cast<std::size_t>(kb) * of.count + o;
    const double v_o = of.speed[b];
    // Behind the OV: where the OV would rest, along the road from the body's centre.
    const double ov_rest = road.deltaS(of.s[b], body.s_m) + v_o * v_o / (2.0 * b_o);
    if (lengths + ego_stop > ov_rest) return false;
  }
  return true;
}

}  // namespace pfdrive::planner
