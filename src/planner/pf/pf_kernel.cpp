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
// A standing particle turns its wheels first also where its heading is this far off the road's (sin, 3 deg).
constexpr double kSteerFirstSinRel = 0.05;
// A call whose start's band of eq. (16) comes within kNearEdgeM of the margin: its particles below
// kSteerFirstBelowMps in a turn through a junction or its apron steer back on a look-ahead of
// kSteerBackLookaheadM, and turn their wheels first. The lane steering law's look-ahead (8 m at walking pace)
// takes a body that leaves a turn at an angle, its corner at the edge of a lane that narrows past the junction,
// further out before it takes the heading in.
constexpr double kNearEdgeM = 0.3;
constexpr double kSteerBackLookaheadM = 1.5;
constexpr double kStandingMps = 0.5;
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

PfKernel::PfKernel(const PfParams& params, const model::VehicleParams& vehicle, PfArithmetic arithmetic)
    : p_(params),
      vehicle_(planningVehicle(params, vehicle)),
      lateral_reserve_mps2_(lateralReserve(params, vehicle)),
      lanes_(&lanes::laneKernels(arithmetic)),
      n_(std::max(1, params.particles)),
      lanes_n_(lanes::paddedLanes(n_)) {
  particles_.resize(n_, lanes_n_);
  scratch_.resize(n_, lanes_n_);
  for (auto* a : {&ua_,          &udd_,         &v_allowed_, &a_fb_,   &lookahead_, &kappa_ahead_, &steer_first_,
                  &innov_accel_, &innov_steer_, &body_x_,    &body_y_, &held_,      &paved_right_, &paved_left_,
                  &cos_rel_,     &sin_rel_,     &extent_,    &v_lat_,  &band_lo_,   &band_hi_}) {
    a->resize(static_cast<std::size_t>(lanes_n_));
  }
  even_.resize(static_cast<std::size_t>(lanes_n_));
  clear_.resize(static_cast<std::size_t>(lanes_n_));
  for (int i = 0; i < lanes_n_; ++i) even_[static_cast<std::size_t>(i)] = i % 2 == 0 ? 1.0 : 0.0;
  // The padding never survives: weight 0, distance infinite.
  w_.assign(static_cast<std::size_t>(lanes_n_), 0.0);
  dist_.assign(static_cast<std::size_t>(lanes_n_), kInf);
  // Resampling's indices, the padding's too (it copies the last particle), and systematicResample's slack.
  scratch_idx_.assign(static_cast<std::size_t>(lanes_n_) + 8, n_ - 1);
  ensureCapacity(static_cast<int>(std::ceil(params.horizon_s / params.step_s)) + 1, 8);
}

void PfKernel::ensureCapacity(int steps, int m) {
  if (steps > cap_steps_) {
    cap_steps_ = steps;
    const std::size_t n = static_cast<std::size_t>(steps + 1) * lanes_n_;
    for (auto* h : {&hx_, &hy_, &ha_, &hdd_}) h->resize(n);
    anc_.resize(n);
  }
  if (near_.size() < static_cast<std::size_t>(m) * lanes_n_) near_.resize(static_cast<std::size_t>(m) * lanes_n_);
  if (static_cast<int>(eq_gap_.size()) < m) eq_gap_.resize(m);
  if (ov_box_.size() < 6 * static_cast<std::size_t>(m)) ov_box_.resize(6 * static_cast<std::size_t>(m));
}

namespace {
// combine(...combine(identity, f(0)), ..., f(n - 1)) in kLaneBlock partial results of the entries i mod kLaneBlock,
// those combined pairwise: the same bits whatever the SIMD width, without a chain of n operations.
template <typename F, typename Combine>
double blockReduce(int n, double identity, F f, Combine combine) {
  std::array<double, lanes::kLaneBlock> acc;
  acc.fill(identity);
  int i = 0;
  for (; i + lanes::kLaneBlock <= n; i += lanes::kLaneBlock) {
    for (int l = 0; l < lanes::kLaneBlock; ++l) acc[l] = combine(acc[l], f(i + l));
  }
  for (int l = 0; i + l < n; ++l) acc[l] = combine(acc[l], f(i + l));
  for (int width = lanes::kLaneBlock / 2; width > 0; width /= 2) {
    for (int l = 0; l < width; ++l) acc[l] = combine(acc[l], acc[l + width]);
  }
  return acc[0];
}
template <typename F>
double blockSum(int n, F f) {
  return blockReduce(n, 0.0, f, [](double a, double b) { return a + b; });
}
}  // namespace

