#pragma once
// Lane following shared by the drivers and the planners: the lane steering law (lanekeep, the brake
// fallback, the PF proposal in a form without trigonometry of s), the leader test of every leader search
// (lanekeep, the run's TTC, the PF proposal, the PF mode model, the OMPL tracker) and the Intelligent
// Driver Model (lanekeep, the PF proposal).
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "common/lane_math.hpp"
#include "common/lanes.hpp"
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

// The same law for the PF proposal's hot loop, from what a particle carries: the road frame at the body centre
// (offset d, the normal (nx, ny) giving the road heading), cos and sin of the heading psi, tan(beta) of the
// slip angle, the lane's offset d_lane [m] and its curvature kappa_lane at the particle's s [1/m]. No
// trigonometry of s: the course error's cosine and sine come from the normal, sin(alpha) from the
// angle-difference identity, the arctangents common/lane_math.hpp's. Over a double or a SIMD batch of particles
// (common/lanes.hpp). Agrees with laneSteeringTarget to rounding (test_lane_following.cpp).
template <typename V>
V laneSteeringTargetFromNormal(const V& d, const V& nx, const V& ny, const V& cos_psi, const V& sin_psi,
                               const V& tan_beta, double d_lane, const V& lookahead_m, const V& kappa_lane,
                               double wheelbase_m) {
  using std::sqrt;
  // Heading relative to the road, then turned by beta: the body centre's course relative to the road, its cos
  // and sin times 1 / cos(beta) = sqrt(1 + tan(beta)^2).
  const V cos_head = cos_psi * ny - sin_psi * nx;
  const V sin_head = sin_psi * ny + cos_psi * nx;
  const V cos_rel_scaled = cos_head - sin_head * tan_beta;
  const V sin_rel_scaled = sin_head + cos_head * tan_beta;
  // alpha = atan2(d_lane - d, L_d) - course error: sin(alpha) L_d is the cross product of the two directions over
  // their lengths' product, one square root and one division for both.
  const V to_lane = d_lane - d;
  const V lengths = sqrt((1.0 + tan_beta * tan_beta) * (to_lane * to_lane + lookahead_m * lookahead_m));
  const V cross = to_lane * cos_rel_scaled - lookahead_m * sin_rel_scaled;
  return lanes::atanOf(wheelbase_m * kappa_lane) + lanes::atanOf(2.0 * wheelbase_m * cross / (lookahead_m * lengths));
}
inline double laneSteeringTargetFromNormal(const road::Road& road, const road::FrenetPoint& body, double cos_psi,
                                           double sin_psi, double tan_beta, double d_lane, double lookahead_m,
                                           double wheelbase_m) {
  return laneSteeringTargetFromNormal<double>(body.d, body.nx, body.ny, cos_psi, sin_psi, tan_beta, d_lane, lookahead_m,
                                              road.curvatureAtOffset(body.s, d_lane), wheelbase_m);
}

// The lane to keep at arc length s for a driver who wants `wanted`: `wanted` when it exists at s and runs
// on for at least need_m, else the lane nearest to it that does (the one running farthest when none does).
// Where lanes end (a lane drop, the end of an acceleration lane), this is the lane to be in before. Where every
// lane at s ends within need_m and one that opens ahead before them runs on farther (a turn lane), the lane at
// s next to it.
int continuingLane(const road::Road& road, double s, int wanted, double need_m);
// How far ahead a lane must go on to be kept at speed v: fifteen seconds of driving, at least 200 m.
inline double laneRunNeeded(double v_mps) { return std::max(200.0, 15.0 * v_mps); }
// The speed to aim for with the front of the car at arc length s in `lane`, for a driver who wants v_want:
// within the lane's speed limit there (SUMO's cars keep the limit of the lane their front is on), and slow
// enough to come down to every lower limit ahead (of the same road lane, from the edge where it starts),
// braking at decel_mps2 to reach it lead_m before [m/s].
double limitedSpeed(const road::Road& road, double s, int lane, double v_want, double decel_mps2, double lead_m);
// The braking for lower limits ahead [m/s^2], and how long before a limit it is to be reached [s]: the lag
// of planning and tracking behind the target.
inline constexpr double kSpeedLimitDecelMps2 = 1.0;
inline constexpr double kSpeedLimitLeadS = 2.5;
// A change from lane `from` into `to` at s leads somewhere: `to` exists at s and runs on at least as far
// as `from`, or for three times need_m (an acceleration lane is not worth entering from the main road; a
// third lane that ends in two kilometres is, for an overtaking).
bool laneWorthEntering(const road::Road& road, double s, int from, int to, double need_m);

// A band of lateral offsets [lo_m, hi_m] of the road frame.
struct LateralStrip {
  double lo_m = 0.0;
  double hi_m = 0.0;
  // True when a body at offset d with half width half_width_m reaches into the strip (touching counts).
  bool reaches(double d, double half_width_m) const { return d + half_width_m >= lo_m && d - half_width_m <= hi_m; }
};
// The strip of `lane` at arc length s, and the same widened to also cover offset d (a car between lanes
// sees both).
LateralStrip laneStrip(const road::Road& road, double s, int lane);
LateralStrip laneStrip(const road::Road& road, double s, int lane, double d);
// The strip of a body at offset d of half width half_width_m (across the road), widened by slack_m on each
// side: what it cannot pass without coming closer than slack_m.
inline LateralStrip bodyStrip(double d, double half_width_m, double slack_m) {
  return {d - half_width_m - slack_m, d + half_width_m + slack_m};
}

// A box in the road frame: centre arc length and offset, half extents along and across the road [m].
struct RoadBox {
  double s_m = 0.0;
  double d_m = 0.0;
  double half_length_m = 0.0;
  double half_width_m = 0.0;
};

