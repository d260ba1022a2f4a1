#include "planner/common/safety.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "planner/common/lane_following.hpp"

namespace pfdrive::planner {

geometry::OrientedBox egoBox(const model::State& x, const model::VehicleGeometry& g) {
  const double psi = x[model::kPsi];
  const geometry::Vec2 c = x.head<2>() + g.centreOffset() * geometry::Vec2(std::cos(psi), std::sin(psi));
  return {c, psi, 0.5 * g.length_m, 0.5 * g.width_m};
}

double roadViolation(const road::Road& road, const model::State& x, const model::VehicleGeometry& g, double margin_m,
                     CornerHints* hints) {
  double worst = -std::numeric_limits<double>::infinity();
  const std::array<geometry::Vec2, 4> corners = egoBox(x, g).corners();
  for (std::size_t i = 0; i < corners.size(); ++i) {
    worst = std::max(worst, road.boundary(corners[i], hints != nullptr ? &(*hints)[i] : nullptr) + margin_m);
  }
  return worst;
}

bool onRoad(const road::Road& road, const model::State& x, const model::VehicleGeometry& g, double margin_m,
            double tolerance_m, CornerHints* hints) {
  return roadViolation(road, x, g, margin_m, hints) <= std::max(0.0, tolerance_m);
}

BodyFrenet bodyFrenet(const road::Road& road, const model::State& x, const model::VehicleGeometry& g, int* hint) {
  const geometry::OrientedBox box = egoBox(x, g);
  const road::FrenetPoint f = road.toFrenet(box.centre, hint);
  const double c = std::cos(box.heading_rad);
  const double s = std::sin(box.heading_rad);
  const double cos_rel = c * f.ny - s * f.nx;
  const double sin_rel = s * f.ny + c * f.nx;
  const double v = x[model::kVx];
  // The body centre moves at the heading turned by the slip angle, tan(beta) = c tan(delta) / L.
  const double v_lat = v * (sin_rel + g.centreOffset() / g.wheelbase_m * std::tan(x[model::kDelta]) * cos_rel);
  return {f.s,
          f.d,
          acrossRoadExtent(box.half_length_m, box.half_width_m, cos_rel, sin_rel),
          box.half_length_m,
          v,
          v_lat,
          box.half_width_m,
          cos_rel,
          sin_rel};
}

namespace {
// The (s, d) of the body's four corners, in order round the box (corner j and j + 1 share a side): front left,
// front right, rear right, rear left.
struct BodyCorners {
  std::array<double, 4> s;
  std::array<double, 4> d;
};
BodyCorners bodyCorners(const BodyFrenet& body) {
  constexpr std::array<std::array<double, 2>, 4> kSigns{{{1.0, 1.0}, {1.0, -1.0}, {-1.0, -1.0}, {-1.0, 1.0}}};
  BodyCorners c{};
  for (std::size_t j = 0; j < 4; ++j) {
    const double along = kSigns[j][0] * body.half_length_m;
    const double across = kSigns[j][1] * body.half_width_m;
    c.s[j] = body.s_m + along * body.cos_rel - across * body.sin_rel;
    c.d[j] = body.d_m + along * body.sin_rel + across * body.cos_rel;
  }
  return c;
}
}  // namespace

road::Strip pavedUnderBody(const road::Road& road, const BodyFrenet& body, double lo, double hi, double margin_m) {
  const road::Strip narrowest = road.pavedOver(body.s_m - body.half_length_m, body.s_m + body.half_length_m);
  if (bandViolation(lo, hi, narrowest, margin_m) <= 0.0) return narrowest;
  const BodyCorners corners = bodyCorners(body);
  const std::array<double, 4>& cs = corners.s;
  const std::array<double, 4>& cd = corners.d;
  constexpr int kPieces = 8;
  std::array<road::Road::PavedPiece, kPieces> pieces{};
  const int n = road.pavedPieces(*std::min_element(cs.begin(), cs.end()), *std::max_element(cs.begin(), cs.end()),
                                 pieces.data(), kPieces);
  if (n <= 1) return narrowest;
  const double body_lo = *std::min_element(cd.begin(), cd.end());
  const double body_hi = *std::max_element(cd.begin(), cd.end());
  constexpr double kInf = std::numeric_limits<double>::infinity();
  road::Strip strip{-kInf, kInf};
  for (int p = 0; p < n; ++p) {
    const road::Road::PavedPiece& piece = pieces[p];
    // The part of the box over [s_from, s_to]: its corners there and where its sides cross the two ends.
    double part_lo = kInf;
    double part_hi = -kInf;
    auto take = [&](double dd) {
      part_lo = std::min(part_lo, dd);
      part_hi = std::max(part_hi, dd);
    };
    for (std::size_t j = 0; j < 4; ++j) {
      if (cs[j] >= piece.s_from && cs[j] <= piece.s_to) take(cd[j]);
      const std::size_t k = (j + 1) % 4;
      for (const double end : {piece.s_from, piece.s_to}) {
        if ((cs[j] - end) * (cs[k] - end) < 0.0) take(cd[j] + (end - cs[j]) / (cs[k] - cs[j]) * (cd[k] - cd[j]));
      }
    }
    if (part_lo > part_hi) continue;
    strip.right_m = std::max(strip.right_m, piece.paved.right_m - (part_lo - body_lo));
    strip.left_m = std::min(strip.left_m, piece.paved.left_m + (body_hi - part_hi));
  }
  return strip.right_m == -kInf ? narrowest : strip;
}

double stopBandViolation(const road::Road& road, const BodyFrenet& body, double lat_accel_mps2, double margin_m) {
  double lo = 0.0;
  double hi = 0.0;
  bodyStopBand(body.s_m, body.d_m, body.cos_rel, body.sin_rel, body.speed_mps, body.lateral_speed_mps,
               body.half_length_m, body.half_width_m, road.curvatureGrid(), lat_accel_mps2, &lo, &hi);
  return bandViolation(lo, hi, pavedUnderBody(road, body, lo, hi, margin_m), margin_m);
}

bool lateralMotionRecoverable(const road::Road& road, const BodyFrenet& body, double lat_accel_mps2, double margin_m,
                              double tolerance_m) {
  return stopBandViolation(road, body, lat_accel_mps2, margin_m) <= std::max(0.0, tolerance_m);
}

bool stopsBeforeLaneEnds(const road::Road& road, const BodyFrenet& body, double decel_mps2, double room_m) {
  if (road.uniform()) return true;
  const double v = std::max(0.0, body.speed_mps);
  const double travel = v * v / (2.0 * std::max(decel_mps2, 0.1)) + room_m;
  const BodyCorners corners = bodyCorners(body);
  for (std::size_t j = 0; j < 4; ++j) {
    const double s = corners.s[j];
    const double d = corners.d[j];
    const int lane = road.laneAt(s, d);
    if (lane < 0) continue;
    const double run = road.laneRunAhead(s, lane);
    if (run >= travel) continue;
    // ... or, braking on its heading, it leaves the lane sideways into a neighbour room_m before the end.
    const int next = body.sin_rel < 0.0 ? lane - 1 : lane + 1;
    if (body.sin_rel != 0.0 && body.cos_rel > 0.0 && road.laneExists(s, next)) {
      const double edge = 0.5 * (road.laneOffset(s, lane) + road.laneOffset(s, next));
      if (std::abs(d - edge) * body.cos_rel / std::abs(body.sin_rel) + room_m <= run) continue;
    }
    return false;
  }
  return true;
}

bool keepsRoomBeforeLaneEnd(const road::Road& road, const BodyFrenet& start, const BodyFrenet& end) {
  constexpr double kToleranceM = 0.25;  // what a standing car's plan moves with noise
  if (road.uniform()) return true;
  const double run = road.laneRunAhead(end.s_m, road.nearestLane(end.s_m, end.d_m));
  if (!std::isfinite(run)) return true;
  const double front_to_end = run - end.half_length_m;
  if (front_to_end >= kLaneEndRoomM) return true;
  const double start_to_end = road.deltaS(end.s_m + run, start.s_m) - start.half_length_m;
  return front_to_end >= start_to_end - kToleranceM;
}

double startObstacleMargin(const prediction::ObstacleSets& s, const model::State& x, const model::VehicleGeometry& g,
                           double margin_m) {
  if (obstacleFree(s, 0, x, g, margin_m) || !obstacleFree(s, 0, x, g, 0.0)) return margin_m;
  // The largest margin that x keeps (a bisection: the inflated box's test is not a distance).
  double lo = 0.0;
  double hi = margin_m;
  for (int i = 0; i < 20; ++i) {
    const double mid = 0.5 * (lo + hi);
    (obstacleFree(s, 0, x, g, mid) ? lo : hi) = mid;
  }
  return std::max(0.0, lo - kNearMarginSlackM);
}

namespace {
// Two boxes whose circumscribed circles lie apart (with room for the rounding) cannot overlap: the
// separating-axis test and its two sincos are skipped for them.
bool circlesApart(const geometry::OrientedBox& a, double radius_a, const geometry::OrientedBox& b) {
  const double reach = radius_a + std::hypot(b.half_length_m, b.half_width_m);
  return (b.centre - a.centre).squaredNorm() > reach * reach * (1.0 + 1e-9) + 1e-9;
}
}  // namespace

bool obstacleFree(const prediction::ObstacleSets& s, int k, const model::State& x, const model::VehicleGeometry& g,
                  double margin_m) {
  if (s.steps() == 0) return true;
  const int kk = std::clamp(k, 0, s.steps() - 1);
  const geometry::OrientedBox box = egoBox(x, g).inflated(margin_m);
  const geometry::Vec2 forward = box.forward();
  const double radius = std::hypot(box.half_length_m, box.half_width_m);
  for (int o = 0; o < s.count(); ++o) {
    const geometry::OrientedBox& b = s.at(kk, o);
    if (!circlesApart(box, radius, b) && geometry::overlaps(box, forward, b, b.forward())) return false;
  }
  return true;
}

bool obstacleFreeAt(const prediction::ObstacleSets& s, double t_rel_s, const model::State& x,
                    const model::VehicleGeometry& g, double margin_m) {
  if (s.steps() == 0 || s.count() == 0) return true;
  const double kf = std::clamp(t_rel_s / s.dt(), 0.0, static_cast<double>(s.steps() - 1));
  const int k0 = static_cast<int>(std::floor(kf));
  const int k1 = std::min(k0 + 1, s.steps() - 1);
  const double a = kf - k0;
  const geometry::OrientedBox box = egoBox(x, g).inflated(margin_m);
  const geometry::Vec2 forward = box.forward();
  const double radius = std::hypot(box.half_length_m, box.half_width_m);
  for (int o = 0; o < s.count(); ++o) {
    const geometry::OrientedBox& b0 = s.at(k0, o);
    const geometry::OrientedBox& b1 = s.at(k1, o);
    geometry::OrientedBox b = b0;
    b.centre = (1.0 - a) * b0.centre + a * b1.centre;
    b.half_length_m = std::max(b0.half_length_m, b1.half_length_m);
    b.half_width_m = std::max(b0.half_width_m, b1.half_width_m);
    if (circlesApart(box, radius, b)) continue;
    b.heading_rad = b0.heading_rad + a * geometry::wrapAngle(b1.heading_rad - b0.heading_rad);
    if (geometry::overlaps(box, forward, b, b.forward())) return false;
  }
  return true;
}

bool trajectoryIsSafe(const Trajectory& t, const road::Road& road, const prediction::ObstacleSets& s,
                      double obstacles_t0_s, const model::VehicleParams& p, const SafetyMargins& m) {
  for (const model::Input& u : t.u) {
    if (!u.allFinite()) return false;
  }
  const int sub = std::max(1, m.substeps);
  // A start already beyond the margin (the plant is not the model) may be planned back from, never further.
  const double tolerance = t.x.empty() ? 0.0 : startTolerance(road, t.x.front(), p.geometry, m.road_m);
  CornerHints hints = kNoCornerHints;
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    const model::State& x = t.x[i];
    if (!model::isAdmissible(x, p) || !onRoad(road, x, p.geometry, m.road_m, tolerance, &hints)) return false;
    const double ti = t.t0_s + t.dt_s * static_cast<double>(i);
    if (!obstacleFreeAt(s, ti - obstacles_t0_s, x, p.geometry, m.obstacle_m)) return false;
    if (i + 1 == t.x.size() || i >= t.u.size()) continue;
    // Points inside the step, on the model's own path.
    for (int j = 1; j < sub; ++j) {
      const double h = t.dt_s * j / sub;
      const model::State xj = model::step(x, t.u[i], h, p);
      if (!onRoad(road, xj, p.geometry, m.road_m, tolerance, &hints) ||
          !obstacleFreeAt(s, ti + h - obstacles_t0_s, xj, p.geometry, m.obstacle_m)) {
        return false;
      }
    }
  }
  return true;
}

