// How a step is judged (eval/judge.hpp), on the synthetic stadium: the sample's progress, lane, gaps and
// TTC, contacts and whose fault they were, and OVs that vanish or jump.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "eval/judge.hpp"
#include "stadium.hpp"

namespace pfdrive::eval {
namespace {

constexpr double kDt = 0.025;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The stadium's bottom straight runs east from x = 0 along y = 0; lane 1 (inner) has its centre at
// y = +1.75, lane 0 at y = -1.75. The ego's rear axle is 1.35 m behind its body centre (4.5 m long,
// 0.9 m rear overhang).
model::State ego(double x_m, double y_m, double v_mps) {
  model::State x = model::State::Zero();
  x[model::kPX] = x_m;
  x[model::kPY] = y_m;
  x[model::kVx] = v_mps;
  return x;
}

prediction::ObstacleState ov(const std::string& id, double centre_x_m, double centre_y_m, double v_mps) {
  prediction::ObstacleState o;
  o.id = id;
  o.centre = geometry::Vec2(centre_x_m, centre_y_m);
  o.speed_mps = v_mps;
  return o;
}

TEST(TimeToCollision, IsTheGapOverTheClosingSpeed) {
  planner::Leader l;
  l.index = 0;
  l.gap_m = 10.0;
  l.speed_mps = 5.0;
  EXPECT_DOUBLE_EQ(timeToCollision(l, 15.0), 1.0);  // 10 m / (15 - 5) m/s
  EXPECT_EQ(timeToCollision(l, 5.0), kInf);         // not closing
  l.gap_m = -0.3;                                   // boxes overlapping along the road
  EXPECT_DOUBLE_EQ(timeToCollision(l, 15.0), 0.0);
  EXPECT_EQ(timeToCollision(planner::Leader{}, 15.0), kInf);  // no leader
}

TEST(StepJudge, LeaderAheadInTheLaneGivesGapAndTtc) {
  const road::Road road = test::stadiumRoad();
  const model::VehicleGeometry g;
  const model::State x0 = ego(50.0, 1.75, 10.0);
  StepJudge judge(road, g, /*preferred_lane=*/1, kDt, x0);
  // Ego body centre at x = 51.35; the OV's centre 30 m further: bumper gap 30 - 2.25 - 2.25 = 25.5 m,
  // closing at 10 - 5 = 5 m/s: TTC 5.1 s. A second OV in the other lane, nearer, is no leader.
  const std::vector<prediction::ObstacleState> ovs = {ov("lead", 81.35, 1.75, 5.0), ov("side", 61.35, -1.75, 10.0)};
  const StepSample s = judge.measure(0.0, x0, ovs, {1, 0}, {});
  EXPECT_EQ(s.lane, 1);
  EXPECT_TRUE(s.in_preferred_lane);
  EXPECT_FALSE(s.off_road);
  EXPECT_NEAR(s.ttc_s, 25.5 / 5.0, 1e-6);
  EXPECT_EQ(judge.leader().index, 0);
  EXPECT_NEAR(judge.leader().gap_m, 25.5, 1e-6);
  // The nearest box is the side OV's: 10 m ahead centre to centre less both lengths, 3.5 m across less
  // both widths: the corners are |(10 - 4.5, 3.5 - 1.8)| = |(5.5, 1.7)| apart.
  EXPECT_EQ(judge.nearestIndex(), 1);
  EXPECT_NEAR(s.min_gap_m, std::hypot(5.5, 1.7), 1e-6);
  EXPECT_NEAR(s.ds_m, 0.0, 1e-9);  // no progress before the first step
  EXPECT_TRUE(s.colliding.empty());
}

TEST(StepJudge, ProgressAccelerationAndSteeringRateAreOverTheStep) {
  const road::Road road = test::stadiumRoad();
  const model::VehicleGeometry g;
  StepJudge judge(road, g, 1, kDt, ego(50.0, 1.75, 10.0));
  model::State x1 = ego(50.25, 1.75, 10.05);
  x1[model::kDelta] = 0.001;
  const StepSample s = judge.measure(kDt, x1, {}, {}, {});
  // 0.25 m along the straight; (10.05 - 10) / 0.025 = 2 m/s^2; 0.001 rad / 0.025 s = 0.04 rad/s.
  EXPECT_NEAR(s.ds_m, 0.25, 1e-9);
  EXPECT_NEAR(s.accel_mps2, 2.0, 1e-9);
  EXPECT_NEAR(s.steer_rate_rad_s, 0.04, 1e-9);
  // v^2 tan(delta) / L = 10.05^2 * tan(0.001) / 2.7.
  EXPECT_NEAR(s.lat_accel_mps2, 10.05 * 10.05 * std::tan(0.001) / 2.7, 1e-12);
  EXPECT_EQ(s.min_gap_m, kInf);
  EXPECT_EQ(judge.nearestIndex(), -1);
  EXPECT_EQ(s.ttc_s, kInf);
}

TEST(StepJudge, ContactsAreOursAndSumosAndAStandingEgoIsNotAtFault) {
  const road::Road road = test::stadiumRoad();
  const model::VehicleGeometry g;
  const model::State x = ego(50.0, 1.75, 0.2);  // standing: below 0.5 m/s
  StepJudge judge(road, g, 1, kDt, x);
  // "touch" overlaps the ego's box (centre 4 m ahead of the ego's, both 4.5 m long); SUMO reports "far".
  const StepSample s = judge.measure(0.0, x, {ov("touch", 55.35, 1.75, 3.0)}, {1}, {"far"});
  EXPECT_EQ(s.colliding, (std::set<std::string>{"touch", "far"}));
  EXPECT_EQ(s.sumo_colliding, (std::set<std::string>{"far"}));
  ASSERT_EQ(s.not_ego_fault.count("touch"), 1u);
  EXPECT_EQ(s.not_ego_fault.at("touch"), "the ego was standing");
  EXPECT_DOUBLE_EQ(s.min_gap_m, 0.0);
}

TEST(FaultJudge, AnOvHittingFromBehindIsNotTheEgosFault) {
  FaultJudge judge;
  geometry::OrientedBox ego_box{geometry::Vec2(51.35, 1.75), 0.0, 2.25, 0.9};
  // The OV's centre 3 m behind the ego's, behind its rear bumper (2.25 m), and faster: hit from behind.
  EXPECT_EQ(judge.notEgoFault(1.0, ego_box, 10.0, ov("rear", 48.35, 1.75, 12.0)), "hit from behind");
  // Slower than the ego: the ego backed into it, or ran over it.
  EXPECT_EQ(judge.notEgoFault(1.0, ego_box, 10.0, ov("rear", 48.35, 1.75, 8.0)), "");
  // Ahead and never changed lane: the ego ran into it.
  EXPECT_EQ(judge.notEgoFault(1.0, ego_box, 10.0, ov("front", 55.0, 1.75, 8.0)), "");
}

TEST(FaultJudge, ACutInWithASmallTtcIsNotTheEgosFaultForFiveSeconds) {
  const road::Road road = test::stadiumRoad();
  FaultJudge judge;
  const road::FrenetPoint ego_f = road.toFrenet(geometry::Vec2(51.35, 1.75));
  // The OV drives beside the ego in lane 0, then appears in lane 1 with its centre 6 m ahead: bumper gap
  // 6 - 2.25 - 2.25 = 1.5 m, closing at 10 - 7 = 3 m/s: TTC 0.5 s, below 2 s.
  judge.observe(0.0, road, ego_f, 1, 10.0, 2.25, {ov("cutter", 55.0, -1.75, 7.0)}, {0});
  judge.observe(0.1, road, ego_f, 1, 10.0, 2.25, {ov("cutter", 57.35, 1.75, 7.0)}, {1});
  const geometry::OrientedBox ego_box{geometry::Vec2(51.35, 1.75), 0.0, 2.25, 0.9};
  EXPECT_EQ(judge.notEgoFault(2.0, ego_box, 10.0, ov("cutter", 55.0, 1.75, 7.0)),
            "cut in at t = 0.10 s, 1.50 m ahead, with a TTC of 0.50 s");
  EXPECT_EQ(judge.notEgoFault(5.2, ego_box, 10.0, ov("cutter", 55.0, 1.75, 7.0)), "");  // 5.1 s later
}

TEST(FaultJudge, AFasterCarLandingOnTheEgosBumperIsACutInThoughItsTtcIsInfinite) {
  const road::Road road = test::stadiumRoad();
  const road::FrenetPoint ego_f = road.toFrenet(geometry::Vec2(51.35, 1.75));
  const geometry::OrientedBox ego_box{geometry::Vec2(51.35, 1.75), 0.0, 2.25, 0.9};
  // Pulling away from beside the ego (6 m/s against its 1 m/s), SUMO's instantaneous lane change puts it
  // 0.4 m ahead of the ego's bumper: the ego could not have kept clear of that.
  FaultJudge close;
  close.observe(0.0, road, ego_f, 1, 1.0, 2.25, {ov("cutter", 55.0, -1.75, 6.0)}, {0});
  close.observe(0.1, road, ego_f, 1, 1.0, 2.25, {ov("cutter", 56.25, 1.75, 6.0)}, {1});
  EXPECT_EQ(close.notEgoFault(0.2, ego_box, 1.0, ov("cutter", 56.25, 1.75, 6.0)),
            "cut in at t = 0.10 s, 0.40 m ahead, with a TTC of inf s");
  // 1.5 m ahead and faster: room enough; a contact after it is the ego's.
  FaultJudge roomy;
  roomy.observe(0.0, road, ego_f, 1, 1.0, 2.25, {ov("cutter", 55.0, -1.75, 6.0)}, {0});
  roomy.observe(0.1, road, ego_f, 1, 1.0, 2.25, {ov("cutter", 57.35, 1.75, 6.0)}, {1});
  EXPECT_EQ(roomy.notEgoFault(0.2, ego_box, 1.0, ov("cutter", 57.35, 1.75, 6.0)), "");
}

TEST(FaultJudge, AVehicleSumoInsertsJustAheadInTheEgosLaneCountsAsACutIn) {
  const road::Road road = test::stadiumRoad();
  FaultJudge judge;
  const road::FrenetPoint ego_f = road.toFrenet(geometry::Vec2(51.35, 1.75));
  // Present from the start 6 m ahead: no cut-in; departing there later (first seen at 3 s): one.
  judge.observe(0.0, road, ego_f, 1, 10.0, 2.25, {ov("there", 57.35, 1.75, 0.0)}, {1});
  judge.observe(3.0, road, ego_f, 1, 10.0, 2.25, {ov("there", 57.35, 1.75, 0.0), ov("new", 57.35, 1.75, 0.0)}, {1, 1});
  const geometry::OrientedBox ego_box{geometry::Vec2(51.35, 1.75), 0.0, 2.25, 0.9};
  EXPECT_EQ(judge.notEgoFault(3.2, ego_box, 10.0, ov("there", 55.0, 1.75, 0.0)), "");
  EXPECT_EQ(judge.notEgoFault(3.2, ego_box, 10.0, ov("new", 55.0, 1.75, 0.0)),
            "cut in at t = 3.00 s, 1.50 m ahead, with a TTC of 0.15 s");
}

TEST(IncidentWatch, UnscheduledDisappearancesAndJumpsAreIncidents) {
  MetricsRecorder r("s", "p", 1, 10.0, kDt);
  IncidentWatch watch;
  watch.notice({ov("a", 0.0, 0.0, 10.0), ov("b", 10.0, 0.0, 10.0), ov("c", 20.0, 0.0, 10.0)}, 0.0, kDt, r);
  // One step later: "a" moved 0.25 m (10 m/s), "b" 30 m (more than 10 m/s * 0.025 s + 5 m), "c" is gone.
  watch.notice({ov("a", 0.25, 0.0, 10.0), ov("b", 40.0, 0.0, 10.0)}, kDt, kDt, r);
  const std::vector<RunIncident>& inc = r.current().incidents;
  ASSERT_EQ(inc.size(), 2u);
  EXPECT_EQ(inc[0].what, "b jumped 30.000000 m");
  EXPECT_EQ(inc[1].what, "c left the simulation");
  EXPECT_DOUBLE_EQ(inc[1].t_s, kDt);
}

TEST(IncidentWatch, ScheduledRemovalsAndTeleportsAreNot) {
  MetricsRecorder r("s", "p", 1, 10.0, kDt);
  IncidentWatch watch;
  watch.notice({ov("a", 0.0, 0.0, 10.0), ov("b", 10.0, 0.0, 10.0)}, 0.0, kDt, r);
  watch.expectGone("a");
  watch.expectJump("b");
  watch.notice({ov("b", 100.0, 0.0, 10.0)}, kDt, kDt, r);
  EXPECT_TRUE(r.current().incidents.empty());
  // Expected once: a second jump of "b" is an incident again.
  watch.notice({ov("b", 200.0, 0.0, 10.0)}, 2 * kDt, kDt, r);
  ASSERT_EQ(r.current().incidents.size(), 1u);
  EXPECT_EQ(r.current().incidents[0].what, "b jumped 100.000000 m");
}

TEST(IncidentWatch, GoneOvsAreReportedInTheOrderOfTheirIds) {
  MetricsRecorder r("s", "p", 1, 10.0, kDt);
  IncidentWatch watch;
  watch.notice({ov("z", 0.0, 0.0, 1.0), ov("m", 5.0, 0.0, 1.0), ov("a", 9.0, 0.0, 1.0)}, 0.0, kDt, r);
  watch.notice({}, kDt, kDt, r);
  const std::vector<RunIncident>& inc = r.current().incidents;
  ASSERT_EQ(inc.size(), 3u);
  EXPECT_EQ(inc[0].what, "a left the simulation");
  EXPECT_EQ(inc[1].what, "m left the simulation");
  EXPECT_EQ(inc[2].what, "z left the simulation");
}

}  // namespace
}  // namespace pfdrive::eval