void systematicResample(const double* weights, int n, double u0, int* out_indices) {
  // Pointer i (u0 + i/n) goes to the first j whose cumulative weight c_j reaches it: floor((c_j - u0) n) + 1
  // pointers lie at or below c_j (every pointer left at the last j), so j's run of pointers starts where j - 1's
  // ends. Each j writes itself over the next kRun entries from its run's start, which the next j overwrites from
  // where its run starts: no branch on the weights but for the runs longer than kRun.
  constexpr int kRun = 8;
  double cum = 0.0;
  int below = 0;  // the pointers at or below c_(j-1)
  for (int j = 0; j < n; ++j) {
    cum += weights[j];
    const double x = (cum - u0) * n;
    int k = x < 0.0 ? 0 : x >= n - 1 ? n : static_cast<int>(x) + 1;
    k = j == n - 1 ? n : std::max(k, below);
    for (int r = 0; r < kRun; ++r) out_indices[below + r] = j;
    for (int r = below + kRun; r < k; ++r) out_indices[r] = j;
    below = k;
  }
}

void PfKernel::resample(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> uni(0.0, 1.0 / n_);
  systematicResample(w_.data(), n_, uni(rng), scratch_idx_.data());
  std::fill(scratch_idx_.begin() + n_, scratch_idx_.begin() + lanes_n_, n_ - 1);
  particles_.gather(scratch_idx_.data(), scratch_, *lanes_);
  std::fill(w_.begin(), w_.begin() + n_, 1.0 / n_);
}

// What a call fixes before its first step: the vehicle's dimensions and limits, the comfort limits of the
// proposal, the lanes it starts in and drives to with their ends, and the car following's laws.
struct PfKernel::CallContext {
  int steps = 0;
  double dt = 0.0;
  double c_off = 0.0;         // rear axle to body centre [m]
  double slip_per_tan = 0.0;  // tan(beta) / tan(delta)
  double half_l = 0.0;
  double half_w = 0.0;
  double road_tolerance = 0.0;
  bool near_edge = false;        // the start's band is within kNearEdgeM of the margin
  double obstacle_margin = 0.0;  // eq. (16)'s margin to the OV boxes
  // The proposal noise, AR(1) across steps, and the comfort limits on how the inputs move.
  double rho = 0.0;
  double innovation = 1.0;
  double max_accel_step = 0.0;
  double lat_jerk_l = 0.0;
  road::FrenetPoint f0;
  double c0 = 1.0;  // cos and sin of the start heading
  double s0 = 0.0;
  int hint0 = -1;
  double d_target = 0.0;
  LateralStrip target_strip;
  double target_end_s = kInf;
  int start_lane = 0;
  double start_end_s = kInf;
  LateralStrip start_strip;
  bool forced = false;
  LateralStrip start_band;
  LateralStrip ending_strip{kInf, -kInf};
  double ending_end_s = kInf;
  int k_commit = 0;
  bool changing = false;
  Idm idm{IdmParams{}};
  double v_free = 0.0;
  double curve_lat_accel = 0.0;
  bool tight_ahead = false;
  int n_cap = 0;
};