namespace {

// Braking at `decel` while steering to the centre of `lane` by the shared lane steering law, with a
// pure-pursuit look-ahead of `lookahead_s` seconds of travel (at least 6 m).
Trajectory brakeTowards(const road::Road& road, const model::State& start, double t0_s, double dt_s, int steps,
                        const model::VehicleParams& p, int lane, double lookahead_s, double decel) {
  Trajectory t;
  t.t0_s = t0_s;
  t.dt_s = dt_s;
  t.x.push_back(start);
  const model::VehicleGeometry& g = p.geometry;
  int hint = -1;
  for (int k = 0; k < steps; ++k) {
    const model::State& x = t.x.back();
    const road::FrenetPoint f = road.toFrenet(egoBox(x, g).centre, &hint);
    const double lookahead = std::max(6.0, x[model::kVx] * lookahead_s);
    const double delta_target = laneSteeringTarget(road, f, x, lane, lookahead, g);
    model::Input u;
    u << -decel, (delta_target - x[model::kDelta]) / dt_s;
    u = model::clampInput(x, u, dt_s, p);
    t.u.push_back(u);
    t.x.push_back(model::step(x, u, dt_s, p));
  }
  return t;
}

}  // namespace

Trajectory brakeInLane(const road::Road& road, const model::State& start, double t0_s, double dt_s, int steps,
                       const model::VehicleParams& p) {
  const road::FrenetPoint f = road.toFrenet(egoBox(start, p.geometry).centre);
  const int lane = road.nearestLane(f.s, f.d);
  return brakeTowards(road, start, t0_s, dt_s, steps, p, lane, 1.0, p.limits.max_decel_mps2);
}

