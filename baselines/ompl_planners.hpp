#pragma once
// OMPL baselines behind planner::Planner (OMPL 1.5.2; OMPL is included only in baselines/).
//
//   "rrt"     ompl::control::RRT   in (x, y, psi, v, delta, t), controls (a, delta_dot)
//   "sst"     ompl::control::SST   the same set-up; anytime: keeps improving until the budget ends
//   "rrtstar" ompl::geometric::RRTstar on a Reeds-Shepp space (x, y, yaw) of the minimum turning
//             radius wheelbase / tan(max_steer), then a speed profile, a tracking re-simulation, a check.
//
// Control planners. The state propagator is model::step over T_s = PfParams::step_s with the control
// projected by model::clampInput first; control durations are 1..OmplParams::max_control_steps whole
// steps of T_s, so the OMPL control path maps onto the T_s grid exactly (each control held whole steps).
// Time is a state dimension (seconds since problem.t0_s, weight 0 in the distance) and a state is valid
// when t is in [0, T_f], model::isAdmissible, onRoad(margins.road_m) and obstacleFreeAt(t, margins.
// obstacle_m). The propagator also checks SafetyMargins::substeps points inside each step (as
// trajectoryIsSafe does) and marks the result invalid (t = -1) when one of them is unsafe.
// SST minimises the stage cost of TrajectoryCost (motion cost = (t2 - t1) / T_s * stage(x2)); RRT
// stops at its first exact solution.
//
// RRT*. Geometric states are rear-axle poses; a state is valid on the road (margins.road_m) and clear of
// the OV boxes (margins.obstacle_m) at the time the ego would pass there, estimated from the arc length
// ahead under the speed profile's constant acceleration towards v_nom (checked at that time and
// +-OmplParams::time_slack_s, since the final timing also depends on curvature and the leader).
// A motion is valid when its interpolated states are, and it drives forwards (a Reeds-Shepp edge may
// be a reversed b->a curve: rejected). The path cost is OMPL's path length. Speed profile along the path
// (why: RRT* gives a geometric path only; the PF planner drives towards v_nom, so the baseline does the
// same within what the car can do): accelerate at profile_accel_mps2 towards v_nom, capped by
// sqrt(lateral_accel_max / |kappa|) with kappa the path curvature over a pure-pursuit look-ahead window
// (what the tracker really drives), and a backward pass so that the ego slows down in time for a curve.
// Times follow from t = integral ds / v. The predicted leader limits the speed in the tracker: a gap law
// keeps the ego d_min(v) (eq. (9)) behind the nearest OV ahead in its current or target lane. The tracker
// (pure pursuit + speed tracking, clampInput, model::step) re-simulates the path at T_s.
//
// Goal region (all three): the ego's body centre in the stretch of a lane
//   s - s0 in [goal_near_fraction * v_nom * T_f, v_nom * T_f],  |d - lane centre| < goal_half_width_m,
// s0 the ego's body centre at t0, and the yaw within goal_yaw_tol_rad of the road heading (so that the
// end state can settle in the lane).
// Lane rule: the preferred lane first, unless its goal is blocked, then the other lane (the neighbour of
// the preferred lane closer to the ego; on a two-lane road, the other lane). A lane's goal is blocked when
// an OV predicted in that lane at the end of the horizon (last obstacle step <= T_f) is ahead of the
// ego's rear bumper and not past the stretch's far end plus its half length: the ego would have to pass
// it inside the lane. The first lane gets half the budget; if it gives no safe trajectory reaching the
// goal, the second lane gets what is left. An anytime planner (SST, RRT*) that reached the first goal
// goes on improving it until the whole budget is spent. When no lane's goal is reached, the safe
// approximate solution that lasts longest (then cheapest) is used.
//
// Output: states at t0 + k T_s (k = 0..K, K = floor(T_f / T_s)) from problem.start, re-simulated with
// model::step, so x and u agree with the model exactly. A trajectory that reaches the goal before T_f is
// continued to K steps by the same tracker on the goal lane (so C sums over the same horizon as the PF
// planner's); if that tail is unsafe it is cut at the goal. cost = TrajectoryCost::total (mode-change
// costs are not added); mode from the end lane vs the start lane. Every returned trajectory passed
// trajectoryIsSafe; with none: the PF planner's fallback (the previous plan re-simulated from the start
// if still safe -> kKeptCommitted, else brakeInLane -> kFallbackBrake).
//
// Budget. Deterministic: calls * iterations_per_call iterations (an iteration = one evaluation of the
// termination condition = one loop of the planner), repeatable. Real time: budget.wall_s of wall clock.
// Seeds: ompl::RNG::setSeed once per process (a static guard, setSeed works only once), and, because
// OMPL's generators draw their seeds from one process-wide sequence, every RNG we can reach (the
// planner's, our state/control/goal samplers') gets a local seed from (seed, cycle, lane attempt): the same
// seed gives the same sequence of plans in any process.
// Diagnostics: calls = iterations spent, calls_added = 1 when a lane's goal was reached (0: approximate or
// fallback), tree_nodes = OMPL tree vertices summed over the lane attempts, plan_time_ms = wall clock.
// Tree reuse: none. The OMPL problem (bounds, goal, times relative to t0) is rebuilt every cycle and the
// tree dropped (the states' times would be stale); clear() also forgets the last plan.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/vehicle_model.hpp"
#include "planner/pf/pf_params.hpp"
#include "planner/planner.hpp"