PfKernel::CallContext PfKernel::setUp(const PfCallInput& in, const road::Road& road, int steps) {
  CallContext c;
  const model::VehicleGeometry& g = vehicle_.geometry;
  const model::VehicleLimits& lim = vehicle_.limits;
  c.steps = steps;
  c.dt = p_.step_s;
  c.c_off = g.centreOffset();
  c.slip_per_tan = c.c_off / g.wheelbase_m;
  c.half_l = 0.5 * g.length_m;
  c.half_w = 0.5 * g.width_m;
  // Eq. (3) in the road frame: the body's lateral extent inside the edges less the margin; a start already
  // beyond that may be left only inwards (the same tolerance as trajectoryIsSafe).
  c.road_tolerance = startTolerance(road, in.x0, g, p_.margins.road_m);
  c.obstacle_margin = std::min(p_.margins.obstacle_m, in.obstacle_margin_m);
  c.near_edge =
      stopBandViolation(road, bodyFrenet(road, in.x0, g), lateral_reserve_mps2_, p_.margins.road_m) > -kNearEdgeM;
  const RideComfort& comfort = p_.comfort;
  c.rho = comfort.noise_correlation_s > 0.0 ? std::exp(-c.dt / comfort.noise_correlation_s) : 0.0;
  c.innovation = std::sqrt(1.0 - c.rho * c.rho);
  c.max_accel_step = comfort.max_jerk_mps3 * c.dt;
  c.lat_jerk_l = comfort.max_lat_jerk_mps3 * g.wheelbase_m;

  // The body centre's road frame at the start, shared by every particle.
  c.c0 = std::cos(in.x0[model::kPsi]);
  c.s0 = std::sin(in.x0[model::kPsi]);
  c.f0 =
      road.toFrenet(geometry::Vec2(in.x0[model::kPX] + c.c_off * c.c0, in.x0[model::kPY] + c.c_off * c.s0), &c.hint0);
  const road::FrenetPoint& f0 = c.f0;
  // The target lane where the call starts, and where it ends ahead (a lane drop, an acceleration lane): the
  // IDM stops short of that end as behind a standing car, and eq. (3) ends the lane's strip there.
  c.d_target = road.laneOffset(f0.s, in.target_lane);
  c.target_strip = laneStrip(road, f0.s, in.target_lane);
  // So does the end of the lane the call starts in, for as long as a particle changing lanes still reaches
  // into it.
  c.target_end_s = f0.s + road.laneRunAhead(f0.s, in.target_lane);
  c.start_lane = road.nearestLane(f0.s, f0.d);
  const double start_run = road.laneRunAhead(f0.s, c.start_lane);
  c.start_end_s = f0.s + start_run;
  c.start_strip = laneStrip(road, f0.s, c.start_lane);
  // A change out of a lane that is about to end (an acceleration lane, a lane drop) may not wait: where a car
  // of the target lane runs alongside, half the particles (the even ones) aim in front of it instead of
  // behind. Else a car that yields to the ego (SUMO's cooperative drivers do) and the ego that yields to it
  // slow down together until the lane has ended.
  c.forced = c.start_lane != in.target_lane && start_run < laneRunNeeded(in.x0[model::kVx]);
  // The band the body covers at the start: entering an OV's band beyond it is held to the lane-entry rule.
  const double cos_h0 = c.c0 * f0.ny - c.s0 * f0.nx;
  const double sin_h0 = c.s0 * f0.ny + c.c0 * f0.nx;
  const double extent0 = acrossRoadExtent(c.half_l, c.half_w, cos_h0, sin_h0);
  c.start_band = bodyBand({f0.s, f0.d, extent0, c.half_l, in.x0[model::kVx], 0.0}, p_.margins.obstacle_m);
  // The lanes the body reaches into at the start that end ahead of the target lane (an acceleration lane it
  // is leaving), their strip and their nearest end: while a particle still reaches into them, its
  // pure-pursuit look-ahead is at most what is left of them, so that it steers out before their end even from
  // a standstill. With lookahead_min_m a car halfway out, stopped a few metres short of the end, had no
  // particle that got out.
  c.ending_end_s = c.target_end_s;
  {
    const int lo = road.laneAt(f0.s, f0.d - extent0);
    const int hi = road.laneAt(f0.s, f0.d + extent0);
    for (int lane = lo >= 0 ? lo : road.firstLane(f0.s); lane <= (hi >= 0 ? hi : road.lastLane(f0.s)); ++lane) {
      const double end_s = f0.s + road.laneRunAhead(f0.s, lane);
      if (!(end_s < c.target_end_s)) continue;
      const LateralStrip strip = laneStrip(road, f0.s, lane);
      c.ending_strip = {std::min(c.ending_strip.lo_m, strip.lo_m), std::max(c.ending_strip.hi_m, strip.hi_m)};
      c.ending_end_s = std::min(c.ending_end_s, end_s);
    }
  }
  c.k_commit = static_cast<int>(std::lround(p_.lane_entry.commit_s / c.dt));
  c.changing = in.mode == Mode::kChangeLeft || in.mode == Mode::kChangeRight;
  // The IDM of the longitudinal feedback: towards v_target, d_min of eq. (9) (safety_distance + headway * v)
  // as its desired gap, comfortable braking sqrt(a_max b_max).
  IdmParams idm_params;
  idm_params.max_accel_mps2 = lim.max_accel_mps2;
  idm_params.comfort_decel_mps2 = lim.max_decel_mps2;
  idm_params.desired_speed_mps = std::max(in.v_target_mps, 0.1);
  idm_params.min_gap_m = p_.safety_distance_m;
  idm_params.time_headway_s = p_.safety_headway_s;
  c.idm = Idm(idm_params);
  c.v_free = idm_params.desired_speed_mps;
  c.curve_lat_accel = comfort.curve_share * lim.max_lat_accel_mps2;
  // Tight curves ahead (a turn at a junction, to be taken below kTightCurveMps at curve_lat_accel): the speed
  // a particle may have at each kCapStepM ahead of the root to take them at curve_lat_accel, braking for them
  // at kCurveBrakeMps2 (a backward pass over the target lane's curvature). The look-ahead point alone missed
  // turns shorter than the look-ahead; gentler curves keep to it only.
  const double horizon_s = steps * c.dt;
  const double reach = (in.x0[model::kVx] + lim.max_accel_mps2 * horizon_s) * horizon_s + kCapReachM;
  c.n_cap = static_cast<int>(std::ceil(reach / kCapStepM)) + 1;
  curve_cap_.assign(static_cast<std::size_t>(c.n_cap), kInf);
  for (int j = 0; j < c.n_cap; ++j) {
    const double kappa = std::abs(road.curvatureAtOffset(road.wrap(f0.s + j * kCapStepM), c.d_target));
    if (kappa * kTightCurveMps * kTightCurveMps > c.curve_lat_accel) {
      curve_cap_[static_cast<std::size_t>(j)] = std::sqrt(std::min(c.curve_lat_accel, kTightCurveLatAccelMps2) / kappa);
      c.tight_ahead = true;
    }
  }
  if (c.tight_ahead) {
    for (int j = c.n_cap - 2; j >= 0; --j) {
      const double behind = curve_cap_[static_cast<std::size_t>(j) + 1];
      curve_cap_[static_cast<std::size_t>(j)] = std::min(
          curve_cap_[static_cast<std::size_t>(j)], std::sqrt(behind * behind + 2.0 * kCurveBrakeMps2 * kCapStepM));
    }
  }
  return c;
}

