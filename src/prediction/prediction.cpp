#include "prediction/prediction.hpp"

#include <algorithm>
#include <cmath>

namespace pfdrive::prediction {

ObstacleSets::ObstacleSets(int steps, int count, double dt_s)
    : steps_(std::max(0, steps)), count_(std::max(0, count)), dt_s_(dt_s) {
  boxes_.resize(static_cast<std::size_t>(steps_) * static_cast<std::size_t>(count_));
  speeds_.resize(boxes_.size(), 0.0);
}

namespace {

// Speed at t under constant acceleration a from v0, never below zero.
double speedAt(double v0, double a, double t) { return std::max(0.0, v0 + a * t); }

// Arc length of the reference line an OV covers in `duration` at speed v while at offset d: on a curve a
// lane left of the reference is shorter by (1 - kappa d). Integrated in sub-steps of at most 0.1 s.
double advance(const road::Road& road, double s, double d_of_t0, double d_lane, double tau, double t0, double duration,
               double v0, double a) {
  const int n = std::max(1, static_cast<int>(std::ceil(duration / 0.1)));
  const double h = duration / n;
  for (int i = 0; i < n; ++i) {
    const double t_mid = t0 + (i + 0.5) * h;
    const double d = tau > 0.0 ? d_lane + (d_of_t0 - d_lane) * std::exp(-t_mid / tau) : d_lane;
    s += speedAt(v0, a, t_mid) * h / road.offsetScale(road.wrap(s), d);
  }
  return s;
}

// Distance covered in t from speed v0 at constant acceleration a, standing once the speed reaches zero.
double distanceAt(double v0, double a, double t) {
  const double t_move = a < 0.0 ? std::min(t, v0 / -a) : t;
  return std::max(0.0, v0 * t_move + 0.5 * a * t_move * t_move);
}

}  // namespace

ObstacleSets predict(const road::Road& road, const std::vector<ObstacleState>& obstacles, double dt_s, int steps,
                     const PredictionParams& params, double t_offset_s) {
  ObstacleSets sets(steps, static_cast<int>(obstacles.size()), dt_s);
  const double tau = params.lateral_time_constant_s;
  for (int o = 0; o < sets.count(); ++o) {
    const ObstacleState& ov = obstacles[o];
    const road::FrenetPoint f0 = road.toFrenet(ov.centre);
    const double d_lane = road.laneOffset(f0.s, road.nearestLane(f0.s, f0.d));
    const double v = ov.speed_mps;
    // Off the road (on the main road beside an on-ramp, on a street that crosses ours): no lane of ours holds
    // it; it keeps its heading.
    const bool on_road = road.laneAt(f0.s, f0.d) >= 0;
    double s = f0.s;
    double t_prev = 0.0;
    for (int k = 0; k < sets.steps(); ++k) {
      const double t = t_offset_s + k * dt_s;
      s = advance(road, s, f0.d, d_lane, tau, t_prev, t - t_prev, v, ov.accel_mps2);
      t_prev = t;
      // Lane keeping: d(t) = d_lane + (d0 - d_lane) exp(-t / tau); tau <= 0 means "already centred".
      const double decay = tau > 0.0 ? std::exp(-t / tau) : (t <= 0.0 ? 1.0 : 0.0);
      const double d = d_lane + (f0.d - d_lane) * decay;
      const double d_dot = tau > 0.0 ? -(f0.d - d_lane) * decay / tau : 0.0;
      geometry::OrientedBox& box = sets.at(k, o);
      if (t <= 0.0) {
        // The measured state itself, not its projection.
        box.centre = ov.centre;
        box.heading_rad = ov.heading_rad;
      } else if (!on_road) {
        box.centre = ov.centre + distanceAt(v, ov.accel_mps2, t) *
                                     geometry::Vec2(std::cos(ov.heading_rad), std::sin(ov.heading_rad));
        box.heading_rad = ov.heading_rad;
      } else {
        const road::Pose pose = road.toWorld(road.wrap(s), d);
        box.centre = pose.position;
        // Direction of travel: the road's heading plus the drift angle of the lateral motion.
        box.heading_rad =
            geometry::wrapAngle(pose.heading_rad + std::atan2(d_dot, std::max(speedAt(v, ov.accel_mps2, t), 0.1)));
      }
      const double grow = params.growth_mps * t;
      box.half_length_m = 0.5 * ov.length_m + grow;
      box.half_width_m = 0.5 * ov.width_m + grow;
      sets.speedAt(k, o) = speedAt(v, ov.accel_mps2, t);
    }
  }
  return sets;
}

}  // namespace pfdrive::prediction
