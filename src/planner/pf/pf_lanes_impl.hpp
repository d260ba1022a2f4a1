#pragma once
// The stages of pf_lanes.hpp over V: double (with <cmath>) or an xsimd batch. Included by one translation unit
// per build, each of which instantiates them in an unnamed namespace: the AVX2 build's code cannot stand in
// for another's at link time.
//
// Every stage is flattened: the functions it calls are inlined into its loop, so that a batch's values stay in
// registers across them (a call spills every vector register: 10 % of a call's time).
//
// Each stage is the scalar code it replaces, operation for operation (PfKernel::propose, model::arcStepTurning,
// model::clampInput, model::steerLimit): over doubles it gives the same bits.
#include <immintrin.h>

#include <cmath>
#include <limits>
#include <type_traits>
#include <utility>

#include <xsimd/xsimd.hpp>

#include "common/lanes.hpp"
#include "planner/common/cost.hpp"
#include "planner/common/lane_following.hpp"
#include "planner/common/safety.hpp"
#include "planner/pf/fast_noise.hpp"
#include "planner/pf/pf_lanes.hpp"
#include "road/road_lanes.hpp"

namespace pfdrive::lanes {
template <typename A>
struct Io<xsimd::batch<double, A>> {
  using B = xsimd::batch<double, A>;
  static constexpr int width = static_cast<int>(B::size);
  static B load(const double* p) { return B::load_unaligned(p); }
  static void store(double* p, const B& v) { v.store_unaligned(p); }
};
// std::min(a, b) is b < a ? b : a, and minpd(x, y) is x < y ? x : y: minpd(b, a), the same choice on ties, signed
// zeros and NaN; std::max(a, b) is maxpd(b, a). One instruction instead of a compare and a blend.
template <typename A>
struct MinMaxOf<xsimd::batch<double, A>> {
  using B = xsimd::batch<double, A>;
  static B min(const B& a, const B& b) { return xsimd::min(b, a); }
  static B max(const B& a, const B& b) { return xsimd::max(b, a); }
};
// The curvature grid's index for a batch (road/road_lanes.hpp: ScalarGridIndex for a double).
template <typename V>
struct GridIndex : road::ScalarGridIndex {};
template <typename A>
struct GridIndex<xsimd::batch<double, A>> {
  using B = xsimd::batch<double, A>;
  using I = xsimd::batch<xsimd::as_integer_t<double>, A>;
  static std::pair<B, I> split(const B& x, int last) {
    const I j = xsimd::clip(xsimd::to_int(x), I(0), I(last));
    return {xsimd::to_float(j), j};
  }
  // The gather instructions where the build has them: xsimd 8's batch::gather falls back to one load per lane
  // for every architecture.
  static B gather(const double* base, const I& j) {
    if constexpr (std::is_base_of_v<xsimd::avx512f, A>) {
      return _mm512_i64gather_pd(j, base, sizeof(double));
    } else if constexpr (std::is_base_of_v<xsimd::avx2, A>) {
      return _mm256_i64gather_pd(base, j, sizeof(double));
    } else {
      return B::gather(base, j);
    }
  }
  // Where the lanes' indices lie within 8 of the least (particles near each other on the road) and the 8 entries
  // from there are inside the array of `count`, AVX-512 loads them and permutes them into the lanes: the same
  // values as the gather, which costs Zen's AVX-512 several times as much. The plan for a set of indices, shared
  // by the arrays read at them:
  struct Near {
    bool ok = false;
    long long from = 0;
    I span;
  };
  static Near near(const I& j, int count) {
    Near p;
    if constexpr (std::is_base_of_v<xsimd::avx512f, A>) {
      const __m512i first = _mm512_set1_epi64(_mm512_reduce_min_epi64(j));
      p.span = _mm512_sub_epi64(j, first);
      p.from = _mm512_cvtsi512_si32(first);
      p.ok = _mm512_cmplt_epu64_mask(p.span, _mm512_set1_epi64(8)) == 0xff && p.from + 8 <= count;
    }
    return p;
  }
  // base[j], by the plan.
  static B gatherAt(const double* base, const I& j, const Near& p) {
    if constexpr (std::is_base_of_v<xsimd::avx512f, A>) {
      if (p.ok) return _mm512_permutexvar_pd(p.span, _mm512_loadu_pd(base + p.from));
    }
    return gather(base, j);
  }
  // base[j] and base[j + 1], for j <= last of an array of last + 2.
  static std::pair<B, B> gatherPair(const double* base, const I& j, int last) {
    const Near p = near(j, last + 1);
    return {gatherAt(base, j, p), gatherAt(base + 1, j, p)};
  }
};

}  // namespace pfdrive::lanes