void PfKernel::initialise(const PfCallInput& in, const CallContext& c) {
  Particles& P = particles_;
  const double tan_delta0 = std::tan(in.x0[model::kDelta]);
  lanes_->noise({noise_.state.data(), P[Particles::kNoiseAccel], P[Particles::kNoiseSteerRate]}, lanes_n_);
  for (int i = 0; i < lanes_n_; ++i) {
    P[Particles::kX][i] = in.x0[model::kPX];
    P[Particles::kY][i] = in.x0[model::kPY];
    P[Particles::kV][i] = in.x0[model::kVx];
    P[Particles::kDelta][i] = in.x0[model::kDelta];
    P[Particles::kTanDelta][i] = tan_delta0;
    P[Particles::kCosPsi][i] = c.c0;
    P[Particles::kSinPsi][i] = c.s0;
    P[Particles::kS][i] = c.f0.s;
    P[Particles::kD][i] = c.f0.d;
    P[Particles::kNx][i] = c.f0.nx;
    P[Particles::kNy][i] = c.f0.ny;
    P[Particles::kAccel][i] = in.u0[model::kAccel];
    P[Particles::kCell][i] = c.hint0;
    if (i >= n_) continue;
    w_[i] = 1.0 / n_;
    hx_[idx(0, i)] = in.x0[model::kPX];
    hy_[idx(0, i)] = in.x0[model::kPY];
    anc_[idx(0, i)] = i;
  }
}

void PfKernel::propose(const PfCallInput& in, const CallContext& c, int k, const road::Road& road,
                       const ObstacleFrenet& of, int m) {
  Particles& P = particles_;
  const Idm& idm = c.idm;
  const int k_now = std::min(in.k0 + k, of.steps - 1);
  // The gap at which the IDM follows each OV in equilibrium: the OV's alone, the same for every particle.
  for (int o = 0; o < m; ++o) {
    eq_gap_[o] = idm.equilibriumGap(std::max(of.speed[static_cast<std::size_t>(k_now) * m + o], 0.0));
  }
  // The look-ahead of the open road and the target lane's curvature there, for every particle at once.
  lanes::PreviewLanes preview{};
  preview.v = P[Particles::kV];
  preview.s = P[Particles::kS];
  preview.lookahead = lookahead_.data();
  preview.kappa_ahead = kappa_ahead_.data();
  preview.curvature = road.curvatureGrid();
  preview.lookahead_min = p_.lookahead_min_m;
  preview.lookahead_time = p_.lookahead_time_s;
  preview.d_target = c.d_target;
  lanes_->preview(preview, lanes_n_);
  // A particle that leaves no ending lane, steers back from no edge and is not standing keeps the open road's
  // look-ahead and rolls as it steers.
  const bool ending_ahead = c.ending_end_s < c.target_end_s;
  for (int i = 0; i < n_; ++i) {
    const double v = P[Particles::kV][i];
    if (!ending_ahead && !c.near_edge && !(v < kStandingMps)) {
      steer_first_[i] = 0.0;
      continue;
    }
    const double fs = P[Particles::kS][i];
    const double fd = P[Particles::kD][i];

    double lookahead = lookahead_[i];
    double kappa_ahead = kappa_ahead_[i];
    const bool leaving_ending_lane = ending_ahead && c.ending_strip.reaches(fd, c.half_w);
    if (leaving_ending_lane) {
      lookahead = std::min(lookahead, std::max(kEndLookaheadMinM, road.deltaS(c.ending_end_s, fs) - c.half_l));
      kappa_ahead = std::abs(road.curvatureAtOffset(fs + lookahead, c.d_target));
    }
    const bool steering_back =
        c.near_edge && v < kSteerFirstBelowMps && !leaving_ending_lane && road.junctionSlackAt(fs) > 0.0;
    if (steering_back) {
      lookahead = std::min(lookahead, kSteerBackLookaheadM);
      kappa_ahead = std::abs(road.curvatureAtOffset(fs + lookahead, c.d_target));
    }
    lookahead_[i] = lookahead;
    kappa_ahead_[i] = kappa_ahead;
    // Its heading against the road's (tangent (ny, -nx)): sin(psi - theta).
    const double sin_rel =
        P[Particles::kSinPsi][i] * P[Particles::kNy][i] + P[Particles::kCosPsi][i] * P[Particles::kNx][i];
    const bool standing_askew =
        v < kStandingMps && (road.junctionSlackAt(fs) > 0.0 || std::abs(sin_rel) > kSteerFirstSinRel);
    steer_first_[i] = leaving_ending_lane || steering_back || standing_askew ? 1.0 : 0.0;
  }
  lanes_->noise({noise_.state.data(), innov_accel_.data(), innov_steer_.data()}, lanes_n_);
  follow(in, c, k_now, road, of, m);
  proposeLanes(in, c, road);
}

