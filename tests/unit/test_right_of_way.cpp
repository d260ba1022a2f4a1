#include "driver/right_of_way.hpp"

#include <gtest/gtest.h>

namespace pfdrive::driver {
namespace {

JunctionApproach approach(double distance_m, char state, std::vector<JunctionFoe> foes = {}) {
  JunctionApproach j;
  j.id = "in_0 -> out_0";
  j.distance_m = distance_m;
  j.crossing_m = 15.0;
  j.state = state;
  j.foes = std::move(foes);
  return j;
}

TEST(RightOfWay, PriorityAndGreenGoWhateverComes) {
  RightOfWay rules;
  for (const char state : {'G', 'M', 'O'}) {
    EXPECT_TRUE(rules.update({approach(20.0, state, {{10.0, 14.0, 5.0}})}, 10.0).empty()) << state;
  }
}

TEST(RightOfWay, RedHoldsTheEgoWhileItCanStopAndLetsItGoOnWhenItCannot) {
  RightOfWay rules;
  const std::vector<StopWall> walls = rules.update({approach(60.0, 'r')}, 14.0);
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_EQ(walls[0].reason, "red light");
  EXPECT_DOUBLE_EQ(walls[0].distance_m, 60.0);
  // 14 m/s stops in 16.3 m at 6 m/s^2: 10 m short of the line it goes on.
  RightOfWay late;
  EXPECT_TRUE(late.update({approach(10.0, 'r')}, 14.0).empty());
}

TEST(RightOfWay, AmberIsDecidedOnceWhenTheLightTurns) {
  // At 14 m/s the comfortable stop (3 m/s^2) takes 32.7 m.
  RightOfWay far;
  EXPECT_EQ(far.update({approach(50.0, 'y')}, 14.0).size(), 1u);
  EXPECT_EQ(far.update({approach(20.0, 'y')}, 8.0).size(), 1u);  // still stopping
  RightOfWay near;
  EXPECT_TRUE(near.update({approach(25.0, 'y')}, 14.0).empty());
  EXPECT_TRUE(near.update({approach(12.0, 'y')}, 14.0).empty());  // committed: it goes
}

TEST(RightOfWay, AYieldHoldsTheEgoForAFoeDueWhileItCrossesAndNotForOnePast) {
  RightOfWay rules;
  // Standing 5 m short of the line; a foe 40 m out at 13 m/s is there in 3 s, while the ego crosses.
  std::vector<StopWall> walls = rules.update({approach(5.0, 'm', {{40.0, 13.0, 5.0}})}, 0.0);
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_EQ(walls[0].reason, "yield");
  // A foe 200 m out comes after the ego has crossed; a standing one waits itself.
  EXPECT_TRUE(rules.update({approach(5.0, 'm', {{200.0, 13.0, 5.0}})}, 0.0).empty());
  EXPECT_TRUE(rules.update({approach(5.0, 'g', {{5.0, 0.0, 5.0}})}, 0.0).empty());
  // Far from the junction the yield is not decided yet.
  EXPECT_TRUE(RightOfWay().update({approach(120.0, 'm', {{40.0, 13.0, 5.0}})}, 10.0).empty());
}

TEST(RightOfWay, OnceCommittedTheEgoIsNotStoppedInsideTheJunction) {
  RightOfWay rules;
  // 10 m/s, 15 m out: the comfortable stop takes 16.7 m: it commits, then a foe appears.
  EXPECT_TRUE(rules.update({approach(15.0, 'm')}, 10.0).empty());
  EXPECT_TRUE(rules.update({approach(8.0, 'm', {{20.0, 13.0, 5.0}})}, 10.0).empty());
  // A junction it has passed is forgotten: the next time there it decides afresh.
  EXPECT_TRUE(rules.update({}, 10.0).empty());
  EXPECT_EQ(rules.update({approach(5.0, 'm', {{20.0, 13.0, 5.0}})}, 0.0).size(), 1u);
}

TEST(RightOfWay, AStopSignHoldsTheEgoUntilItHasStoodAtTheLine) {
  RightOfWay rules;
  EXPECT_EQ(rules.update({approach(30.0, 's')}, 8.0).front().reason, "stop sign");
  EXPECT_EQ(rules.update({approach(6.0, 's')}, 1.0).size(), 1u);
  EXPECT_TRUE(rules.update({approach(6.0, 's')}, 0.0).empty());  // halted: now a yield, with nothing due
  EXPECT_TRUE(rules.update({approach(5.5, 's')}, 1.0).empty());
}

TEST(RightOfWay, OnlyTheNearestWallCountsAndDisabledRulesHoldNothing) {
  RightOfWay rules;
  const std::vector<StopWall> walls = rules.update({approach(40.0, 'r'), approach(120.0, 'r')}, 10.0);
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_DOUBLE_EQ(walls[0].distance_m, 40.0);
  RightOfWayParams off;
  off.enabled = false;
  EXPECT_TRUE(RightOfWay(off).update({approach(40.0, 'r')}, 10.0).empty());
}

TEST(RightOfWay, TravelTimeAcceleratesToTheCrossingSpeedThenCruises) {
  const RightOfWay rules;
  // From rest at 1.5 m/s^2: 8 m/s after 5.33 s and 21.3 m.
  EXPECT_NEAR(rules.travelTime(21.333333, 0.0), 5.333333, 1e-5);
  EXPECT_NEAR(rules.travelTime(37.333333, 0.0), 7.333333, 1e-5);
  EXPECT_NEAR(rules.travelTime(28.0, 14.0), 2.0, 1e-12);  // faster than the crossing speed: its own
  EXPECT_EQ(rules.travelTime(-1.0, 5.0), 0.0);
}

}  // namespace
}  // namespace pfdrive::driver
