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

constexpr double kMaxDriftRad = 0.35;  // 20 deg: a lane change at walking pace
constexpr double kStandingMps = 0.1;   // below this, a car that does not speed up stands
constexpr double kQueueGapM = 2.0;     // between cars standing in a queue (SUMO's minGap is 2.5 m)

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

// One OV dead-reckoned alone: its road frame now, and its arc length and speed at each step.
struct Track {
  road::FrenetPoint f0;
  double d_lane = 0.0;
  int lane = -1;       // the lane it keeps to (-1: off the road)
  bool stays = false;  // stands and does not pull away
  std::vector<double> s;
  std::vector<double> v;
};

// A car behind another in its lane does not drive through it (SUMO's car following brakes for it): its arc
// length stays behind the leader's, at the gap it has now if less than the standstill gap. Without this a car
// approaching a standing queue at speed was predicted through the queue and into the ego at its head.
void queueBehindLeaders(const road::Road& road, const std::vector<ObstacleState>& obstacles,
                        std::vector<Track>& tracks) {
  std::vector<int> order;
  for (int o = 0; o < static_cast<int>(tracks.size()); ++o) {
    if (tracks[o].lane >= 0) order.push_back(o);
  }
  // By lane, the front of each queue first, so that a leader's own cap reaches its followers.
  std::sort(order.begin(), order.end(), [&tracks](int a, int b) {
    if (tracks[a].lane != tracks[b].lane) return tracks[a].lane < tracks[b].lane;
    return tracks[a].f0.s > tracks[b].f0.s || (tracks[a].f0.s == tracks[b].f0.s && a < b);
  });
  for (std::size_t j = 0; j < order.size(); ++j) {
    const int follower = order[j];
    const bool first_of_lane = j == 0 || tracks[order[j - 1]].lane != tracks[follower].lane;
    int leader = -1;
    double wrap = 0.0;
    if (!first_of_lane) {
      leader = order[j - 1];
    } else if (road.closed()) {
      // On a circuit the front car's leader is the last of its lane, a lap ahead.
      std::size_t last = j;
      while (last + 1 < order.size() && tracks[order[last + 1]].lane == tracks[follower].lane) ++last;
      if (last != j) {
        leader = order[last];
        wrap = road.length();
      }
    }
    if (leader < 0) continue;
    Track& f = tracks[follower];
    const Track& l = tracks[leader];
    const double standstill_gap_m = 0.5 * (obstacles[leader].length_m + obstacles[follower].length_m) + kQueueGapM;
    const double gap_m = std::min(standstill_gap_m, l.s.front() + wrap - f.s.front());
    if (gap_m <= 0.0) continue;  // side by side: neither leads
    for (std::size_t k = 0; k < f.s.size(); ++k) {
      const double cap = l.s[k] + wrap - gap_m;
      if (f.s[k] > cap) {
        f.s[k] = cap;
        f.v[k] = std::min(f.v[k], l.v[k]);
      }
    }
  }
}

// The nearest car behind the ego in the ego's lane stays behind the ego braking at its limit (EgoLeader);
// queueBehindLeaders then keeps the cars behind it behind it.
void followEgo(const road::Road& road, const EgoLeader& ego, double dt_s, double t_offset_s,
               const std::vector<ObstacleState>& obstacles, std::vector<Track>& tracks) {
  const road::FrenetPoint fe = road.toFrenet(ego.centre);
  if (road.laneAt(fe.s, fe.d) < 0) return;
  const int lane = road.nearestLane(fe.s, fe.d);
  int follower = -1;
  double behind_m = 0.0;  // centre to centre along the road
  for (int o = 0; o < static_cast<int>(tracks.size()); ++o) {
    if (tracks[o].lane != lane || tracks[o].stays) continue;
    const double ds = road.deltaS(fe.s, tracks[o].f0.s);
    if (ds > 0.0 && (follower < 0 || ds < behind_m)) {
      follower = o;
      behind_m = ds;
    }
  }
  if (follower < 0) return;
  Track& f = tracks[follower];
  const double gap_m = std::min(0.5 * (ego.length_m + obstacles[follower].length_m) + kQueueGapM, behind_m);
  for (std::size_t k = 0; k < f.s.size(); ++k) {
    const double t = t_offset_s + static_cast<double>(k) * dt_s;
    const double cap = f.f0.s + behind_m + distanceAt(ego.speed_mps, -ego.decel_mps2, t) - gap_m;
    if (f.s[k] > cap) {
      f.s[k] = cap;
      f.v[k] = std::min(f.v[k], speedAt(ego.speed_mps, -ego.decel_mps2, t));
    }
  }
}

}  // namespace