void PfKernel::follow(const PfCallInput& in, const CallContext& c, int k_now, const road::Road& road,
                      const ObstacleFrenet& of, int m) {
  const Particles& P = particles_;
  const model::VehicleLimits& lim = vehicle_.limits;
  lanes::FollowLanes a{};
  a.v = P[Particles::kV];
  a.s = P[Particles::kS];
  a.d = P[Particles::kD];
  a.kappa_ahead = kappa_ahead_.data();
  a.even = even_.data();
  a.a_fb = a_fb_.data();
  a.v_allowed = v_allowed_.data();
  a.ov = of.row(k_now);
  a.eq_gap = eq_gap_.data();
  a.m = m;
  a.idm = &c.idm;
  // Mode S brakes at speed_gain v, at least v / 2 (1/s), up to the braking limit.
  a.stop_mode = in.mode == Mode::kStop;
  a.max_decel = lim.max_decel_mps2;
  a.speed_gain = p_.speed_gain_1_s;
  // Else the IDM behind every OV that leads the particle in the target lane, towards v_target or the curve's
  // comfortable speed at the look-ahead point. While changing lanes an OV that leads it only in its own strip
  // counts at close range (no headway): the particle is meant to steer round it, and eq. (16) removes those that
  // cannot. The speed its gap allows behind a leader in the target lane is v_lead + (gap - s_e(v_lead)) /
  // headway, at least v_lead, where s_e is the gap at which the IDM follows that leader in equilibrium. Above it
  // the speed requirement of the weights counts the excess against the particle (weigh()).
  a.v_target = in.v_target_mps;
  a.v_free = c.v_free;
  a.curve_lat_accel = c.curve_lat_accel;
  a.tight_ahead = c.tight_ahead;
  a.curve_cap = curve_cap_.data();
  a.n_cap = c.n_cap;
  a.s_root = c.f0.s;
  a.cap_preview_s = kCapPreviewS;
  a.cap_step = kCapStepM;
  a.half_l = c.half_l;
  a.half_w = c.half_w;
  a.own_slack = kOwnStripSlackM;
  a.target_strip = c.target_strip;
  a.forced = c.forced;
  a.changing = c.changing;
  a.headway = p_.safety_headway_s;
  // Short of a lane's end by the room to pull out of the lane from a standstill: braking at what it takes to stop
  // there once that is more than kLaneEndBrakeMps2. Not the IDM's braking behind a standing car, which begins far
  // earlier (its desired gap) and takes most of an acceleration lane from the merge. A particle still pulling out
  // of its ending lane brakes for that lane's very end instead.
  a.target_end_s = c.target_end_s;
  a.start_end_active = c.start_lane != in.target_lane && std::isfinite(c.start_end_s);
  a.start_end_s = c.start_end_s;
  a.start_strip = c.start_strip;
  a.lane_end_room = kLaneEndRoomM;
  a.road_margin = p_.margins.road_m;
  a.lane_end_brake = kLaneEndBrakeMps2;
  a.closed = road.closed();
  a.length = road.length();
  lanes_->follow(a, lanes_n_);
}