namespace pfdrive::baselines {

struct OmplParams {
  int iterations_per_call_control = 150;    // deterministic: iterations per Budget::calls (rrt, sst)
  int iterations_per_call_rrtstar = 40;     // deterministic: iterations per Budget::calls (rrtstar)
  int max_control_steps = 4;                // control durations 1..this many steps of T_s
  int directed_control_samples = 8;         // SimpleDirectedControlSampler k: best of k random controls
  double goal_bias = 0.1;                   // probability of sampling the goal region
  double goal_near_fraction = 0.6;          // goal stretch starts at this fraction of v_nom * T_f ahead
  double goal_half_width_m = 1.0;           // |d - lane centre| below this
  double goal_yaw_tol_rad = 0.1;            // |yaw - road heading| below this at the goal
  double sample_heading_spread_rad = 0.15;  // sampled headings: road heading +- this
  double sst_selection_radius = 1.5;        // SST delta_BN (distance units: m, rad x heading_weight, ...)
  double sst_pruning_radius = 0.75;         // SST delta_s
  double heading_weight_m = 4.0;            // distance weight of psi (m per rad)
  double speed_weight_s = 0.3;              // distance weight of v (m per m/s)
  double steer_weight_m = 4.0;              // distance weight of delta (m per rad)
  double rrtstar_range_m = 15.0;            // RRT* maximum edge length
  double motion_resolution_m = 1.0;         // RRT* edge checking / path interpolation spacing
  double time_slack_s = 0.4;                // RRT* obstacle check also at t_est +- this
  double profile_accel_mps2 = 1.5;          // speed profile acceleration / deceleration
  double lateral_accel_max_mps2 = 2.0;      // speed profile cap v <= sqrt(a_lat / |kappa|)
  double speed_gain_1_s = 1.0;              // tracker: a = gain (v_ref - v) + feed-forward
  double gap_gain_1_s2 = 0.3;               // tracker gap law: a = gap_gain (gap - d_min) + rel_gain dv
  double rel_speed_gain_1_s = 0.8;
};

// name: "rrt", "sst" or "rrtstar"; throws std::invalid_argument otherwise.
std::unique_ptr<planner::Planner> makeOmplPlanner(const std::string& name, const planner::PfParams& params,
                                                  const model::VehicleParams& vehicle, std::uint64_t seed,
                                                  const OmplParams& ompl = {});

// The names makeOmplPlanner accepts.
std::vector<std::string> omplPlannerNames();

}  // namespace pfdrive::baselines
