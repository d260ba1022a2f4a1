#pragma once
// Prediction of the other vehicles (OVs) over a horizon, the obstacle sets S_k of eqs. (4)-(5).
//
// Each OV is dead-reckoned from its state at one instant: constant acceleration along the road (the
// estimated one, 0 when unknown; a braking OV stops and stays), and a
// lane-keeping lateral model that pulls its offset to the centre of its current lane with a first-order
// response, d(t) = d_lane + (d0 - d_lane) exp(-t / tau). A car that stands and does not pull away keeps its
// measured box; a car behind another in its lane stays behind it (no car is predicted through the one it
// follows), and the car behind the ego in its lane stays behind where the ego would be braking at its
// limit; a crawling car's box turns at most a lane change's drift off the road. The predicted footprint at
// step k is an oriented rectangle aligned with the predicted direction of travel. We check the ego at t_k
// against the boxes at t_k (the planner knows when, not only where).
#include <optional>
#include <string>
#include <vector>

#include "geometry/box.hpp"
#include "road/road.hpp"

namespace pfdrive::prediction {

// What is known of one OV at the prediction instant.
struct ObstacleState {
  std::string id;
  geometry::Vec2 centre = geometry::Vec2::Zero();  // centre of the body box, world frame [m]
  double heading_rad = 0.0;
  double speed_mps = 0.0;
  double length_m = 4.5;
  double width_m = 1.8;
  double accel_mps2 = 0.0;  // estimated longitudinal acceleration; braking is predicted down to standstill
  // In a junction on a link that is not our road's (crossing it, or going another way than our route): it does
  // not follow our road there, whatever it overlaps of it.
  bool on_other_link = false;

  // The body box now.
  geometry::OrientedBox box() const { return {centre, heading_rad, 0.5 * length_m, 0.5 * width_m}; }
};

// The ego as the leader of the car behind it in its lane: SUMO's car following brakes for it, so that car
// is predicted to stay behind where the ego would be, braking at decel_mps2 from the observation on (at the
// gap it has now if less than the standstill gap). Without it a car closing in from behind was
// dead-reckoned through the ego, and every plan that slowed down (for a turn, a yield, a queue) died on it.
struct EgoLeader {
  geometry::Vec2 centre = geometry::Vec2::Zero();  // the ego's body centre, world frame [m]
  double speed_mps = 0.0;
  double length_m = 0.0;    // the ego's length (model::VehicleGeometry)
  double decel_mps2 = 0.0;  // the ego's braking limit (model::VehicleLimits)
};

struct PredictionParams {
  double lateral_time_constant_s = 1.0;  // tau of the lane-keeping lateral model
  double growth_mps = 0.0;               // box inflation per second of look-ahead (uncertainty) [m/s]
  bool use_acceleration = true;          // dead-reckon with the estimated acceleration (else constant speed)
  double accel_filter_s = 0.2;           // time constant of the acceleration estimate from observed speeds
};

// S_k for k = 0..steps: boxes(k, o) is OV o at time t0 + k * dt.
class ObstacleSets {
 public:
  ObstacleSets() = default;
  ObstacleSets(int steps, int count, double dt_s);

  int steps() const { return steps_; }  // number of time steps held (k = 0 .. steps-1)
  int count() const { return count_; }  // number of OVs M
  double dt() const { return dt_s_; }
  const geometry::OrientedBox& at(int k, int o) const { return boxes_[k * count_ + o]; }
  geometry::OrientedBox& at(int k, int o) { return boxes_[k * count_ + o]; }
  // Speed of OV o at step k [m/s].
  double speedAt(int k, int o) const { return speeds_[k * count_ + o]; }
  double& speedAt(int k, int o) { return speeds_[k * count_ + o]; }

 private:
  int steps_ = 0;
  int count_ = 0;
  double dt_s_ = 0.0;
  std::vector<geometry::OrientedBox> boxes_;
  std::vector<double> speeds_;
};

// Predicts `steps` time steps k = 0 .. steps-1 at t_offset_s + k dt_s after the observation (with the
// default offset 0, k = 0 is the observed state itself). The OV's speed is kept along its lane: on a
// curve the reference arc length advances by v dt / (1 - kappa d).
ObstacleSets predict(const road::Road& road, const std::vector<ObstacleState>& obstacles, double dt_s, int steps,
                     const PredictionParams& params = {}, double t_offset_s = 0.0,
                     const std::optional<EgoLeader>& ego = std::nullopt);

}  // namespace pfdrive::prediction