void PfKernel::proposeLanes(const PfCallInput& in, const CallContext& c, const road::Road& road) {
  Particles& P = particles_;
  const model::VehicleLimits& lim = vehicle_.limits;
  const RideComfort& comfort = p_.comfort;
  lanes::ProposeLanes a{};
  a.v = P[Particles::kV];
  a.delta = P[Particles::kDelta];
  a.tan_delta = P[Particles::kTanDelta];
  a.cos_psi = P[Particles::kCosPsi];
  a.sin_psi = P[Particles::kSinPsi];
  a.nx = P[Particles::kNx];
  a.ny = P[Particles::kNy];
  a.s = P[Particles::kS];
  a.d = P[Particles::kD];
  a.a_fb = a_fb_.data();
  a.lookahead = lookahead_.data();
  a.curvature = road.curvatureGrid();
  a.steer_first = steer_first_.data();
  a.innov_accel = innov_accel_.data();
  a.innov_steer = innov_steer_.data();
  a.noise_accel = P[Particles::kNoiseAccel];
  a.noise_steer = P[Particles::kNoiseSteerRate];
  a.accel = P[Particles::kAccel];
  a.ua = ua_.data();
  a.udd = udd_.data();
  // Lateral feedback: the lane steering law of common/lane_following.hpp towards the target lane's centre (its
  // curvature as feed-forward plus pure pursuit), in its form without trigonometry of s. The body centre's
  // course is the heading turned by the slip angle beta, tan(beta) = c tan(delta) / L.
  a.slip_per_tan = c.slip_per_tan;
  a.d_target = c.d_target;
  a.wheelbase = vehicle_.geometry.wheelbase_m;
  a.steer_gain = p_.steer_gain_1_s;
  // Pulling out of an ending lane at walking pace: the wheels turn before the car rolls on. Rolling with them
  // the wrong way took the few metres left of the lane before the car moved across.
  a.steer_first_below_mps = kSteerFirstBelowMps;
  a.steer_first_rad = kSteerFirstRad;
  a.rho = c.rho;
  a.innovation = c.innovation;
  a.sigma_accel = p_.sigma_accel_mps2;
  a.sigma_steer_rate = p_.sigma_steer_rate_rad_s;
  a.max_accel_step = c.max_accel_step;
  a.lat_jerk_l = c.lat_jerk_l;
  a.max_jerk = comfort.max_jerk_mps3;
  // Mode S brakes: its noise never pushes a standing car forward (the plans' mean crept a few mm/s, into the
  // end of a lane in a long wait there).
  a.stop_mode = in.mode == Mode::kStop;
  a.dt = c.dt;
  a.limits = lim;
  lanes_->propose(a, lanes_n_);
}

void PfKernel::propagate(const CallContext& c, int k, const road::Road& road) {
  Particles& P = particles_;
  const std::size_t h = idx(k + 1, 0);
  lanes::PropagateLanes a{};
  a.x = P[Particles::kX];
  a.y = P[Particles::kY];
  a.v = P[Particles::kV];
  a.delta = P[Particles::kDelta];
  a.tan_delta = P[Particles::kTanDelta];
  a.cos_psi = P[Particles::kCosPsi];
  a.sin_psi = P[Particles::kSinPsi];
  a.ua = ua_.data();
  a.udd = udd_.data();
  a.hx = hx_.data() + h;
  a.hy = hy_.data() + h;
  a.ha = ha_.data() + h;
  a.hdd = hdd_.data() + h;
  a.body_x = body_x_.data();
  a.body_y = body_y_.data();
  a.dt = c.dt;
  a.wheelbase = vehicle_.geometry.wheelbase_m;
  a.c_off = c.c_off;
  lanes_->propagate(a, lanes_n_);
  // The body centre's road frame, kept for the next step's feedback: solved for all at once in each particle's
  // last cell, then searched from there and solved again where that cell no longer holds it.
  double* cell = P[Particles::kCell];
  lanes::FrenetLanes f{};
  f.px = body_x_.data();
  f.py = body_y_.data();
  f.cell = cell;
  f.table = road.cellTable();
  f.held = held_.data();
  f.s = P[Particles::kS];
  f.d = P[Particles::kD];
  f.nx = P[Particles::kNx];
  f.ny = P[Particles::kNy];
  f.closed = road.closed();
  f.length = road.length();
  lanes_->frenet(f, lanes_n_);
  for (int i = 0; i < n_; ++i) {
    if (held_[i] != 0.0) continue;
    int hint = static_cast<int>(cell[i]);
    const geometry::Vec2 p(body_x_[i], body_y_[i]);
    cell[i] = road.cellOf(p, &hint);
    const road::FrenetPoint fp = road.solveInCell(p, hint);
    P[Particles::kS][i] = fp.s;
    P[Particles::kD][i] = fp.d;
    P[Particles::kNx][i] = fp.nx;
    P[Particles::kNy][i] = fp.ny;
  }
}

