#pragma once
// lanekeep: follows the centre of the preferred lane and the vehicle ahead in it, never overtakes.
// The "never overtakes" reference in benchmarks.
//
// Lateral: the lane's curvature as feed-forward plus pure pursuit on the lane centre from the body centre,
// look-ahead L_d = lookahead_min + lookahead_time * v: delta_target = atan(L kappa) + atan(2 L sin(alpha) /
// L_d), alpha = atan2(d_lane - d, L_d) - heading error, plus the integral of the lateral error (a steering
// offset of the real vehicle leaves none); delta_dot = gain (delta_target - delta).
// Longitudinal: the Intelligent Driver Model (planner::Idm, the PF proposal's too),
//   a = a_max [1 - (v / v0)^exp - (s* / gap)^2],  s* = s0 + v T + v (v - v_lead) / (2 sqrt(a_max b)),
// on the nearest OV ahead whose box reaches into the ego's lane or the lane it drives to; a_max is the
// vehicle's, v0 at most its top speed.
#include "driver/driver.hpp"
#include "planner/common/lane_following.hpp"
#include "road/road.hpp"

namespace pfdrive::driver {

// Parameters of the lanekeep driver: pure-pursuit lane following on the preferred lane and IDM car following.
struct LanekeepParams {
  double desired_speed_mps = 15.0;    // IDM v0
  double time_headway_s = 1.5;        // IDM T
  double min_gap_m = 2.0;             // IDM s0 (bumper to bumper at standstill)
  double comfort_decel_mps2 = 2.0;    // IDM b
  double accel_exponent = 4.0;        // IDM delta
  double lookahead_min_m = 6.0;       // pure-pursuit look-ahead at standstill
  double lookahead_time_s = 0.8;      // look-ahead grows with speed by this time
  double steer_gain_1_s = 4.0;        // delta_dot = gain * (delta_target - delta), then limited
  double steer_integral_gain = 0.01;  // [rad/(m s)] integral of the lateral error: removes a steering offset
};

class LaneKeep final : public Driver {
 public:
  LaneKeep(const road::Road& road, const model::VehicleParams& vehicle, const LanekeepParams& params,
           int preferred_lane);
  std::string name() const override { return "lanekeep"; }
  model::Input act(const Observation& obs) override;

  // IDM acceleration for speed v, gap to the leader [m] (bumper to bumper) and its speed.
  double idmAccel(double v, double gap_m, double lead_speed_mps) const;
  // IDM acceleration on an empty road.
  double freeRoadAccel(double v) const;

 private:
  const road::Road& road_;
  model::VehicleParams vehicle_;
  LanekeepParams params_;
  planner::Idm idm_;
  int preferred_lane_;
  int lane_;  // the lane kept now: the preferred one unless it ends ahead
  int hint_ = -1;
  double integral_rad_ = 0.0;  // integral term of the steering target
  double last_t_s_ = -1.0;
};

}  // namespace pfdrive::driver
