#pragma once
// Parameters of the particle-filter planner (paper, Table I and Sec. II-B), plain data with units.
// Loaded and validated from the scenario (ego.driver.pf); presets below.
#include "planner/common/cost.hpp"
#include "planner/common/safety.hpp"
#include "planner/planner.hpp"

namespace pfdrive::planner {

// The comfort limits of a plan (PfParams::comfort). A limit above the vehicle's leaves the vehicle's.
struct RideComfort {
  double max_accel_mps2 = 2.3;      // a <= this (nuPlan bounds the ride at 2.4)
  double max_decel_mps2 = 3.6;      // a >= -this
  double max_jerk_mps3 = 1.5;       // |a_k - a_k-1| <= this T_s
  double max_lat_accel_mps2 = 3.8;  // |v^2 tan(delta) / L| <= this
  // The proposal's speed on a curve: no faster than v^2 kappa = curve_share max_lat_accel at the look-ahead
  // point, the rest left for the steering that keeps the lane.
  double curve_share = 0.9;
  double max_lat_jerk_mps3 = 4.0;    // |v^2 delta_dot / L| <= this
  double noise_correlation_s = 1.0;  // tau of the proposal noise, rho = exp(-T_s / tau) per step (0: white)
};

// Delta-t, delta-t, T_s and T_f are RecedingHorizon's (planner.hpp); the requirements that price a trajectory
// (sigma_speed_mps, sigma_gap_m, d_min of eq. (9)) and the weights of the cost C, summed over the steps (the
// tree keeps the lowest), are CostParams' (common/cost.hpp).
struct PfParams : RecedingHorizon, CostParams {
  // Table I
  int particles = 100;              // N
  double resample_threshold = 0.5;  // gamma: resample when N_eff <= gamma N
  Budget budget;                    // deterministic calls per cycle, or wall-clock delta-t

  // Driving requirements y_k = [v_nom, 0, g_1..g_M] (eq. (8)) and the slack covariance R (eq. (10)); sqrt(R)
  // on v_x - v_nom and on g_o, and d_min, are CostParams':
  double nominal_speed_mps = 14.0;  // v_nom
  double sigma_lateral_m = 0.4;     // sqrt(R) on p_e, deviation from the centre of the mode's lane
  // sqrt(R) on the acceleration a (requirement 0): a ride without needless speed changes. Among particles
  // that meet the other requirements alike, the steadier weigh more, and the MMSE of eq. (17) no longer
  // wanders around a = 0 with the proposal noise. 0: no such requirement.
  double sigma_comfort_accel_mps2 = 0.7;

  // Proposal (14): inputs drawn around a feedback law that tracks the requirements (see pf_kernel.hpp).
  double sigma_accel_mps2 = 0.3;         // spread of a around the feedback
  double sigma_steer_rate_rad_s = 0.05;  // spread of delta_dot around the feedback
  double lookahead_min_m = 8.0;          // pure-pursuit look-ahead of the lateral feedback
  double lookahead_time_s = 1.0;
  double steer_gain_1_s = 2.5;
  double speed_gain_1_s = 0.6;  // a = gain (v_target - v) on a free road
  // The planner plans with this fraction of the vehicle's steering-rate limit; the rest is the tracker's,
  // to catch up with what the plan asks while the real steering lags (a plan at the full rate cannot be
  // tracked through a lag, and a lane change on a curve that falls behind cannot be recovered in the lane).
  double steer_rate_fraction = 0.8;
  // The lateral-motion check of eq. (16) counts on this fraction of the lateral-acceleration limit to stop
  // the lateral motion: a lane change planned at the limit, towards the outside of a curve, leaves a
  // tracker that lags behind it no room before the edge.
  double lateral_accel_fraction = 0.6;

  // Ride comfort: a plan stays inside these limits, below the vehicle's own (eval/comfort.hpp holds the run to
  // nuPlan's bounds); the vehicle's limits are left to emergencies, the brake fallback. The proposal's noise
  // is correlated across steps and its acceleration changes at most at the jerk limit, from the input being
  // applied when the plan starts: the MMSE of eq. (17) averages inputs that already move smoothly.
  RideComfort comfort;

  // Mode transitions (7): probability of keeping the current mode when the context says nothing.
  double mode_keep_prob = 0.4;

  SafetyMargins margins;
  LaneEntryRule lane_entry;  // entering an OV's path only where it could brake without a collision
  int max_tree_nodes = 6000;
  // Algorithm 1's calls run in waves of this many (lines 8-10 for each from the tree as the wave found it,
  // then lines 11-12 in call order): the calls of a wave run in parallel (PfPlanner::setThreads), and a
  // deterministic run gives the same bytes on any number of threads. 1 is Algorithm 1 as the paper has it,
  // each call starting from the tree its predecessor left; in real time a wave has at least one call per
  // thread.
  int calls_per_wave = 1;
};

// Table I of the paper at the Hamster's scale (1/18 of a car): N = 100, Delta-t = 0.6 s, delta-t = 0.1 s,
// T_s = 0.3 s, T_f = 5 s, delta_max = 15 deg, delta_dot_max = 10.5 deg/s, a_max = 0.2 m/s^2.
PfParams paperPreset();
// The same at full scale for our circuit: lengths scaled by k = 18, times kept, so speeds and
// accelerations scale by k and angles and angular rates stay.
PfParams fullScalePreset();
// Scales every length, speed and acceleration of p by k (times and angles stay).
PfParams scaled(const PfParams& p, double k);

// The vehicle as the PF planner plans with it: steer_rate_fraction of its steering rate, its acceleration and
// lateral acceleration limited to the comfort limits.
model::VehicleParams planningVehicle(const PfParams& p, model::VehicleParams vehicle);
// The lateral acceleration the lateral-motion check of eq. (16) counts on: lateral_accel_fraction of the
// vehicle's own limit (an emergency's, not the comfort limit).
double lateralReserve(const PfParams& p, const model::VehicleParams& vehicle);

}  // namespace pfdrive::planner