double PfKernel::weigh(const PfCallInput& in, const CallContext& c, int k, const road::Road& road,
                       const prediction::ObstacleSets& obstacles, const ObstacleFrenet& of, int m) {
  const Particles& P = particles_;
  const int k_next = std::min(in.k0 + k + 1, obstacles.steps() - 1);
  // Eq. (16): zero weight off the road (3) or inside the obstacle set (5). For every particle at once: its
  // heading relative to the road, its body's extent across the road, its lateral speed, and where the body
  // would come to rest across the road if it steered back now at lateral_accel_fraction of the
  // lateral-acceleration limit (what the curve leaves of it, v^2 kappa, on the side it needs): a particle whose
  // lateral motion can no longer be stopped inside the edges is lost as well. Without this, lane changes towards
  // the outside of a curve survived at lateral speeds of 3 m/s that no tracker (nor the brake fallback) could
  // stop before the edge once it fell behind.
  lanes::BodyLanes b{};
  b.v = P[Particles::kV];
  b.s = P[Particles::kS];
  b.d = P[Particles::kD];
  b.cos_psi = P[Particles::kCosPsi];
  b.sin_psi = P[Particles::kSinPsi];
  b.nx = P[Particles::kNx];
  b.ny = P[Particles::kNy];
  b.tan_delta = P[Particles::kTanDelta];
  b.cos_rel = cos_rel_.data();
  b.sin_rel = sin_rel_.data();
  b.extent = extent_.data();
  b.v_lat = v_lat_.data();
  b.band_lo = band_lo_.data();
  b.band_hi = band_hi_.data();
  b.curvature = road.curvatureGrid();
  b.half_l = c.half_l;
  b.half_w = c.half_w;
  b.slip_per_tan = c.slip_per_tan;
  b.lat_reserve = lateral_reserve_mps2_;
  lanes_->body(b, lanes_n_);
  // Eq. (10) for every particle at once (pf_lanes.hpp): the speed requirement is v_target, except that speed
  // above what the gap to a leader allows counts twice, once as what is missing to v_target and once as the
  // excess. Against v_target alone the weights favoured the followers that closed up fastest, and a
  // follower's MMSE alternated between closing up and falling back, cycle after cycle. A slow leader still
  // costs what it costs against v_target, so passing it keeps its reward. Each OV's g of eq. (9) from the
  // separations of the two boxes along and across the road; the comfort term on the acceleration.
  lanes::RequirementLanes q{};
  q.v = P[Particles::kV];
  q.s = P[Particles::kS];
  q.d = P[Particles::kD];
  q.accel = P[Particles::kAccel];
  q.v_allowed = v_allowed_.data();
  q.dist = dist_.data();
  q.near = near_.data();
  q.ov = of.row(k_next);
  q.m = m;
  q.closed = road.closed();
  q.length = road.length();
  q.half_l = c.half_l;
  q.half_w = c.half_w;
  q.v_target = in.v_target_mps;
  q.d_target = c.d_target;
  q.sigma_speed = p_.sigma_speed_mps;
  q.sigma_lateral = p_.sigma_lateral_m;
  q.sigma_gap = p_.sigma_gap_m;
  q.sigma_comfort_accel = p_.sigma_comfort_accel_mps2;
  q.safety_distance = p_.safety_distance_m;
  q.safety_headway = p_.safety_headway_s;
  q.safety_lateral = p_.safety_lateral_m;
  q.near_s = c.half_l + of.reach_m + p_.margins.obstacle_m + 1.0;
  q.near_d = c.half_l + of.reach_m + p_.margins.obstacle_m;
  lanes_->requirement(q, lanes_n_);

  clearOfObstacles(c, k_next, road, obstacles, of, m);
  return survivors(c, road);
}

void PfKernel::clearOfObstacles(const CallContext& c, int k_next, const road::Road& road,
                                const prediction::ObstacleSets& obstacles, const ObstacleFrenet& of, int m) {
  const Particles& P = particles_;
  const model::VehicleLimits& lim = vehicle_.limits;
  // Eq. (16): the body's box against the box of every OV near enough, and the lane-entry rule (common/lane_entry.hpp):
  // no move into the band of an OV ahead that could brake harder than the ego can stop behind it, nor of one behind
  // that would have no room to stop.
  for (int o = 0; o < m; ++o) {
    const geometry::OrientedBox box = obstacles.at(k_next, o);
    const geometry::Vec2 forward = box.forward();
    const double row_o[6] = {box.centre.x(), box.centre.y(),    forward.x(),
                             forward.y(),    box.half_length_m, box.half_width_m};
    for (int f = 0; f < 6; ++f) ov_box_[static_cast<std::size_t>(f) * m + o] = row_o[f];
  }
  const geometry::OrientedBox grown =
      geometry::OrientedBox{geometry::Vec2::Zero(), 0.0, c.half_l, c.half_w}.inflated(c.obstacle_margin);
  lanes::ClearLanes x{};
  x.x = P[Particles::kX];
  x.y = P[Particles::kY];
  x.cos_psi = P[Particles::kCosPsi];
  x.sin_psi = P[Particles::kSinPsi];
  x.s = P[Particles::kS];
  x.d = P[Particles::kD];
  x.extent = extent_.data();
  x.v = P[Particles::kV];
  x.near = near_.data();
  x.clear = clear_.data();
  x.ov_cx = ov_box_.data();
  x.ov_cy = ov_box_.data() + m;
  x.ov_fx = ov_box_.data() + 2 * m;
  x.ov_fy = ov_box_.data() + 3 * m;
  x.ov_half_length = ov_box_.data() + 4 * m;
  x.ov_half_width = ov_box_.data() + 5 * m;
  x.m = m;
  x.c_off = c.c_off;
  x.box_half_l = grown.half_length_m;
  x.box_half_w = grown.half_width_m;
  x.entry = laneEntryOvs(of, k_next, c.k_commit, p_.lane_entry);
  x.start_band = c.start_band;
  x.half_l = c.half_l;
  x.ego_decel = lim.max_decel_mps2;
  x.entry_margin = p_.margins.obstacle_m;
  x.rule = p_.lane_entry;
  x.closed = road.closed();
  x.length = road.length();
  lanes_->clear(x, lanes_n_);
}

