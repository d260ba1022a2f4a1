// The lane-entry rule (planner/common/lane_entry.hpp) on the synthetic stadium's bottom straight: lane 0 at
// d = 0 (y = -1.75), lane 1 at d = 3.5 (y = +1.75), heading east, arc length s = x.
#include <gtest/gtest.h>

#include "planner/common/lane_entry.hpp"
#include "planner/pf/pf_planner.hpp"
#include "planning_scene.hpp"

namespace pfdrive::planner {
namespace {

class LaneEntryTest : public ::testing::Test, protected test::PlanningScene {
 protected:
  // ObstacleFrenet of the OVs, predicted at constant speed (step 0 = now).
  ObstacleFrenet frenetOf(const std::vector<prediction::ObstacleState>& ovs) const {
    ObstacleFrenet of;
    of.build(road, sets(ovs));
    return of;
  }
  // The ego's body straight on the road at (s, d), speed v.
  BodyFrenet body(double s, double d, double v) const {
    return {s, d, 0.5 * vehicle.geometry.width_m, 0.5 * vehicle.geometry.length_m, v};
  }
  bool clear(const ObstacleFrenet& of, int k, const BodyFrenet& b, const BodyFrenet& start) const {
    return laneEntryClear(road, of, k, 5, b, bodyBand(start, 0.5), vehicle.limits.max_decel_mps2, 0.5, rule);
  }
  LaneEntryRule rule;  // b_o = 6, rho = 0.4
};

TEST_F(LaneEntryTest, EnteringBehindAnOvNeedsTheStoppingDistanceTheOvCouldUndercut) {
  // Ego at v = 10 from lane 0 into lane 1 (body at d = 2.0 reaches the OV's band [2.6, 4.4] + 0.5 margin).
  // Ego stop: rho v + v^2 / (2 b_e) = 0.4 * 10 + 100 / 7.2 = 17.89 m; with half lengths 2.25 + 2.25 and the
  // 0.5 m margin the OV must rest at least 22.89 m ahead of the body's centre. An OV at 10 m/s rests
  // 100 / 12 = 8.33 m beyond where it is: 6 m ahead rests at 14.33 (too close), 15 m ahead at 23.33 (clear).
  const BodyFrenet start = body(50.0, 0.0, 10.0);
  const BodyFrenet entering = body(50.0, 2.0, 10.0);
  EXPECT_FALSE(clear(frenetOf({ov("ahead6", 56.0, 1, 10.0)}), 0, entering, start));
  EXPECT_TRUE(clear(frenetOf({ov("ahead15", 65.0, 1, 10.0)}), 0, entering, start));
  // A faster OV rests further on: 6 m ahead at 14 m/s rests 6 + 196 / 12 = 22.33 (< 22.89), at 15 m/s
  // 6 + 225 / 12 = 24.75.
  EXPECT_FALSE(clear(frenetOf({ov("fast14", 56.0, 1, 14.0)}), 0, entering, start));
  EXPECT_TRUE(clear(frenetOf({ov("fast15", 56.0, 1, 15.0)}), 0, entering, start));
  // Disabled, nothing is refused.
  rule.enabled = false;
  EXPECT_TRUE(clear(frenetOf({ov("ahead6", 56.0, 1, 10.0)}), 0, entering, start));
}

TEST_F(LaneEntryTest, OnlyEnteringAnOvsBandIsJudged) {
  const BodyFrenet start = body(50.0, 0.0, 10.0);
  // Still in its own lane: the body's band [-1.4, 1.4] does not reach the OV's [2.6, 4.4].
  EXPECT_TRUE(clear(frenetOf({ov("beside_ahead", 56.0, 1, 10.0)}), 0, body(50.0, 0.5, 10.0), start));
  // An OV ahead in the ego's own lane at the start is the car-following feedback's.
  EXPECT_TRUE(clear(frenetOf({ov("own_lane", 56.0, 0, 5.0)}), 0, body(50.0, 0.3, 10.0), start));
  // A body that started between the lanes already covered both bands.
  EXPECT_TRUE(clear(frenetOf({ov("ahead6", 56.0, 1, 10.0)}), 0, body(50.0, 2.5, 10.0), body(50.0, 1.75, 10.0)));
}

TEST_F(LaneEntryTest, EnteringInFrontOfAnOvLeavesItRoomToStop) {
  // The follower reacts after 1 s and brakes at 4 m/s^2; the ego brakes at 3.6. An OV at 10 m/s behind an
  // ego at 10 m/s needs 10 + 100 / 8 - 100 / 7.2 = 8.61 m of bumper gap plus the 0.5 m margin: its centre
  // 4.5 + 9.11 = 13.61 m behind. 10 m behind is refused, 15 m behind clear.
  const BodyFrenet start = body(50.0, 0.0, 10.0);
  const BodyFrenet entering = body(50.0, 2.0, 10.0);
  EXPECT_FALSE(clear(frenetOf({ov("behind10", 40.0, 1, 10.0)}), 0, entering, start));
  EXPECT_TRUE(clear(frenetOf({ov("behind15", 35.0, 1, 10.0)}), 0, entering, start));
  // A slower follower needs only the margin (6 + 36 / 8 - 100 / 7.2 < 0): 5.1 m behind is clear, but beside
  // the ego (centre 3 m behind, the boxes still overlapping along the road) is not, however slow it is.
  EXPECT_TRUE(clear(frenetOf({ov("slow_behind", 44.9, 1, 6.0)}), 0, entering, start));
  EXPECT_FALSE(clear(frenetOf({ov("beside", 47.0, 1, 0.0)}), 0, entering, start));
}

TEST_F(LaneEntryTest, TheOvMayBrakeFromCommitSecondsBeforeTheEntry) {
  // The OV is 6 m ahead at 10 m/s now; the ego enters at step 10 (3 s), 30 m further on, at the same
  // speed, so the OV is again 6 m ahead of it. With k_commit = 5 the OV's state at step 5 (1.5 s) counts:
  // it is then 15 m further than now, 6 + 15 - 30 = -9 m from the entering body, and rests at
  // -9 + 8.33 = -0.67 m: refused. With the entry at step 2 (0.6 s) the state now counts (step 0): the body
  // has moved 6 m, the OV is 0 m from it at step 0 and rests 8.33 m ahead: refused as well. At 30 m ahead
  // now the step-10 entry sees 30 + 15 - 30 = 15 m + 8.33 = 23.33 >= 22.89: clear.
  const ObstacleFrenet near = frenetOf({ov("near", 56.0, 1, 10.0)});
  EXPECT_FALSE(clear(near, 10, body(80.0, 2.0, 10.0), body(50.0, 0.0, 10.0)));
  EXPECT_FALSE(clear(near, 2, body(56.0, 2.0, 10.0), body(50.0, 0.0, 10.0)));
  EXPECT_TRUE(clear(frenetOf({ov("far", 80.0, 1, 10.0)}), 10, body(80.0, 2.0, 10.0), body(50.0, 0.0, 10.0)));
}

TEST_F(LaneEntryTest, BodyFrenetWidensWithTheHeading) {
  // Straight: half the width across the road. Turned by 0.1 rad: w/2 cos + l/2 sin.
  model::State x = egoAt(50.0, 0, 10.0);
  EXPECT_NEAR(bodyFrenet(road, x, vehicle.geometry).half_extent_m, 0.5 * vehicle.geometry.width_m, 1e-6);
  EXPECT_NEAR(bodyFrenet(road, x, vehicle.geometry).s_m, 50.0, 1e-6);
  x[model::kPsi] = 0.1;
  EXPECT_NEAR(bodyFrenet(road, x, vehicle.geometry).half_extent_m,
              0.5 * vehicle.geometry.width_m * std::cos(0.1) + 0.5 * vehicle.geometry.length_m * std::sin(0.1), 1e-3);
}

TEST_F(LaneEntryTest, ThePlannerDoesNotSlipInBehindAnOvAlongside) {
  // The ego (10 m/s, lane 0) closes on a slow OV (4 m/s, 15 m ahead); in lane 1, its preferred lane, an OV
  // runs alongside, 2 m ahead at 11 m/s. Without the rule the cheapest plan brakes and slips into lane 1
  // right behind that OV within 2.5 s (seeds 1-5, a gap of 7-8 m); with it the OV could brake to rest
  // 2 + 121 / 12 = 12 m ahead, well inside the ego's ~19 m stop, and no plan enters its band that soon.
  const prediction::ObstacleSets s = sets({ov("slow", 65.0, 0, 4.0), ov("alongside", 52.0, 1, 11.0)});
  auto entersBehindIt = [&](const Trajectory& t) {
    for (std::size_t i = 0; i < t.x.size() && t.dt_s * i <= 2.5; ++i) {
      const BodyFrenet b = bodyFrenet(road, t.x[i], vehicle.geometry);
      if (b.d_m + b.half_extent_m > 2.6 && 52.0 + 11.0 * t.dt_s * i > b.s_m) return true;
    }
    return false;
  };
  int entered_without = 0;
  int entered_with = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    for (bool enabled : {false, true}) {
      PfParams p = params;
      p.lane_entry.enabled = enabled;
      // The vehicle's own limits, not the comfort ones: a plan that brakes at once is what slips in.
      p.comfort.max_accel_mps2 = p.comfort.max_decel_mps2 = p.comfort.max_lat_accel_mps2 = 100.0;
      p.comfort.max_jerk_mps3 = p.comfort.max_lat_jerk_mps3 = 100.0;
      PfPlanner planner(p, vehicle, seed);
      const PlanResult r = planner.plan(problem(egoAt(50.0, 0, 10.0), s));
      ASSERT_FALSE(r.trajectory.empty());
      (enabled ? entered_with : entered_without) += entersBehindIt(r.trajectory) ? 1 : 0;
    }
  }
  EXPECT_EQ(entered_with, 0);
  EXPECT_GT(entered_without, 0) << "the scene no longer tempts the planner; the test proves nothing";
}

}  // namespace
}  // namespace pfdrive::planner
