#pragma once
// Checks shared by every planner: the road constraint (3) and the obstacle set (5) for one ego state at
// one step, a whole trajectory, and the safe fallback (brake in lane).
#include <algorithm>
#include <array>
#include <cmath>

#include "common/lanes.hpp"
#include "geometry/box.hpp"
#include "model/vehicle_model.hpp"
#include "planner/planner.hpp"
#include "prediction/prediction.hpp"
#include "road/road.hpp"

namespace pfdrive::planner {

struct SafetyMargins {
  double road_m = 0.25;     // the body must stay this far inside the road edge
  double obstacle_m = 0.5;  // the body must stay this far from every predicted OV box
  int substeps = 3;         // a trajectory is also checked at this many points inside each step
};

// The worst-case braking rule for moving into the path of an OV (planner/common/lane_entry.hpp).
struct LaneEntryRule {
  bool enabled = true;
  double ov_decel_mps2 = 6.0;  // b_o: the braking assumed possible for any OV at any moment
  double reaction_s = 0.4;     // rho: from the OV's braking until the ego brakes (monitor, cycle, tracker)
  double commit_s = 1.5;       // the OV may brake this long before the entry without the ego aborting
  // Entering in front of an OV: it is assumed to react after this long and brake at least this hard.
  double follower_reaction_s = 1.0;
  double follower_decel_mps2 = 4.0;
};

// The ego's body box at state x.
geometry::OrientedBox egoBox(const model::State& x, const model::VehicleGeometry& g);

// The road's cells of the four corners of a body (road::Road::toFrenet's hints), carried from state to state
// along a trajectory; -1 for none yet.
using CornerHints = std::array<int, 4>;
inline constexpr CornerHints kNoCornerHints{-1, -1, -1, -1};

// How far the body's worst corner is beyond the road edge less the margin [m] (<= 0 on the road). `hints`
// (optional, in/out): the corners' cells of the state before.
double roadViolation(const road::Road& road, const model::State& x, const model::VehicleGeometry& g, double margin_m,
                     CornerHints* hints = nullptr);
// Eq. (3) for the whole body: every corner at least margin inside the road. `tolerance_m` admits a
// violation up to that much, so that an ego already off the road (mismatch, noise) may plan its way back
// as long as it does not go further out.
bool onRoad(const road::Road& road, const model::State& x, const model::VehicleGeometry& g, double margin_m,
            double tolerance_m = 0.0, CornerHints* hints = nullptr);
// The tolerance for a trajectory that starts at x: how far x itself is beyond the margin (0 when it is on
// the road), plus 1e-6, so that the start may be planned back from but never further out.
inline double startTolerance(const road::Road& road, const model::State& x, const model::VehicleGeometry& g,
                             double margin_m) {
  return std::max(0.0, roadViolation(road, x, g, margin_m)) + 1e-6;
}

// Half the extent across the road of a body of half length half_l and half width half_w whose heading
// makes angle (cos_rel, sin_rel) with the road.
template <typename V>
V acrossRoadExtent(double half_l, double half_w, const V& cos_rel, const V& sin_rel) {
  using pfdrive::lanes::select;
  const V zero(0.0);
  return half_w * select(cos_rel < zero, -cos_rel, cos_rel) + half_l * select(sin_rel < zero, -sin_rel, sin_rel);
}

// The ego's body in the road frame: centre arc length and offset, half extent across the road (heading
// included), half length, speed, and the body centre's speed across the road (left positive).
struct BodyFrenet {
  double s_m = 0.0;
  double d_m = 0.0;
  double half_extent_m = 0.0;
  double half_length_m = 0.0;
  double speed_mps = 0.0;
  double lateral_speed_mps = 0.0;
  double half_width_m = 0.0;
  double cos_rel = 1.0;  // cos and sin of the heading relative to the road
  double sin_rel = 0.0;
};
// The body of the car in state x.
// `hint` (optional, in/out) as for road::Road::toFrenet: along a trajectory, the cell of the state before.
BodyFrenet bodyFrenet(const road::Road& road, const model::State& x, const model::VehicleGeometry& g,
                      int* hint = nullptr);

// True when the lateral motion of `body` can still be stopped with it `margin_m` inside the road edges (up
// to `tolerance_m` beyond them, as onRoad) by steering back now at lateral acceleration lat_accel_mps2,
// less what the curve takes (v^2 kappa, on the side it needs): the body (its bodyReach on the road's curve)
// drifts v_lat |v_lat| / (2 reserve) further towards the side it moves to.
bool lateralMotionRecoverable(const road::Road& road, const BodyFrenet& body, double lat_accel_mps2, double margin_m,
                              double tolerance_m = 0.0);
// How far that band is beyond the margin on either side [m] (<= 0 inside).
double stopBandViolation(const road::Road& road, const BodyFrenet& body, double lat_accel_mps2, double margin_m);
// How far the body reaches across the road to the right and to the left of its centre (both positive): its
// corners at heading (cos_rel, sin_rel) relative to the road, with the road curving away under its ends. A
// straight body on a curve of curvature kappa stands out by kappa l^2 / 2 at an end l from its centre, on the
// outside of the curve; kappa_front and kappa_rear are the road's curvature half a half length ahead of and behind
// the centre. Without curvature either reach is acrossRoadExtent. Over a double or a SIMD batch.
template <typename V>
void bodyReach(double half_l, double half_w, const V& cos_rel, const V& sin_rel, const V& kappa_front,
               const V& kappa_rear, V* right, V* left) {
  using pfdrive::lanes::maxV;
  using pfdrive::lanes::minV;
  using pfdrive::lanes::select;
  const V zero(0.0);
  const double bow = 0.5 * half_l * half_l;
  const V front = half_l * sin_rel - bow * kappa_front;
  const V rear = -half_l * sin_rel - bow * kappa_rear;
  const V across = half_w * select(cos_rel < zero, -cos_rel, cos_rel);
  *left = across + maxV(front, rear);
  *right = across - minV(front, rear);
}
// lateralMotionRecoverable's two parts. The band across the road [*lo, *hi] the body (offset d, reaching `right`
// and `left` of it, speed, lateral speed) covers until its lateral motion stops, kappa the road's curvature at d;
// over a double or a SIMD batch (common/lanes.hpp).
template <typename V>
void lateralStopBand(const V& d, const V& right, const V& left, const V& speed, const V& v_lat, const V& kappa,
                     double lat_accel_mps2, V* lo, V* hi) {
  using pfdrive::lanes::maxV;
  using pfdrive::lanes::minV;
  using pfdrive::lanes::select;
  using std::abs;
  const V zero(0.0);
  const V v2_kappa = speed * speed * kappa;
  const V reserve = maxV(V(0.1), lat_accel_mps2 + select(v_lat < zero, -v2_kappa, v2_kappa));
  const V drift = v_lat * abs(v_lat) / (2.0 * reserve);
  *lo = d - right + minV(zero, drift);
  *hi = d + left + maxV(zero, drift);
}
// Both for a body centred at (s, d), its curvatures read from the road's grid (road/road_lanes.hpp; Index: how a
// batch gathers from it): the band that lateralMotionRecoverable and the PF kernel's eq. (16) test.
template <typename V, typename Index = road::ScalarGridIndex>
void bodyStopBand(const V& s, const V& d, const V& cos_rel, const V& sin_rel, const V& speed, const V& v_lat,
                  double half_l, double half_w, const road::CurvatureGrid& curvature, double lat_accel_mps2, V* lo,
                  V* hi) {
  V right;
  V left;
  bodyReach(half_l, half_w, cos_rel, sin_rel, road::curvatureAtOffsetOf<V, Index>(s + 0.5 * half_l, d, curvature),
            road::curvatureAtOffsetOf<V, Index>(s - 0.5 * half_l, d, curvature), &right, &left);
  lateralStopBand(d, right, left, speed, v_lat, road::curvatureAtOffsetOf<V, Index>(s, d, curvature), lat_accel_mps2,
                  lo, hi);
}
// ... how far that band is beyond the paved strip less margin_m on either side (<= 0 inside), and whether it
// stays inside (up to tolerance_m beyond it).
inline double bandViolation(double lo, double hi, const road::Strip& paved, double margin_m) {
  return std::max(paved.right_m + margin_m - lo, hi - (paved.left_m - margin_m));
}
inline bool bandOnRoad(double lo, double hi, const road::Strip& paved, double margin_m, double tolerance_m) {
  return bandViolation(lo, hi, paved, margin_m) <= std::max(0.0, tolerance_m);
}
// The paved strip that the band [lo, hi] of `body` is held to: the narrowest over its length (Road::pavedOver) where
// the band is inside that, else, where the lane layout changes under the body, each part of the body against the strip
// it is over. A car pulling out of an acceleration lane at an angle has its rear corner, the band's edge, over the lane
// that ends and its front over the road beyond the end: against the narrowest strip it could not move at all. The
// band's drift and curvature terms (what it has beyond the straight body's extent) are kept for every part;
// bandViolation with the strip returned is that part-wise test.
road::Strip pavedUnderBody(const road::Road& road, const BodyFrenet& body, double lo, double hi, double margin_m);

// True when `body` can stop at decel_mps2 with each of its corners room_m short of the end of the lane the
// corner is in, where that lane ends ahead (a lane drop, an acceleration lane). Keeps a car in an ending
// lane slow enough to wait for a gap there instead of running out of lane alongside the traffic; a car
// pulling out at an angle is held by the corners still in the lane (its rear), not by its whole width, and a
// corner that its heading takes out of the lane into a neighbouring one room_m before the end (straight on,
// as it brakes) is out in time: a car almost out of the lane, its rear corner a few cm in it, was held as if
// it had to stop in the lane. Always true on a road of one lane count.
bool stopsBeforeLaneEnds(const road::Road& road, const BodyFrenet& body, double decel_mps2, double room_m);

// Where a lane ends, the room a car needs to pull out of it from a standstill (a lane's width sideways at
// the steering limit, front bumper to the lane's end) [m].
inline constexpr double kLaneEndRoomM = 15.0;
// True unless `end`, the body where a branch ends, is (by its centre) in a lane that ends ahead with less
// than kLaneEndRoomM before the end, and nearer to it than `start`, the body where the branch began. A
// change out of an ending lane that does not get out keeps the room to try again: without this the ego
// crept towards the end with every change it began and gave up, until no change was left possible.
bool keepsRoomBeforeLaneEnd(const road::Road& road, const BodyFrenet& start, const BodyFrenet& end);

// The margin to the OVs for plans that start at x (obstacle sets at step 0): margin_m, or, where x itself is
// nearer than that to an OV (but not in contact), the largest margin x keeps less kNearMarginSlackM, so that
// the plans may stay as near to it as the ego is, or move away, but come no nearer.
inline constexpr double kNearMarginSlackM = 0.02;
double startObstacleMargin(const prediction::ObstacleSets& s, const model::State& x, const model::VehicleGeometry& g,
                           double margin_m);
// Eq. (5) at step k: the body (grown by margin) overlaps no OV box of S_k. Steps past the prediction use
// its last step.
bool obstacleFree(const prediction::ObstacleSets& s, int k, const model::State& x, const model::VehicleGeometry& g,
                  double margin_m);

// The same at any time t_rel after the first obstacle step, with the OV boxes interpolated in time.
bool obstacleFreeAt(const prediction::ObstacleSets& s, double t_rel_s, const model::State& x,
                    const model::VehicleGeometry& g, double margin_m);

// True when every state of the trajectory is admissible, on the road and obstacle-free at its own time,
// and so is every interpolated point between them (SafetyMargins::substeps per step). The obstacle sets
// start at `obstacles_t0_s`.
bool trajectoryIsSafe(const Trajectory& t, const road::Road& road, const prediction::ObstacleSets& s,
                      double obstacles_t0_s, const model::VehicleParams& p, const SafetyMargins& m);

// Brake in lane at full deceleration, steering to the centre of the nearest lane; `steps` steps of dt.
Trajectory brakeInLane(const road::Road& road, const model::State& start, double t0_s, double dt_s, int steps,
                       const model::VehicleParams& p);

// True when at every state of t the body can still stop room_m short of the end of each lane it is in at the full
// braking limit (stopsBeforeLaneEnds), or leave it sideways in time.
bool staysClearOfLaneEnds(const Trajectory& t, const road::Road& road, const model::VehicleParams& p, double room_m);

// The shared fallback of every planner that found nothing safe this cycle: the previous plan's inputs
// re-simulated from the new start when that is still safe (kKeptCommitted), else brake in lane for
// `steps` steps of dt (kFallbackBrake). Mode kStop; the cost is left to the caller. Safe for a kept plan is
// trajectoryIsSafe and staysClearOfLaneEnds: its inputs replayed from another start can take it straight on
// towards the end of the lane it was pulling out of, faster than it can stop there once the plan runs out.
PlanResult fallbackPlan(const Trajectory& committed, const PlanningProblem& problem, const model::VehicleParams& p,
                        const SafetyMargins& m, double dt_s, int steps);
// The same in place of `result` (a planner's or the plan follower's that found nothing usable): trajectory, mode,
// status and particles become fallbackPlan's, the diagnostics (what the cycle spent) stay result's.
void applyFallback(PlanResult& result, const Trajectory& committed, const PlanningProblem& problem,
                   const model::VehicleParams& p, const SafetyMargins& m, double dt_s, int steps);

}  // namespace pfdrive::planner