namespace pfdrive::planner::lanes {
namespace {

template <typename V>
V curvatureAtOffset(const V& s, const V& d, const road::CurvatureGrid& g) {
  return road::curvatureAtOffsetOf<V, pfdrive::lanes::GridIndex<V>>(s, d, g);
}

// The unsigned 64-bit lanes that go with V, and their loads and stores.
template <typename V>
struct UintLanes {
  using U = std::uint64_t;
  static U load(const std::uint64_t* p) { return *p; }
  static void store(std::uint64_t* p, U u) { *p = u; }
  static double asV(U bits) { return asDouble(bits); }
};
template <typename A>
struct UintLanes<xsimd::batch<double, A>> {
  using U = xsimd::batch<std::uint64_t, A>;
  static U load(const std::uint64_t* p) { return U::load_unaligned(p); }
  static void store(std::uint64_t* p, const U& u) { u.store_unaligned(p); }
  static xsimd::batch<double, A> asV(const U& bits) { return xsimd::bitwise_cast<xsimd::batch<double, A>>(bits); }
};

template <typename V>
[[gnu::flatten]] void noiseLanes(const NoiseLanes& a, int lanes) {
  using Io = pfdrive::lanes::Io<V>;
  using Uint = UintLanes<V>;
  using U = typename Uint::U;
  constexpr int kStreams = NoiseStreams::kStreams;
  static_assert(kStreams % Io::width == 0 && kStreams == kLaneBlock);
  // The streams of one batch at a time, kept in registers over the particles that draw from them.
  for (int first = 0; first < kStreams; first += Io::width) {
    std::uint64_t* st = a.state + first;
    U s[4] = {Uint::load(st), Uint::load(st + kStreams), Uint::load(st + 2 * kStreams), Uint::load(st + 3 * kStreams)};
    for (int i = first; i < lanes; i += kStreams) {
      const U r1 = xoshiroNext(s);
      const U r2 = xoshiroNext(s);
      Io::store(a.first + i, irwinHallNormal(Uint::asV(irwinHallBits(r1))));
      Io::store(a.second + i, irwinHallNormal(Uint::asV(irwinHallBits(r2))));
    }
    for (int w = 0; w < 4; ++w) Uint::store(st + w * kStreams, s[w]);
  }
}

template <typename V>
[[gnu::flatten]] void previewLanes(const PreviewLanes& a, int lanes) {
  using std::abs;
  using Io = pfdrive::lanes::Io<V>;
  for (int i = 0; i < lanes; i += Io::width) {
    const V lookahead = a.lookahead_min + a.lookahead_time * Io::load(a.v + i);
    Io::store(a.lookahead + i, lookahead);
    Io::store(a.kappa_ahead + i, abs(curvatureAtOffset(Io::load(a.s + i) + lookahead, V(a.d_target), a.curvature)));
  }
}

template <typename V>
[[gnu::flatten]] void followLanes(const FollowLanes& a, int lanes) {
  using pfdrive::lanes::any;
  using pfdrive::lanes::maxV;
  using pfdrive::lanes::minV;
  using pfdrive::lanes::negV;
  using pfdrive::lanes::select;
  using std::sqrt;
  using Io = pfdrive::lanes::Io<V>;
  using Index = pfdrive::lanes::GridIndex<V>;
  using M = decltype(V(0.0) < V(0.0));
  const V zero(0.0);
  const V inf(std::numeric_limits<double>::infinity());
  const Idm& idm = *a.idm;
  for (int i = 0; i < lanes; i += Io::width) {
    const V v = Io::load(a.v + i);
    const V fs = Io::load(a.s + i);
    const V fd = Io::load(a.d + i);
    V v_allowed(a.v_target);
    V acc;
    if (a.stop_mode) {
      acc = negV(minV(V(a.max_decel), maxV(a.speed_gain * v, 0.5 * v)));
    } else {
      const V kappa = Io::load(a.kappa_ahead + i);
      acc = select(kappa * a.v_free * a.v_free > V(a.curve_lat_accel),
                   idm.freeRoadOfInverse<V>(v, sqrt(kappa * (1.0 / a.curve_lat_accel))), idm.freeRoadOf<V>(v));
      if (a.tight_ahead) {
        const V x = (road::deltaSOf(fs, V(a.s_root), a.closed, a.length) + a.cap_preview_s * v) * (1.0 / a.cap_step);
        const auto j = Index::split(x, a.n_cap - 1).second;
        const V v_cap = Index::gatherAt(a.curve_cap, j, Index::near(j, a.n_cap));
        acc = select(v_cap < V(a.v_free), minV(acc, idm.freeRoadOf<V>(v, maxV(v_cap, V(0.1)))), acc);
      }
      const V own_lo = fd - a.half_w - a.own_slack;
      const V own_hi = fd + a.half_w + a.own_slack;
      const M even = Io::load(a.even + i) != zero;
      for (int o = 0; o < a.m; ++o) {
        // planner::leads: the OV reaches into the target lane's strip, else the particle's own, and is ahead.
        const bool in_target = a.target_strip.reaches(a.ov.d[o], a.ov.half_width[o]);
        const M reach =
            in_target ? M(true)
                      : (V(a.ov.d[o] + a.ov.half_width[o]) >= own_lo) & (V(a.ov.d[o] - a.ov.half_width[o]) <= own_hi);
        const V ahead = road::deltaSOf(V(a.ov.s[o]), fs, a.closed, a.length);
        const V gap = ahead - a.half_l - a.ov.half_length[o];
        M lead = reach & (ahead > zero);
        if (a.forced && in_target) lead = lead & !((gap < zero) & even);
        if (!any(lead)) continue;
        const V s_star = a.changing && !in_target ? V(2.0) : idm.desiredGapOf<V>(v, V(a.ov.speed[o]));
        acc = select(lead, acc - idm.interactionOf<V>(s_star, gap), acc);
        if (in_target && a.headway > 0.0) {
          const double v_lead = std::max(a.ov.speed[o], 0.0);
          const V room = maxV(gap - a.eq_gap[o], zero);
          v_allowed = select(lead, minV(v_allowed, v_lead + room * (1.0 / a.headway)), v_allowed);
        }
      }
      // Short of the lane's end: braking at what it takes to stop there once that is more than lane_end_brake.
      V gap = std::isfinite(a.target_end_s)
                  ? road::deltaSOf(V(a.target_end_s), fs, a.closed, a.length) - a.half_l - a.lane_end_room
                  : inf;
      if (a.start_end_active) {
        const M in_start = (fd + a.half_w >= V(a.start_strip.lo_m)) & (fd - a.half_w <= V(a.start_strip.hi_m));
        gap =
            select(in_start,
                   minV(gap, road::deltaSOf(V(a.start_end_s), fs, a.closed, a.length) - a.half_l - a.road_margin), gap);
      }
      const V needed = select(gap > V(0.1), v * v / (2.0 * gap), V(a.max_decel));
      acc = select(((gap - gap) == zero) & (needed > V(a.lane_end_brake)), minV(acc, negV(needed)), acc);
    }
    Io::store(a.a_fb + i, acc);
    Io::store(a.v_allowed + i, v_allowed);
  }
}

template <typename V>
[[gnu::flatten]] void bodyLanes(const BodyLanes& a, int lanes) {
  using Io = pfdrive::lanes::Io<V>;
  for (int i = 0; i < lanes; i += Io::width) {
    const V c2 = Io::load(a.cos_psi + i);
    const V s2 = Io::load(a.sin_psi + i);
    const V nx = Io::load(a.nx + i);
    const V ny = Io::load(a.ny + i);
    const V v = Io::load(a.v + i);
    const V d = Io::load(a.d + i);
    // cos and sin of the heading relative to the road, and planner::acrossRoadExtent.
    const V cos_h = c2 * ny - s2 * nx;
    const V sin_h = s2 * ny + c2 * nx;
    const V extent = acrossRoadExtent(a.half_l, a.half_w, cos_h, sin_h);
    const V v_lat = v * (sin_h + a.slip_per_tan * Io::load(a.tan_delta + i) * cos_h);
    V lo;
    V hi;
    bodyStopBand<V, pfdrive::lanes::GridIndex<V>>(Io::load(a.s + i), d, cos_h, sin_h, v, v_lat, a.half_l, a.half_w,
                                                  a.curvature, a.lat_reserve, &lo, &hi);
    Io::store(a.cos_rel + i, cos_h);
    Io::store(a.sin_rel + i, sin_h);
    Io::store(a.extent + i, extent);
    Io::store(a.v_lat + i, v_lat);
    Io::store(a.band_lo + i, lo);
    Io::store(a.band_hi + i, hi);
  }
}

template <typename V>
[[gnu::flatten]] void proposeLanes(const ProposeLanes& a, int lanes) {
  using pfdrive::lanes::clampV;
  using pfdrive::lanes::maxV;
  using pfdrive::lanes::minV;
  using pfdrive::lanes::select;
  using std::abs;
  using std::sqrt;
  using Io = pfdrive::lanes::Io<V>;
  const V zero(0.0);
  for (int i = 0; i < lanes; i += Io::width) {
    const V v = Io::load(a.v + i);
    const V delta = Io::load(a.delta + i);
    // Lateral feedback: the lane steering law towards the target lane's centre (lane_following.hpp).
    const V delta_target = laneSteeringTargetFromNormal<V>(
        Io::load(a.d + i), Io::load(a.nx + i), Io::load(a.ny + i), Io::load(a.cos_psi + i), Io::load(a.sin_psi + i),
        a.slip_per_tan * Io::load(a.tan_delta + i), a.d_target, Io::load(a.lookahead + i),
        curvatureAtOffset(Io::load(a.s + i), V(a.d_target), a.curvature), a.wheelbase);
    const V dd_fb = a.steer_gain * (delta_target - delta);
    // Pulling out of an ending lane at walking pace: the wheels turn before the car rolls on.
    V a_fb = Io::load(a.a_fb + i);
    const auto hold = (Io::load(a.steer_first + i) != zero) && (v < V(a.steer_first_below_mps)) &&
                      (abs(delta_target - delta) > V(a.steer_first_rad));
    a_fb = select(hold, minV(a_fb, zero), a_fb);

    const V na = a.rho * Io::load(a.noise_accel + i) + a.innovation * Io::load(a.innov_accel + i);
    const V ndd = a.rho * Io::load(a.noise_steer + i) + a.innovation * Io::load(a.innov_steer + i);
    Io::store(a.noise_accel + i, na);
    Io::store(a.noise_steer + i, ndd);
    // Mode S brakes: its noise never pushes a standing car forward.
    const V a_noisy = a_fb + a.sigma_accel * na;
    const V a_wanted = a.stop_mode ? minV(a_noisy, zero) : a_noisy;
    const V dd_cap = a.lat_jerk_l / maxV(v * v, V(1e-6));
    // A stop eases off the brake as the car comes to rest, at the jerk limit.
    const V a_stop_floor = pfdrive::lanes::negV(sqrt(2.0 * a.max_jerk * v));
    const V a_prev = Io::load(a.accel + i);
    V u_a = maxV(a_prev + clampV(a_wanted - a_prev, V(-a.max_accel_step), V(a.max_accel_step)), a_stop_floor);
    V u_dd = clampV(dd_fb + a.sigma_steer_rate * ndd, -dd_cap, dd_cap);
    // model::clampInput: the box (2), 0 <= v <= max_speed and |delta| <= steerLimit at the end of the step.
    model::clampInputOf(v, delta, &u_a, &u_dd, a.dt, a.limits, a.wheelbase);
    Io::store(a.accel + i, u_a);
    Io::store(a.ua + i, u_a);
    Io::store(a.udd + i, u_dd);
  }
}

template <typename V>
[[gnu::flatten]] void propagateLanes(const PropagateLanes& a, int lanes) {
  using Io = pfdrive::lanes::Io<V>;
  for (int i = 0; i < lanes; i += Io::width) {
    const V ua = Io::load(a.ua + i);
    const V udd = Io::load(a.udd + i);
    V x2 = Io::load(a.x + i);
    V y2 = Io::load(a.y + i);
    V c2 = Io::load(a.cos_psi + i);
    V s2 = Io::load(a.sin_psi + i);
    V v2 = Io::load(a.v + i);
    V delta2 = Io::load(a.delta + i);
    model::arcStepTurning<V>(x2, y2, c2, s2, v2, delta2, ua, udd, a.dt, a.wheelbase);
    Io::store(a.x + i, x2);
    Io::store(a.y + i, y2);
    Io::store(a.v + i, v2);
    Io::store(a.delta + i, delta2);
    Io::store(a.tan_delta + i, pfdrive::lanes::tanOf(delta2));
    Io::store(a.cos_psi + i, c2);
    Io::store(a.sin_psi + i, s2);
    Io::store(a.hx + i, x2);
    Io::store(a.hy + i, y2);
    Io::store(a.ha + i, ua);
    Io::store(a.hdd + i, udd);
    Io::store(a.body_x + i, x2 + a.c_off * c2);
    Io::store(a.body_y + i, y2 + a.c_off * s2);
  }
}

// The fields of cells[i], ... of the road's table: broadcast where every lane has the same cell (particles from one
// ancestor mostly do), else gathered.
template <typename V>
road::CellOf<V> loadCell(const road::CellTable& t, const V& cell, double first) {
  using Index = pfdrive::lanes::GridIndex<V>;
  using T = road::CellTable;
  using pfdrive::lanes::all;
  const auto fields = [](const auto& at) -> road::CellOf<V> {
    return {{at(T::kAx), at(T::kAy), at(T::kEx), at(T::kEy), at(T::kNax), at(T::kNay), at(T::kDnx), at(T::kDny),
             at(T::kS0), at(T::kLen)},
            at(T::kBx),
            at(T::kBy),
            at(T::kNbx),
            at(T::kNby),
            at(T::kDirx),
            at(T::kDiry)};
  };
  if (all(cell == V(first))) {
    const int j = road::ScalarGridIndex::split(first, t.count - 1).second;
    return fields([&](T::Field f) { return V(t[f][j]); });
  }
  const auto j = Index::split(cell, t.count - 1).second;
  const auto plan = Index::near(j, t.count);
  return fields([&](T::Field f) { return Index::gatherAt(t[f], j, plan); });
}

template <typename V>
[[gnu::flatten]] void frenetLanes(const FrenetLanes& a, int lanes) {
  using pfdrive::lanes::all;
  using pfdrive::lanes::any;
  using pfdrive::lanes::select;
  using Io = pfdrive::lanes::Io<V>;
  const int last = a.table.count - 1;
  for (int i = 0; i < lanes; i += Io::width) {
    const V px = Io::load(a.px + i);
    const V py = Io::load(a.py + i);
    V cell = Io::load(a.cell + i);
    const road::CellOf<V> g = loadCell<V>(a.table, cell, a.cell[i]);
    road::FrenetOf<V> f = road::solveInCellFrame<V>(px, py, g.frame, a.closed, a.length);
    const road::CellTestOf<V> test = road::cellTest<V>(px, py, g);
    auto held = test.holds();
    // Road::walkToCell's first step from the hint: ahead of its cell and not behind it, on to the next one.
    const V next = select(cell == V(last), V(a.closed ? 0.0 : last), cell + 1.0);
    const auto moved = (!held) & test.ahead & (!test.behind) & (cell != next);
    if (any(moved)) {
      const road::CellOf<V> g_next = loadCell<V>(a.table, next, a.cell[i] + 1.0);
      const auto use = moved & road::cellTest<V>(px, py, g_next).holds();
      if (any(use)) {
        const road::FrenetOf<V> f_next = road::solveInCellFrame<V>(px, py, g_next.frame, a.closed, a.length);
        f = {select(use, f_next.s, f.s), select(use, f_next.d, f.d), select(use, f_next.nx, f.nx),
             select(use, f_next.ny, f.ny)};
        cell = select(use, next, cell);
        held = held | use;
      }
    }
    Io::store(a.cell + i, cell);
    Io::store(a.held + i, select(held, V(1.0), V(0.0)));
    Io::store(a.s + i, f.s);
    Io::store(a.d + i, f.d);
    Io::store(a.nx + i, f.nx);
    Io::store(a.ny + i, f.ny);
  }
}

template <typename V>
[[gnu::flatten]] void requirementLanes(const RequirementLanes& a, int lanes) {
  using pfdrive::lanes::select;
  using pfdrive::lanes::squaredOver;
  using std::abs;
  using Io = pfdrive::lanes::Io<V>;
  const V zero(0.0);
  for (int i = 0; i < lanes; i += Io::width) {
    const V v = Io::load(a.v + i);
    const V fs = Io::load(a.s + i);
    const V fd = Io::load(a.d + i);
    const V v_allowed = Io::load(a.v_allowed + i);
    // The speed requirement: v_target, and the excess above what the gap to a leader allows counted twice.
    const V speed_error = select(v <= v_allowed, a.v_target - v, (a.v_target - v_allowed) + (v - v_allowed));
    // The Mahalanobis distance of eq. (10) with a diagonal covariance, each OV's term added as it is computed.
    V sum = squaredOver(speed_error, a.sigma_speed) + squaredOver(V(fd - a.d_target), a.sigma_lateral);
    const V d_min = safetyDistanceOf(v, a.safety_distance, a.safety_headway);
    for (int o = 0; o < a.m; ++o) {
      const V ds = road::deltaSOf(V(a.ov.s[o]), fs, a.closed, a.length);
      const V dd = a.ov.d[o] - fd;
      // Along-road separation of the two boxes, for eq. (9).
      const V gs = abs(ds) - a.half_l - a.ov.half_length[o];
      const V gd = abs(dd) - a.half_w - a.ov.half_width[o];
      sum += squaredOver(safetyTermFrenet<V>(gs, gd, d_min, a.safety_lateral), a.sigma_gap);
      Io::store(a.near + static_cast<std::size_t>(o) * lanes + i,
                select(abs(ds) < V(a.near_s) && abs(dd) < V(a.near_d), V(1.0), zero));
    }
    const V e_accel = a.sigma_comfort_accel > 0.0 ? Io::load(a.accel + i) * (1.0 / a.sigma_comfort_accel) : zero;
    Io::store(a.dist + i, sum + e_accel * e_accel);
  }
}

template <typename V>
[[gnu::flatten]] void clearLanes(const ClearLanes& a, int lanes) {
  using pfdrive::lanes::any;
  using pfdrive::lanes::select;
  using Io = pfdrive::lanes::Io<V>;
  using M = decltype(V(0.0) < V(0.0));
  const V zero(0.0);
  for (int i = 0; i < lanes; i += Io::width) {
    const V fx = Io::load(a.cos_psi + i);
    const V fy = Io::load(a.sin_psi + i);
    const V ax = Io::load(a.x + i) + a.c_off * fx;
    const V ay = Io::load(a.y + i) + a.c_off * fy;
    M clear(true);
    for (int o = 0; o < a.m; ++o) {
      const auto near = Io::load(a.near + static_cast<std::size_t>(o) * lanes + i) != zero;
      if (!any(near)) continue;
      clear =
          clear & !(near & geometry::overlapsOf<V>(ax, ay, fx, fy, a.box_half_l, a.box_half_w, a.ov_cx[o], a.ov_cy[o],
                                                   a.ov_fx[o], a.ov_fy[o], a.ov_half_length[o], a.ov_half_width[o]));
    }
    if (a.entry.count > 0) {
      clear = clear & laneEntryClearOf<V>(Io::load(a.s + i), Io::load(a.d + i), Io::load(a.extent + i),
                                          Io::load(a.v + i), a.half_l, a.entry, a.closed, a.length, a.start_band,
                                          a.ego_decel, a.entry_margin, a.rule);
    }
    Io::store(a.clear + i, select(clear, V(1.0), zero));
  }
}

template <typename V>
[[gnu::flatten]] void surviveLanes(const SurviveLanes& a, int lanes) {
  using pfdrive::lanes::maxV;
  using pfdrive::lanes::select;
  using Io = pfdrive::lanes::Io<V>;
  const V zero(0.0);
  const V inf(std::numeric_limits<double>::infinity());
  const double tolerance = std::max(0.0, a.tolerance);
  for (int i = 0; i < lanes; i += Io::width) {
    const V right = a.paved_right != nullptr ? Io::load(a.paved_right + i) : V(a.paved.right_m);
    const V left = a.paved_left != nullptr ? Io::load(a.paved_left + i) : V(a.paved.left_m);
    // planner::bandViolation and bandOnRoad.
    const V violation = maxV(right + a.margin - Io::load(a.band_lo + i), Io::load(a.band_hi + i) - (left - a.margin));
    const V w = Io::load(a.w + i);
    const auto dead = (w <= zero) | (Io::load(a.clear + i) == zero) | !(violation <= V(tolerance));
    Io::store(a.w + i, select(dead & (w > zero), zero, w));
    Io::store(a.dist + i, select(dead, inf, Io::load(a.dist + i)));
  }
}

template <typename V>
[[gnu::flatten]] void reweighLanes(const ReweighLanes& a, int lanes) {
  using pfdrive::lanes::select;
  using std::exp;
  using Io = pfdrive::lanes::Io<V>;
  const V inf(std::numeric_limits<double>::infinity());
  for (int i = 0; i < lanes; i += Io::width) {
    const V dist = Io::load(a.dist + i);
    const V w = Io::load(a.w + i);
    Io::store(a.w + i, select(dist == inf, V(0.0), w * exp(-0.5 * (dist - a.min_dist))));
  }
}

// Resampling's copy, entry by entry; AVX-512 copies a block of 8 whose sources lie within 16 entries (resampling's
// indices ascend, and mostly repeat or step by one) with two loads and a two-source permute per field.
template <typename V>
struct FieldGather {
  static void run(const GatherLanes& a, int lanes) {
    for (int f = 0; f < a.fields; ++f) {
      for (int i = 0; i < lanes; ++i) a.dst[f][i] = a.src[f][a.from[i]];
    }
  }
};
template <typename A>
struct FieldGather<xsimd::batch<double, A>> {
  static void run(const GatherLanes& a, int lanes) {
    if constexpr (std::is_base_of_v<xsimd::avx512f, A>) {
      if (lanes >= 16) {
        for (int i = 0; i < lanes; i += 8) {
          const __m512i j = _mm512_cvtepi32_epi64(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(a.from + i)));
          const long long base = std::min<long long>(_mm512_reduce_min_epi64(j), lanes - 16);
          const __m512i span = _mm512_sub_epi64(j, _mm512_set1_epi64(base));
          if (_mm512_cmplt_epu64_mask(span, _mm512_set1_epi64(16)) == 0xff) {
            for (int f = 0; f < a.fields; ++f) {
              const double* src = a.src[f] + base;
              _mm512_storeu_pd(a.dst[f] + i,
                               _mm512_permutex2var_pd(_mm512_loadu_pd(src), span, _mm512_loadu_pd(src + 8)));
            }
          } else {
            for (int f = 0; f < a.fields; ++f) {
              for (int l = i; l < i + 8; ++l) a.dst[f][l] = a.src[f][a.from[l]];
            }
          }
        }
        return;
      }
    }
    FieldGather<double>::run(a, lanes);
  }
};
template <typename V>
void gatherLanes(const GatherLanes& a, int lanes) {
  FieldGather<V>::run(a, lanes);
}

// The kernels of one build over V, named `isa`.
template <typename V>
LaneKernels makeLaneKernels(const char* isa) {
  return {isa,
          pfdrive::lanes::Io<V>::width,
          &noiseLanes<V>,
          &previewLanes<V>,
          &followLanes<V>,
          &proposeLanes<V>,
          &propagateLanes<V>,
          &frenetLanes<V>,
          &bodyLanes<V>,
          &requirementLanes<V>,
          &clearLanes<V>,
          &surviveLanes<V>,
          &reweighLanes<V>,
          &gatherLanes<V>};
}

}  // namespace

}  // namespace pfdrive::planner::lanes
