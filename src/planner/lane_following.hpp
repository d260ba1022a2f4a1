#pragma once
// Lane following shared by the drivers and the planners: the lane steering law (lanekeep, the brake
// fallback) and the nearest leader in a lateral strip of the road (lanekeep's IDM, the run's TTC). The
// PF proposal (pf_kernel.cpp) applies the same steering law in a form without trigonometry of s, and
// the same strip test.
#include <limits>
#include <vector>

#include "model/vehicle_model.hpp"
#include "prediction/prediction.hpp"
#include "road/road.hpp"

namespace pfdrive::planner {

// The steering angle [rad] that follows the centre of `lane`: the lane's own curvature as feed-forward
// plus pure pursuit on the lane centre from the body centre `body` (its Frenet point) of the car in state
// x, look-ahead lookahead_m [m]:
//   delta_target = atan(L kappa_lane(s)) + atan(2 L sin(alpha) / L_d),
//   alpha = atan2(d_lane - d, L_d) - (psi + beta - road heading at s),  kappa_lane = kappa / (1 - kappa d_lane),
// with beta = atan(c tan(delta) / L) the angle between the body centre's velocity and the heading (c: the
// body centre's distance ahead of the rear axle). Without beta a car that follows a curve exactly would see
// a heading error of -c kappa and settle c kappa L_d towards the inside (0.3 m at L_d = 14 m on R = 60 m).
double laneSteeringTarget(const road::Road& road, const road::FrenetPoint& body, const model::State& x, int lane,
                          double lookahead_m, const model::VehicleGeometry& g);
// beta above [rad].
double bodySlipAngle(const model::State& x, const model::VehicleGeometry& g);

// A band of lateral offsets [lo_m, hi_m] of the road frame.
struct LateralStrip {
  double lo_m = 0.0;
  double hi_m = 0.0;
  // True when a body at offset d with half width half_width_m reaches into the strip (touching counts).
  bool reaches(double d, double half_width_m) const { return d + half_width_m >= lo_m && d - half_width_m <= hi_m; }
};
// The strip of `lane`, and the same widened to also cover offset d (a car between lanes sees both).
LateralStrip laneStrip(const road::Road& road, int lane);
LateralStrip laneStrip(const road::Road& road, int lane, double d);

struct Leader {
  int index = -1;  // into the obstacles; -1 when there is none
  double gap_m = std::numeric_limits<double>::infinity();  // bumper to bumper along the road
  double speed_mps = 0.0;
};
// The nearest obstacle ahead of the ego (body centre at arc length s, half length half_length_m) whose box
// reaches into the strip; ahead means its centre is further along the road (the shortest way round).
Leader nearestLeader(const road::Road& road, double s, double half_length_m, const LateralStrip& strip,
                     const std::vector<prediction::ObstacleState>& obstacles);

}  // namespace pfdrive::planner
