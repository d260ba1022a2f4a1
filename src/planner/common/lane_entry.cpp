#include "planner/common/lane_entry.hpp"

#include <algorithm>

namespace pfdrive::planner {

LaneEntryOvs laneEntryOvs(const ObstacleFrenet& of, int k, int k_commit, const LaneEntryRule& rule) {
  if (!rule.enabled || of.steps == 0 || of.count == 0) return {};
  const ObstacleFrenet::Row at = of.row(std::clamp(k, 0, of.steps - 1));
  const ObstacleFrenet::Row commit = of.row(std::clamp(k - std::max(0, k_commit), 0, of.steps - 1));
  return {at.s, at.d, at.half_length, at.half_width, at.speed, commit.s, commit.speed, of.count};
}

bool laneEntryClear(const road::Road& road, const ObstacleFrenet& of, int k, int k_commit, const BodyFrenet& body,
                    const LateralStrip& start, double ego_decel_mps2, double margin_m, const LaneEntryRule& rule) {
  const LaneEntryOvs ov = laneEntryOvs(of, k, k_commit, rule);
  if (ov.count == 0) return true;
  return laneEntryClearOf<double>(body.s_m, body.d_m, body.half_extent_m, body.speed_mps, body.half_length_m, ov,
                                  road.closed(), road.length(), start, ego_decel_mps2, margin_m, rule);
}

}  // namespace pfdrive::planner