// How far an OV leads the ego along the road: centre to centre (> 0) and bumper to bumper.
struct Lead {
  double ahead_m = 0.0;
  double gap_m = 0.0;
};
// The leader test of every leader search: the OV `ov` leads the ego (body centre at arc length s, half length
// half_length_m) when its box reaches into `strip` and its centre is ahead, the shortest way round; nullopt
// when it does not.
inline std::optional<Lead> leads(const road::Road& road, double s, double half_length_m, const LateralStrip& strip,
                                 const RoadBox& ov) {
  if (!strip.reaches(ov.d_m, ov.half_width_m)) return std::nullopt;
  const double ahead = road.deltaS(ov.s_m, s);
  if (ahead <= 0.0) return std::nullopt;
  return Lead{ahead, ahead - half_length_m - ov.half_length_m};
}

struct Leader {
  int index = -1;                                          // into the obstacles; -1 when there is none
  double gap_m = std::numeric_limits<double>::infinity();  // bumper to bumper along the road
  double speed_mps = 0.0;
};
// The nearest obstacle that leads() the ego (body centre at arc length s, half length half_length_m) in the
// strip: the smallest gap.
Leader nearestLeader(const road::Road& road, double s, double half_length_m, const LateralStrip& strip,
                     const std::vector<prediction::ObstacleState>& obstacles);

// The Intelligent Driver Model (Treiber, Hennecke and Helbing, 2000):
//   a = a_max [1 - (v / v0)^delta] - sum over the leaders of a_max (s* / gap)^2,
//   s* = s0 + max(0, v T + v (v - v_lead) / (2 sqrt(a_max b))),
// with gap bumper to bumper (at least 0.1 m). lanekeep counts its nearest leader, the PF proposal every OV
// that leads it in the target lane.
struct IdmParams {
  // Defaults: Treiber's highway values.
  double max_accel_mps2 = 1.0;      // a_max
  double comfort_decel_mps2 = 1.5;  // b
  double desired_speed_mps = 33.3;  // v0, > 0
  double accel_exponent = 4.0;      // delta (4, the usual value, is computed by squaring)
  double min_gap_m = 2.0;           // s0
  double time_headway_s = 1.5;      // T
};
class Idm {
 public:
  explicit Idm(const IdmParams& p)
      : p_(p),
        inv_v0_(1.0 / p.desired_speed_mps),
        inv_two_sqrt_ab_(1.0 / (2.0 * std::sqrt(p.max_accel_mps2 * p.comfort_decel_mps2))) {}
  double desiredSpeed() const { return p_.desired_speed_mps; }
  // a_max [1 - (v / v0)^delta], a negative v counted as 0 [m/s^2].
  double freeRoad(double v) const { return freeRoadOf(v); }
  // The same towards a desired speed of its own, v0 > 0 (a curve's, below the model's).
  double freeRoad(double v, double v0) const { return freeRoadOf(v, v0); }
  // s* [m] behind a leader at lead_speed_mps.
  double desiredGap(double v, double lead_speed_mps) const { return desiredGapOf(v, lead_speed_mps); }
  // One leader's term a_max (s* / gap)^2 [m/s^2] for a desired gap s* and the gap.
  double interaction(double desired_gap_m, double gap_m) const { return interactionOf(desired_gap_m, gap_m); }
  // The gap at which it follows a leader at its own speed v in equilibrium, accel(v, gap, v) = 0 [m]; +inf
  // from v0 up.
  double equilibriumGap(double v) const {
    const double free = freeRoadRatio(std::max(v, 0.0) * inv_v0_) / p_.max_accel_mps2;
    return free > 0.0 ? desiredGap(v, v) / std::sqrt(free) : std::numeric_limits<double>::infinity();
  }
  // The acceleration behind one leader [m/s^2].
  double accel(double v, double gap_m, double lead_speed_mps) const {
    return freeRoad(v) - interaction(desiredGap(v, lead_speed_mps), gap_m);
  }

  // The same over a double or a SIMD batch of them (common/lanes.hpp), with the same bits over a double.
  template <typename V>
  V freeRoadOf(const V& v) const {
    return freeRoadRatio(pfdrive::lanes::maxV(v, V(0.0)) * inv_v0_);
  }
  template <typename V>
  V freeRoadOf(const V& v, const V& v0) const {
    return freeRoadRatio(pfdrive::lanes::maxV(v, V(0.0)) / v0);
  }
  // The same from 1 / v0.
  template <typename V>
  V freeRoadOfInverse(const V& v, const V& inv_v0) const {
    return freeRoadRatio(pfdrive::lanes::maxV(v, V(0.0)) * inv_v0);
  }
  template <typename V>
  V desiredGapOf(const V& v, const V& lead_speed_mps) const {
    return p_.min_gap_m +
           pfdrive::lanes::maxV(V(0.0), v * p_.time_headway_s + v * (v - lead_speed_mps) * inv_two_sqrt_ab_);
  }
  template <typename V>
  V interactionOf(const V& desired_gap_m, const V& gap_m) const {
    const V q = desired_gap_m / pfdrive::lanes::maxV(gap_m, V(0.1));
    return p_.max_accel_mps2 * q * q;
  }

 private:
  IdmParams p_;
  double inv_v0_;           // 1 / v0
  double inv_two_sqrt_ab_;  // 1 / (2 sqrt(a_max b))

  // a_max [1 - r^delta], r = v / v0.
  template <typename V>
  V freeRoadRatio(const V& r) const {
    using std::pow;
    return p_.max_accel_mps2 * (1.0 - (p_.accel_exponent == 4.0 ? (r * r) * (r * r) : pow(r, V(p_.accel_exponent))));
  }
};

}  // namespace pfdrive::planner