ObstacleSets predict(const road::Road& road, const std::vector<ObstacleState>& obstacles, double dt_s, int steps,
                     const PredictionParams& params, double t_offset_s, const std::optional<EgoLeader>& ego) {
  ObstacleSets sets(steps, static_cast<int>(obstacles.size()), dt_s);
  const double tau = params.lateral_time_constant_s;
  std::vector<Track> tracks(static_cast<std::size_t>(sets.count()));
  for (int o = 0; o < sets.count(); ++o) {
    const ObstacleState& ov = obstacles[o];
    Track& tr = tracks[o];
    tr.f0 = road.toFrenet(ov.centre);
    const int nearest = road.nearestLane(tr.f0.s, tr.f0.d);
    tr.d_lane = road.laneOffset(tr.f0.s, nearest);
    // Off the road (on the main road beside an on-ramp, on a street that crosses ours), or in a junction on a
    // link of its own: no lane of ours holds it; it keeps its heading.
    tr.lane = road.laneAt(tr.f0.s, tr.f0.d) >= 0 && !ov.on_other_link ? nearest : -1;
    // A car that stands and does not pull away moves neither along nor across: it keeps its measured box. Its
    // offset from the lane centre (one waiting at the end of an on-ramp beside us) is not a lateral motion.
    tr.stays = ov.speed_mps < kStandingMps && ov.accel_mps2 <= 0.0;
    tr.s.resize(static_cast<std::size_t>(sets.steps()));
    tr.v.resize(tr.s.size());
    double s = tr.f0.s;
    double t_prev = 0.0;
    for (int k = 0; k < sets.steps(); ++k) {
      const double t = t_offset_s + k * dt_s;
      if (!tr.stays) s = advance(road, s, tr.f0.d, tr.d_lane, tau, t_prev, t - t_prev, ov.speed_mps, ov.accel_mps2);
      t_prev = t;
      tr.s[k] = s;
      tr.v[k] = tr.stays ? 0.0 : speedAt(ov.speed_mps, ov.accel_mps2, t);
    }
  }
  if (ego) followEgo(road, *ego, dt_s, t_offset_s, obstacles, tracks);
  queueBehindLeaders(road, obstacles, tracks);
  for (int o = 0; o < sets.count(); ++o) {
    const ObstacleState& ov = obstacles[o];
    const Track& tr = tracks[o];
    for (int k = 0; k < sets.steps(); ++k) {
      const double t = t_offset_s + k * dt_s;
      // Lane keeping: d(t) = d_lane + (d0 - d_lane) exp(-t / tau); tau <= 0 means "already centred".
      const double decay = tau > 0.0 ? std::exp(-t / tau) : (t <= 0.0 ? 1.0 : 0.0);
      const double d = tr.d_lane + (tr.f0.d - tr.d_lane) * decay;
      const double d_dot = tau > 0.0 ? -(tr.f0.d - tr.d_lane) * decay / tau : 0.0;
      geometry::OrientedBox& box = sets.at(k, o);
      if (t <= 0.0 || tr.stays) {
        // The measured state itself, not its projection.
        box.centre = ov.centre;
        box.heading_rad = ov.heading_rad;
      } else if (tr.lane < 0) {
        box.centre = ov.centre + distanceAt(ov.speed_mps, ov.accel_mps2, t) *
                                     geometry::Vec2(std::cos(ov.heading_rad), std::sin(ov.heading_rad));
        box.heading_rad = ov.heading_rad;
      } else {
        const road::Pose pose = road.toWorld(road.wrap(tr.s[k]), d);
        box.centre = pose.position;
        // Direction of travel: the road's heading plus the drift angle of the lateral motion, at most a lane
        // change's (a crawling car's drift does not turn its box across the road).
        const double drift = std::atan2(d_dot, std::max(tr.v[k], 0.1));
        box.heading_rad = geometry::wrapAngle(pose.heading_rad + std::clamp(drift, -kMaxDriftRad, kMaxDriftRad));
      }
      const double grow = params.growth_mps * t;
      box.half_length_m = 0.5 * ov.length_m + grow;
      box.half_width_m = 0.5 * ov.width_m + grow;
      sets.speedAt(k, o) = tr.v[k];
    }
  }
  return sets;
}

}  // namespace pfdrive::prediction