bool staysClearOfLaneEnds(const Trajectory& t, const road::Road& road, const model::VehicleParams& p, double room_m) {
  if (road.uniform()) return true;
  int hint = -1;
  for (const model::State& x : t.x) {
    if (!stopsBeforeLaneEnds(road, bodyFrenet(road, x, p.geometry, &hint), p.limits.max_decel_mps2, room_m))
      return false;
  }
  return true;
}

PlanResult fallbackPlan(const Trajectory& committed, const PlanningProblem& problem, const model::VehicleParams& p,
                        const SafetyMargins& m, double dt_s, int steps) {
  constexpr double kEps = 1e-6;
  PlanResult result;
  result.mode = Mode::kStop;
  Trajectory kept;
  if (!committed.empty() && committed.endTime() > problem.t0_s + dt_s) {
    kept.t0_s = problem.t0_s;
    kept.dt_s = dt_s;
    kept.x.push_back(problem.start);
    for (double t = problem.t0_s; t + kEps < committed.endTime(); t += dt_s) {
      const model::Input u = model::clampInput(kept.x.back(), committed.inputAt(t), dt_s, p);
      kept.u.push_back(u);
      kept.x.push_back(model::step(kept.x.back(), u, dt_s, p));
    }
  }
  if (!kept.empty() && trajectoryIsSafe(kept, *problem.road, *problem.obstacles, problem.t0_s, p, m) &&
      staysClearOfLaneEnds(kept, *problem.road, p, m.road_m)) {
    result.trajectory = std::move(kept);
    result.status = PlanStatus::kKeptCommitted;
    return result;
  }
  // Brake: towards the nearest lane first, then the others, with a short then a long look-ahead, at full
  // then at half deceleration; the first that is safe, else the one that leaves the road least (full
  // braking in the nearest lane when none does). The others: those that run on at least as far as the
  // nearest one first (a car braked into a lane that ends can be left waiting at its end for a gap), the
  // nearer ones first among them.
  result.status = PlanStatus::kFallbackBrake;
  const road::Road& road = *problem.road;
  const road::FrenetPoint f = road.toFrenet(egoBox(problem.start, p.geometry).centre);
  const int nearest = road.nearestLane(f.s, f.d);
  const double nearest_run = road.laneRunAhead(f.s, nearest);
  std::vector<int> lanes;
  for (int l = road.firstLane(f.s); l <= road.lastLane(f.s); ++l) {
    if (l != nearest) lanes.push_back(l);
  }
  const auto ends_sooner = [&](int l) { return road.laneRunAhead(f.s, l) < nearest_run; };
  std::stable_sort(lanes.begin(), lanes.end(), [&](int a, int b) {
    if (ends_sooner(a) != ends_sooner(b)) return ends_sooner(b);
    return std::abs(a - nearest) < std::abs(b - nearest);
  });
  lanes.insert(lanes.begin(), nearest);
  double best_violation = std::numeric_limits<double>::infinity();
  for (int lane : lanes) {
    for (double lookahead_s : {1.0, 2.0}) {
      for (double decel : {p.limits.max_decel_mps2, 0.5 * p.limits.max_decel_mps2}) {
        Trajectory t = brakeTowards(road, problem.start, problem.t0_s, dt_s, steps, p, lane, lookahead_s, decel);
        if (trajectoryIsSafe(t, road, *problem.obstacles, problem.t0_s, p, m)) {
          result.trajectory = std::move(t);
          return result;
        }
        // On the road every candidate ties at 0 and the first (full braking in the nearest lane) stays.
        double worst = 0.0;
        CornerHints hints = kNoCornerHints;
        for (const model::State& x : t.x) worst = std::max(worst, roadViolation(road, x, p.geometry, m.road_m, &hints));
        if (worst < best_violation) {
          best_violation = worst;
          result.trajectory = std::move(t);
        }
      }
    }
  }
  return result;
}

void applyFallback(PlanResult& result, const Trajectory& committed, const PlanningProblem& problem,
                   const model::VehicleParams& p, const SafetyMargins& m, double dt_s, int steps) {
  const PlanDiagnostics diag = result.diag;
  result = fallbackPlan(committed, problem, p, m, dt_s, steps);
  result.diag = diag;
}

}  // namespace pfdrive::planner
