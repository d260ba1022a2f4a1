#include "planner/pf/pf_kernel.hpp"

#include "planner/common/lane_entry.hpp"
#include "planner/common/lane_following.hpp"
#include "planner/common/safety.hpp"
#include "planner/pf/fast_noise.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace pfdrive::planner {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Where a lane ends, the car following stops kLaneEndRoomM short of the end, and brakes for it once that
// takes more than this [m/s^2].
constexpr double kLaneEndBrakeMps2 = 1.2;
// The shortest look-ahead of a particle steering out of a lane about to end [m]; below kSteerFirstBelowMps it
// rolls on only once its steering is within kSteerFirstRad of the feedback's.
constexpr double kEndLookaheadMinM = 3.0;
constexpr double kSteerFirstBelowMps = 3.0;
constexpr double kSteerFirstRad = 0.05;
// The slack of the particle's own strip in the car-following feedback [m]: an OV closer across the road than
// this to the body leads it. Smaller than the OMPL tracker's (ompl_common.cpp), which has no other way of
// keeping clear of an OV beside its path: here the particles steer round it and eq. (16), with its margin of
// SafetyMargins::obstacle_m, removes those that come too close.
constexpr double kOwnStripSlackM = 0.3;
// The cap for tight curves: curves slower than this at the curve share of the lateral limit, sampled every
// kCapStepM over the distance the call can cover plus kCapReachM, braked for at kCurveBrakeMps2.
constexpr double kTightCurveMps = 10.0;
constexpr double kTightCurveLatAccelMps2 = 2.0;  // a turn is taken at this (10-15 km/h for a right turn)
constexpr double kCapStepM = 1.0;
constexpr double kCapReachM = 60.0;
constexpr double kCurveBrakeMps2 = 1.5;
constexpr double kCapPreviewS = 1.0;  // the cap is read this far ahead of the particle (the jerk limit's lag)
}  // namespace

PfKernel::PfKernel(const PfParams& params, const model::VehicleParams& vehicle)
    : p_(params),
      vehicle_(planningVehicle(params, vehicle)),
      lateral_reserve_mps2_(lateralReserve(params, vehicle)),
      cost_(params, params.step_s, vehicle_),
      n_(std::max(1, params.particles)) {
  for (auto* a :
       {&px_, &py_, &psi_, &v_, &delta_, &cos_, &sin_, &fs_, &fd_, &fnx_, &fny_, &a_, &na_, &ndd_, &w_, &dist_}) {
    a->resize(n_);
  }
  hint_.resize(n_);
  scratch_idx_.resize(n_);
  for (auto& s : scratch_) s.resize(n_);
  lineage_.resize(n_);
  ensureCapacity(static_cast<int>(std::ceil(params.horizon_s / params.step_s)) + 1, 8);
}

void PfKernel::ensureCapacity(int steps, int m) {
  if (steps > cap_steps_) {
    cap_steps_ = steps;
    const std::size_t n = static_cast<std::size_t>(steps + 1) * n_;
    for (auto* h : {&hx_, &hy_, &hpsi_, &hv_, &hdelta_, &ha_, &hdd_}) h->resize(n);
    anc_.resize(n);
  }
  if (static_cast<int>(gbuf_.size()) < m) gbuf_.resize(m);
}

double PfKernel::requirementDistance(double speed_error, double lateral_error, const double* g, int m) const {
  const double ev = speed_error / p_.sigma_speed_mps;
  const double ed = lateral_error / p_.sigma_lateral_m;
  double sum = ev * ev + ed * ed;
  for (int o = 0; o < m; ++o) {
    const double eg = g[o] / p_.sigma_gap_m;
    sum += eg * eg;
  }
  return sum;
}

void systematicResample(const double* weights, int n, double u0, int* out_indices) {
  double u = u0;
  double cum = weights[0];
  int j = 0;
  for (int i = 0; i < n; ++i) {
    while (u > cum && j < n - 1) {
      ++j;
      cum += weights[j];
    }
    out_indices[i] = j;
    u += 1.0 / n;
  }
}