double PfKernel::survivors(const CallContext& c, const road::Road& road) {
  const Particles& P = particles_;
  const model::VehicleLimits& lim = vehicle_.limits;
  // The band it covers on the road (lateralMotionRecoverable), against one paved strip or each particle's own
  // (pavedUnderBody).
  lanes::SurviveLanes v{};
  v.band_lo = band_lo_.data();
  v.band_hi = band_hi_.data();
  v.clear = clear_.data();
  v.w = w_.data();
  v.dist = dist_.data();
  v.margin = p_.margins.road_m;
  v.tolerance = c.road_tolerance;
  const auto body = [&](int i) -> BodyFrenet {
    return {P[Particles::kS][i], P[Particles::kD][i], extent_[i], c.half_l, P[Particles::kV][i], v_lat_[i], c.half_w,
            cos_rel_[i],         sin_rel_[i]};
  };
  if (!road.pavedEverywhere(&v.paved)) {
    for (int i = 0; i < n_; ++i) {
      const road::Strip paved =
          w_[i] > 0.0 ? pavedUnderBody(road, body(i), band_lo_[i], band_hi_[i], v.margin) : road::Strip{};
      paved_right_[i] = paved.right_m;
      paved_left_[i] = paved.left_m;
    }
    v.paved_right = paved_right_.data();
    v.paved_left = paved_left_.data();
  }
  lanes_->survive(v, lanes_n_);
  // A body in a lane that ends ahead must still be able to stop before the end at half the braking limit.
  const bool lane_ends = !road.uniform();
  for (int i = 0; i < n_ && lane_ends; ++i) {
    if (w_[i] > 0.0 && !stopsBeforeLaneEnds(road, body(i), 0.5 * lim.max_decel_mps2, p_.margins.road_m)) {
      w_[i] = 0.0;
      dist_[i] = kInf;
    }
  }
  // Eq. (15) with the proposal equal to the transition density: q_k = p(y_k | x_k) q_k-1. The least distance in
  // kLaneBlock running minima: the same value as one, without its chain.
  const double* dist = dist_.data();
  return blockReduce(
      n_, kInf, [dist](int i) { return dist[i]; }, [](double a, double b) { return std::min(a, b); });
}

bool PfKernel::normaliseAndResample(double min_dist, int k, PfCallResult& out, std::mt19937_64& rng) {
  // Lines 8-11: terminate when every weight is zero, else normalise. The likelihoods are taken relative to
  // the best one so that exp() cannot underflow for all of them at once.
  if (min_dist == kInf) return false;
  lanes_->reweigh({w_.data(), dist_.data(), min_dist}, lanes_n_);
  const double* w = w_.data();
  const double sum = blockSum(n_, [w](int i) { return w[i]; });
  if (!(sum > 0.0)) return false;
  const double inv_sum = 1.0 / sum;
  for (int i = 0; i < n_; ++i) w_[i] *= inv_sum;
  const double sum_sq = blockSum(n_, [w](int i) { return w[i] * w[i]; });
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
  return true;
}

void PfKernel::mmse(const PfCallInput& in, int steps, PfCallResult& out) const {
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
    out.u[k] = model::clampInput(out.x[k], out.u[k], p_.step_s, vehicle_);
    out.x[k + 1] = model::step(out.x[k], out.u[k], p_.step_s, vehicle_);
  }
}

PfCallResult PfKernel::run(const PfCallInput& in, const road::Road& road, const prediction::ObstacleSets& obstacles,
                           const ObstacleFrenet& of, std::mt19937_64& rng) {
  PfCallResult out;
  const int steps = std::max(0, in.steps);
  const int m = obstacles.count();
  ensureCapacity(steps, m);
  last_steps_ = 0;
  noise_.reseed(rng());
  const CallContext c = setUp(in, road, steps);
  initialise(in, c);
  out.min_ess = n_;
  for (int k = 0; k < steps; ++k) {
    propose(in, c, k, road, of, m);
    propagate(c, k, road);
    const double min_dist = weigh(in, c, k, road, obstacles, of, m);
    last_steps_ = k + 1;
    if (!normaliseAndResample(min_dist, k, out, rng)) {
      out.steps_done = k;
      return out;
    }
  }
  mmse(in, steps, out);
  out.steps_done = steps;
  out.ok = true;
  return out;
}

}  // namespace pfdrive::planner