void PfKernel::resample(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uni(0.0, 1.0 / n_);
  systematicResample(w_.data(), n_, uni(rng), scratch_idx_.data());
  double* arrays[kCarried] = {px_.data(),  py_.data(),  psi_.data(), v_.data(),  delta_.data(),
                              cos_.data(), sin_.data(), fs_.data(),  fd_.data(), fnx_.data(),
                              fny_.data(), a_.data(),   na_.data(),  ndd_.data()};
  for (int a = 0; a < kCarried; ++a) {
    for (int i = 0; i < n_; ++i) scratch_[a][i] = arrays[a][scratch_idx_[i]];
    std::copy(scratch_[a].begin(), scratch_[a].end(), arrays[a]);
  }
  for (int i = 0; i < n_; ++i) lineage_[i] = hint_[scratch_idx_[i]];
  std::copy(lineage_.begin(), lineage_.end(), hint_.begin());
  std::fill(w_.begin(), w_.end(), 1.0 / n_);
}

// NOLINTNEXTLINE(readability-function-size): Algorithm 2 in one loop until it is split into its stages
PfCallResult PfKernel::run(const PfCallInput& in, const road::Road& road, const prediction::ObstacleSets& obstacles,
                           const ObstacleFrenet& of, std::mt19937_64& rng) {
  PfCallResult out;
  const int steps = std::max(0, in.steps);
  const int m = obstacles.count();
  ensureCapacity(steps, m);
  last_steps_ = 0;
  const model::VehicleGeometry& g = vehicle_.geometry;
  const model::VehicleLimits& lim = vehicle_.limits;
  const double dt = p_.step_s;
  const double c_off = g.centreOffset();
  const double slip_per_tan = c_off / g.wheelbase_m;
  const double half_l = 0.5 * g.length_m;
  const double half_w = 0.5 * g.width_m;
  // Eq. (3) in the road frame: the body's lateral extent inside the edges less the margin; a start already
  // beyond that may be left only inwards (the same tolerance as trajectoryIsSafe).
  const double road_tolerance = startTolerance(road, in.x0, g, p_.margins.road_m);
  const double lateral_reserve = lateral_reserve_mps2_;
  FastNoise noise(rng());
  // The proposal noise, AR(1) across steps, and the comfort limits on how the inputs move.
  const RideComfort& comfort = p_.comfort;
  const double rho = comfort.noise_correlation_s > 0.0 ? std::exp(-dt / comfort.noise_correlation_s) : 0.0;
  const double innovation = std::sqrt(1.0 - rho * rho);
  const double max_accel_step = comfort.max_jerk_mps3 * dt;
  const double lat_jerk_l = comfort.max_lat_jerk_mps3 * g.wheelbase_m;

  // The body centre's road frame at the start, shared by every particle.
  const double c0 = std::cos(in.x0[model::kPsi]);
  const double s0 = std::sin(in.x0[model::kPsi]);
  int hint0 = -1;
  const road::FrenetPoint f0 =
      road.toFrenet(geometry::Vec2(in.x0[model::kPX] + c_off * c0, in.x0[model::kPY] + c_off * s0), &hint0);
  // The target lane where the call starts, and where it ends ahead (a lane drop, an acceleration lane): the
  // IDM stops short of that end as behind a standing car, and eq. (3) ends the lane's strip there.
  const double d_target = road.laneOffset(f0.s, in.target_lane);
  const LateralStrip target_strip = laneStrip(road, f0.s, in.target_lane);
  // So does the end of the lane the call starts in, for as long as a particle changing lanes still reaches
  // into it.
  const double target_end_s = f0.s + road.laneRunAhead(f0.s, in.target_lane);
  const int start_lane = road.nearestLane(f0.s, f0.d);
  const double start_run = road.laneRunAhead(f0.s, start_lane);
  const double start_end_s = f0.s + start_run;
  const LateralStrip start_strip = laneStrip(road, f0.s, start_lane);
  // A change out of a lane that is about to end (an acceleration lane, a lane drop) may not wait: where a car
  // of the target lane runs alongside, half the particles (the even ones) aim in front of it instead of
  // behind. Else a car that yields to the ego (SUMO's cooperative drivers do) and the ego that yields to it
  // slow down together until the lane has ended.
  const bool forced = start_lane != in.target_lane && start_run < laneRunNeeded(in.x0[model::kVx]);
  // The band the body covers at the start: entering an OV's band beyond it is held to the lane-entry rule.
  const double cos_h0 = c0 * f0.ny - s0 * f0.nx;
  const double sin_h0 = s0 * f0.ny + c0 * f0.nx;
  const LateralStrip start_band =
      bodyBand({f0.s, f0.d, acrossRoadExtent(half_l, half_w, cos_h0, sin_h0), half_l, in.x0[model::kVx], 0.0},
               p_.margins.obstacle_m);
  // The lanes the body reaches into at the start that end ahead of the target lane (an acceleration lane it
  // is leaving), their strip and their nearest end: while a particle still reaches into them, its
  // pure-pursuit look-ahead is at most what is left of them, so that it steers out before their end even from
  // a standstill. With lookahead_min_m a car halfway out, stopped a few metres short of the end, had no
  // particle that got out.
  LateralStrip ending_strip{kInf, -kInf};
  double ending_end_s = target_end_s;
  {
    const double extent0 = acrossRoadExtent(half_l, half_w, cos_h0, sin_h0);
    const int lo = road.laneAt(f0.s, f0.d - extent0);
    const int hi = road.laneAt(f0.s, f0.d + extent0);
    for (int lane = lo >= 0 ? lo : road.firstLane(f0.s); lane <= (hi >= 0 ? hi : road.lastLane(f0.s)); ++lane) {
      const double end_s = f0.s + road.laneRunAhead(f0.s, lane);
      if (!(end_s < target_end_s)) continue;
      const LateralStrip strip = laneStrip(road, f0.s, lane);
      ending_strip = {std::min(ending_strip.lo_m, strip.lo_m), std::max(ending_strip.hi_m, strip.hi_m)};
      ending_end_s = std::min(ending_end_s, end_s);
    }
  }
  const int k_commit = static_cast<int>(std::lround(p_.lane_entry.commit_s / dt));
  for (int i = 0; i < n_; ++i) {
    px_[i] = in.x0[model::kPX];
    py_[i] = in.x0[model::kPY];
    psi_[i] = in.x0[model::kPsi];
    v_[i] = in.x0[model::kVx];
    delta_[i] = in.x0[model::kDelta];
    cos_[i] = c0;
    sin_[i] = s0;
    fs_[i] = f0.s;
    fd_[i] = f0.d;
    fnx_[i] = f0.nx;
    fny_[i] = f0.ny;
    a_[i] = in.u0[model::kAccel];
    na_[i] = noise.normal();
    ndd_[i] = noise.normal();
    w_[i] = 1.0 / n_;
    hint_[i] = hint0;
    hx_[idx(0, i)] = px_[i];
    hy_[idx(0, i)] = py_[i];
    hpsi_[idx(0, i)] = psi_[i];
    hv_[idx(0, i)] = v_[i];
    hdelta_[idx(0, i)] = delta_[i];
    anc_[idx(0, i)] = i;
  }
  out.min_ess = n_;
  const bool changing = in.mode == Mode::kChangeLeft || in.mode == Mode::kChangeRight;
  // The IDM of the longitudinal feedback: towards v_target, d_min of eq. (9) (safety_distance + headway * v)
  // as its desired gap, comfortable braking sqrt(a_max b_max).
  IdmParams idm_params;
  idm_params.max_accel_mps2 = lim.max_accel_mps2;
  idm_params.comfort_decel_mps2 = lim.max_decel_mps2;
  idm_params.desired_speed_mps = std::max(in.v_target_mps, 0.1);
  idm_params.min_gap_m = p_.safety_distance_m;
  idm_params.time_headway_s = p_.safety_headway_s;
  const Idm idm(idm_params);
  const double v_free = idm_params.desired_speed_mps;
  const double curve_lat_accel = comfort.curve_share * lim.max_lat_accel_mps2;
  // Tight curves ahead (a turn at a junction, to be taken below kTightCurveMps at curve_lat_accel): the speed
  // a particle may have at each kCapStepM ahead of the root to take them at curve_lat_accel, braking for them
  // at kCurveBrakeMps2 (a backward pass over the target lane's curvature). The look-ahead point alone missed
  // turns shorter than the look-ahead; gentler curves keep to it only.
  const double horizon_s = steps * dt;
  const double reach = (in.x0[model::kVx] + lim.max_accel_mps2 * horizon_s) * horizon_s + kCapReachM;
  const int n_cap = static_cast<int>(std::ceil(reach / kCapStepM)) + 1;
  curve_cap_.assign(static_cast<std::size_t>(n_cap), kInf);
  bool tight_ahead = false;
  for (int j = 0; j < n_cap; ++j) {
    const double kappa = std::abs(road.curvatureAtOffset(road.wrap(f0.s + j * kCapStepM), d_target));
    if (kappa * kTightCurveMps * kTightCurveMps > curve_lat_accel) {
      curve_cap_[static_cast<std::size_t>(j)] = std::sqrt(std::min(curve_lat_accel, kTightCurveLatAccelMps2) / kappa);
      tight_ahead = true;
    }
  }
  if (tight_ahead) {
    for (int j = n_cap - 2; j >= 0; --j) {
      const double behind = curve_cap_[static_cast<std::size_t>(j) + 1];
      curve_cap_[static_cast<std::size_t>(j)] = std::min(
          curve_cap_[static_cast<std::size_t>(j)], std::sqrt(behind * behind + 2.0 * kCurveBrakeMps2 * kCapStepM));
    }
  }

  for (int k = 0; k < steps; ++k) {
    const int k_now = std::min(in.k0 + k, obstacles.steps() - 1);
    const int k_next = std::min(in.k0 + k + 1, obstacles.steps() - 1);
    double min_dist = std::numeric_limits<double>::infinity();
    for (int i = 0; i < n_; ++i) {
      const double v = v_[i];
      const double fs = fs_[i];
      const double fd = fd_[i];

      double lookahead = p_.lookahead_min_m + p_.lookahead_time_s * v;
      const bool leaving_ending_lane = ending_end_s < target_end_s && ending_strip.reaches(fd, half_w);
      if (leaving_ending_lane) {
        lookahead = std::min(lookahead, std::max(kEndLookaheadMinM, road.deltaS(ending_end_s, fs) - half_l));
      }
      // Longitudinal feedback: the IDM of common/lane_following.hpp towards v_target.
      double a_fb;
      // The speed its gap allows behind a leader in the target lane: v_lead + (gap - s_e(v_lead)) / headway, at
      // least v_lead, where s_e is the gap at which the IDM below follows that leader in equilibrium. Above
      // it the speed requirement of the weights counts the excess against the particle (see below).
      double v_allowed = in.v_target_mps;
      if (in.mode == Mode::kStop) {
        a_fb = -std::min(lim.max_decel_mps2, std::max(p_.speed_gain_1_s * v, 0.5 * v));
      } else {
        // The IDM behind every OV that leads the particle in the target lane, towards v_target or the
        // curve's comfortable speed at the look-ahead point. While changing lanes an OV that leads it only
        // in its own strip counts at close range (no headway): the particle is meant to steer round it, and
        // eq. (16) removes those that cannot.
        const double kappa = std::abs(road.curvatureAtOffset(fs + lookahead, d_target));
        double a = kappa * v_free * v_free > curve_lat_accel ? idm.freeRoad(v, std::sqrt(curve_lat_accel / kappa))
                                                             : idm.freeRoad(v);
        if (tight_ahead) {
          const int j =
              std::clamp(static_cast<int>((road.deltaS(fs, f0.s) + kCapPreviewS * v) / kCapStepM), 0, n_cap - 1);
          const double v_cap = curve_cap_[static_cast<std::size_t>(j)];
          if (v_cap < v_free) a = std::min(a, idm.freeRoad(v, std::max(v_cap, 0.1)));
        }
        const LateralStrip own_strip = bodyStrip(fd, half_w, kOwnStripSlackM);
        for (int o = 0; o < m; ++o) {
          const std::size_t oi = static_cast<std::size_t>(k_now) * m + o;
          const RoadBox ov = of.box(k_now, o);
          const bool in_target = target_strip.reaches(ov.d_m, ov.half_width_m);
          const std::optional<Lead> lead = leads(road, fs, half_l, in_target ? target_strip : own_strip, ov);
          if (!lead) continue;
          if (forced && in_target && lead->gap_m < 0.0 && i % 2 == 0) continue;
          const bool close_only = changing && !in_target;
          const double s_star = close_only ? 2.0 : idm.desiredGap(v, of.speed[oi]);
          a -= idm.interaction(s_star, lead->gap_m);
          if (in_target && p_.safety_headway_s > 0.0) {
            const double v_lead = std::max(of.speed[oi], 0.0);
            const double room = std::max(lead->gap_m - idm.equilibriumGap(v_lead), 0.0);
            v_allowed = std::min(v_allowed, v_lead + room / p_.safety_headway_s);
          }
        }
        // Short of a lane's end by the room to pull out of the lane from a standstill: braking at what it takes
        // to stop there once that is more than kLaneEndBrakeMps2. Not the IDM's braking behind a standing car,
        // which begins far earlier (its desired gap) and takes most of an acceleration lane from the merge.
        // A particle still pulling out of its ending lane brakes for that lane's very end instead.
        double gap = std::isfinite(target_end_s) ? road.deltaS(target_end_s, fs) - half_l - kLaneEndRoomM : kInf;
        if (start_lane != in.target_lane && std::isfinite(start_end_s) && start_strip.reaches(fd, half_w)) {
          gap = std::min(gap, road.deltaS(start_end_s, fs) - half_l - p_.margins.road_m);
        }
        if (std::isfinite(gap)) {
          const double needed = gap > 0.1 ? v * v / (2.0 * gap) : lim.max_decel_mps2;
          if (needed > kLaneEndBrakeMps2) a = std::min(a, -needed);
        }
        a_fb = a;
      }
      // Lateral feedback: the lane steering law of common/lane_following.hpp towards the target lane's centre
      // (its curvature as feed-forward plus pure pursuit), in its form without trigonometry of s. The body
      // centre's course is the heading turned by the slip angle beta, tan(beta) = c tan(delta) / L.
      const double delta_target =
          laneSteeringTargetFromNormal(road, {fs, fd, fnx_[i], fny_[i]}, cos_[i], sin_[i],
                                       slip_per_tan * std::tan(delta_[i]), d_target, lookahead, g.wheelbase_m);
      const double dd_fb = p_.steer_gain_1_s * (delta_target - delta_[i]);
      // Pulling out of an ending lane at walking pace: the wheels turn before the car rolls on. Rolling with
      // them the wrong way took the few metres left of the lane before the car moved across.
      if (leaving_ending_lane && v < kSteerFirstBelowMps && std::abs(delta_target - delta_[i]) > kSteerFirstRad) {
        a_fb = std::min(a_fb, 0.0);
      }

      model::State x;
      x << px_[i], py_[i], psi_[i], v, delta_[i];
      na_[i] = rho * na_[i] + innovation * noise.normal();
      ndd_[i] = rho * ndd_[i] + innovation * noise.normal();
      // Mode S brakes: its noise never pushes a standing car forward (the plans' mean crept a few mm/s, into the
      // end of a lane in a long wait there).
      const double a_noisy = a_fb + p_.sigma_accel_mps2 * na_[i];
      const double a_wanted = in.mode == Mode::kStop ? std::min(a_noisy, 0.0) : a_noisy;
      const double dd_cap = lat_jerk_l / std::max(v * v, 1e-6);
      // A stop eases off the brake as the car comes to rest, at the jerk limit: a >= -sqrt(2 j v) reaches
      // a = 0 with v = 0 (the brake released at rest at full deceleration was a jolt of 2-3 m/s^3).
      const double a_stop_floor = -std::sqrt(2.0 * comfort.max_jerk_mps3 * v);
      model::Input u_raw;
      u_raw << std::max(a_[i] + std::clamp(a_wanted - a_[i], -max_accel_step, max_accel_step), a_stop_floor),
          std::clamp(dd_fb + p_.sigma_steer_rate_rad_s * ndd_[i], -dd_cap, dd_cap);
      const model::Input u = model::clampInput(x, u_raw, dt, vehicle_);
      a_[i] = u[model::kAccel];
      const model::State xn = model::step(x, u, dt, vehicle_);
      px_[i] = xn[model::kPX];
      py_[i] = xn[model::kPY];
      psi_[i] = xn[model::kPsi];
      v_[i] = xn[model::kVx];
      delta_[i] = xn[model::kDelta];
      const double c2 = std::cos(psi_[i]);
      const double s2 = std::sin(psi_[i]);
      cos_[i] = c2;
      sin_[i] = s2;
      const std::size_t h = idx(k + 1, i);
      hx_[h] = px_[i];
      hy_[h] = py_[i];
      hpsi_[h] = psi_[i];
      hv_[h] = v_[i];
      hdelta_[h] = delta_[i];
      ha_[h] = u[model::kAccel];
      hdd_[h] = u[model::kSteerRate];

      // The body centre's road frame, kept for the next step's feedback.
      const geometry::OrientedBox body{geometry::Vec2(px_[i] + c_off * c2, py_[i] + c_off * s2), psi_[i], half_l,
                                       half_w};
      const road::FrenetPoint f2 = road.toFrenet(body.centre, &hint_[i]);
      fs_[i] = f2.s;
      fd_[i] = f2.d;
      fnx_[i] = f2.nx;
      fny_[i] = f2.ny;
      if (w_[i] <= 0.0) {
        dist_[i] = kInf;
        continue;
      }
      // Eq. (16): zero weight off the road (3) or inside the obstacle set (5).
      const double cos_h = c2 * f2.ny - s2 * f2.nx;  // cos and sin of the heading relative to the road
      const double sin_h = s2 * f2.ny + c2 * f2.nx;
      const double extent = acrossRoadExtent(half_l, half_w, cos_h, sin_h);
      // ... and where the body would come to rest across the road if it steered back now at
      // lateral_accel_fraction of the lateral-acceleration limit (what the curve leaves of it, v^2 kappa, on
      // the side it needs): a particle whose lateral motion can no longer be stopped inside the edges is
      // lost as well. Without this, lane changes towards the outside of a curve survived at lateral speeds
      // of 3 m/s that no tracker (nor the brake fallback) could stop before the edge once it fell behind.
      const double v_lat = v_[i] * (sin_h + slip_per_tan * std::tan(delta_[i]) * cos_h);
      const BodyFrenet body_f{f2.s, f2.d, extent, half_l, v_[i], v_lat, half_w, cos_h, sin_h};
      // ... and a body in a lane that ends ahead must still be able to stop before the end at half the braking
      // limit.
      bool violated = !lateralMotionRecoverable(road, body_f, lateral_reserve, p_.margins.road_m, road_tolerance) ||
                      !stopsBeforeLaneEnds(road, body_f, 0.5 * lim.max_decel_mps2, p_.margins.road_m);
      const double d_min = cost_.safetyDistance(v_[i]);
      for (int o = 0; o < m && !violated; ++o) {
        const std::size_t oi = static_cast<std::size_t>(k_next) * m + o;
        const double ds = road.deltaS(of.s[oi], f2.s);
        const double dd = of.d[oi] - f2.d;
        // Along-road separation of the two boxes, for eq. (9).
        const double gs = std::abs(ds) - half_l - of.half_length[oi];
        const double gd = std::abs(dd) - half_w - of.half_width[oi];
        gbuf_[o] = safetyTermFrenet(gs, gd, d_min, p_.safety_lateral_m);
        if (std::abs(ds) < half_l + of.reach_m + p_.margins.obstacle_m + 1.0 &&
            std::abs(dd) < half_l + of.reach_m + p_.margins.obstacle_m) {
          violated = geometry::overlaps(body.inflated(p_.margins.obstacle_m), obstacles.at(k_next, o));
        }
      }
      // ... and the lane-entry rule (common/lane_entry.hpp): no move into the band of an OV ahead that could
      // brake harder than the ego can stop behind it, nor of one behind that would have no room to stop.
      violated = violated || !laneEntryClear(road, of, k_next, k_commit, body_f, start_band, lim.max_decel_mps2,
                                             p_.margins.obstacle_m, p_.lane_entry);
      if (violated) {
        w_[i] = 0.0;
        dist_[i] = kInf;
        continue;
      }
      // Eq. (15) with the proposal equal to the transition density: q_k = p(y_k | x_k) q_k-1.
      const double e_accel = p_.sigma_comfort_accel_mps2 > 0.0 ? a_[i] / p_.sigma_comfort_accel_mps2 : 0.0;
      // The speed requirement: v_target, except that speed above what the gap to a leader allows counts
      // twice, once as what is missing to v_target and once as the excess. Against v_target alone the
      // weights favoured the followers that closed up fastest, and a follower's MMSE alternated between
      // closing up and falling back, cycle after cycle. A slow leader still costs what it costs against
      // v_target, so passing it keeps its reward.
      const double speed_error =
          v_[i] <= v_allowed ? in.v_target_mps - v_[i] : (in.v_target_mps - v_allowed) + (v_[i] - v_allowed);
      dist_[i] = requirementDistance(speed_error, f2.d - d_target, gbuf_.data(), m) + e_accel * e_accel;
      min_dist = std::min(min_dist, dist_[i]);
    }
    last_steps_ = k + 1;
    // Algorithm 2, lines 8-11: terminate when every weight is zero, else normalise. The likelihoods are
    // taken relative to the best one so that exp() cannot underflow for all of them at once.
    if (min_dist == kInf) {
      out.steps_done = k;
      return out;
    }
    double sum = 0.0;
    for (int i = 0; i < n_; ++i) {
      w_[i] = dist_[i] == kInf ? 0.0 : w_[i] * std::exp(-0.5 * (dist_[i] - min_dist));
      sum += w_[i];
    }
    if (!(sum > 0.0)) {
      out.steps_done = k;
      return out;
    }
    double sum_sq = 0.0;
    for (int i = 0; i < n_; ++i) {
      w_[i] /= sum;
      sum_sq += w_[i] * w_[i];
    }
    // Lines 12-16: resample when the effective sample size drops to gamma N.
    const double ess = 1.0 / sum_sq;
    out.min_ess = std::min(out.min_ess, ess);
    if (ess <= p_.resample_threshold * n_) {
      resample(rng);
      for (int i = 0; i < n_; ++i) anc_[idx(k + 1, i)] = scratch_idx_[i];
      ++out.resamples;
    } else {
      for (int i = 0; i < n_; ++i) anc_[idx(k + 1, i)] = i;
    }
  }

  // Eq. (17): MMSE of the input sequences, each particle's traced back through its ancestors.
  out.u.assign(steps, model::Input::Zero());
  for (int j = 0; j < n_; ++j) {
    if (w_[j] <= 0.0) continue;
    int i = j;
    for (int k = steps; k >= 1; --k) {
      const int pre = anc_[idx(k, i)];
      out.u[k - 1][model::kAccel] += w_[j] * ha_[idx(k, pre)];
      out.u[k - 1][model::kSteerRate] += w_[j] * hdd_[idx(k, pre)];
      i = pre;
    }
  }
  out.x.resize(steps + 1);
  out.x[0] = in.x0;
  for (int k = 0; k < steps; ++k) {
    out.u[k] = model::clampInput(out.x[k], out.u[k], dt, vehicle_);
    out.x[k + 1] = model::step(out.x[k], out.u[k], dt, vehicle_);
  }
  out.steps_done = steps;
  out.ok = true;
  return out;
}

}  // namespace pfdrive::planner
