// Algorithm 2's data-parallel stages (planner/pf/pf_lanes.hpp): SSE2, AVX2 and AVX-512 give the same bits, the scalar
// reference agrees with them to libm's rounding, and the kernel on either finds the same survivors and MMSE.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "model/vehicle_model.hpp"
#include "planner/pf/fast_noise.hpp"
#include "planner/pf/pf_kernel.hpp"
#include "planner/pf/pf_lanes.hpp"
#include "planning_scene.hpp"

namespace pfdrive::planner {
namespace {

using prediction::ObstacleState;

// Particles in every state the kernel meets and beyond: standing to fast, full lock, headings all round, far
// off the road.
struct LaneInputs {
  explicit LaneInputs(int n, std::uint64_t seed) : n(n) {
    std::mt19937_64 rng(seed);
    auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
    for (auto* a : {&x,           &y,           &psi,    &v,       &delta,     &tan_delta,   &cos_psi,     &sin_psi,
                    &nx,          &ny,          &d,      &a_fb,    &lookahead, &s,           &kappa_ahead, &cos_rel,
                    &sin_rel,     &extent,      &v_lat,  &band_lo, &band_hi,   &steer_first, &innov_accel, &innov_steer,
                    &noise_accel, &noise_steer, &accel,  &ua,      &udd,       &hx,          &hy,          &ha,
                    &hdd,         &body_x,      &body_y, &w,       &dist}) {
      a->resize(static_cast<std::size_t>(n));
    }
    kappa_grid.resize(501);
    for (double& k : kappa_grid) k = uni(-0.2, 0.2);
    grid = {kappa_grid.data(), static_cast<int>(kappa_grid.size()), 1.0, true, 500.0};
    for (int i = 0; i < n; ++i) {
      x[i] = uni(-500.0, 500.0);
      y[i] = uni(-500.0, 500.0);
      // Exact zeros as well: their signs must match across the builds.
      psi[i] = i % 17 == 0 ? 0.0 : uni(-20.0, 20.0);
      v[i] = i % 7 == 0 ? 0.0 : uni(0.0, 30.0);
      delta[i] = i % 13 == 0 ? 0.0 : uni(-0.6, 0.6);
      tan_delta[i] = std::tan(delta[i]);
      cos_psi[i] = std::cos(psi[i]);
      sin_psi[i] = std::sin(psi[i]);
      const double road_heading = uni(-3.2, 3.2);
      nx[i] = -std::sin(road_heading);
      ny[i] = std::cos(road_heading);
      d[i] = i % 19 == 0 ? 0.0 : uni(-8.0, 8.0);
      a_fb[i] = i % 11 == 0 ? -8.0 : i % 23 == 0 ? 0.0 : uni(-4.0, 3.0);
      lookahead[i] = uni(3.0, 40.0);
      // On the road, and beyond its ends either way (wrapped round the closed grid below).
      s[i] = i % 9 == 0 ? uni(-700.0, 1700.0) : uni(0.0, 500.0);
      steer_first[i] = i % 3 == 0 ? 1.0 : 0.0;
      innov_accel[i] = uni(-3.4, 3.4);
      innov_steer[i] = uni(-3.4, 3.4);
      noise_accel[i] = uni(-3.0, 3.0);
      noise_steer[i] = uni(-3.0, 3.0);
      accel[i] = uni(-6.0, 3.0);
      ua[i] = uni(-6.0, 3.0);
      udd[i] = uni(-0.5, 0.5);
      w[i] = uni(0.0, 1.0);
      dist[i] = i % 4 == 0 ? std::numeric_limits<double>::infinity() : uni(0.0, 1500.0);
    }
  }
  int n;
  std::vector<double> kappa_grid;
  road::CurvatureGrid grid;
  std::vector<double> s, kappa_ahead, cos_rel, sin_rel, extent, v_lat, band_lo, band_hi;
  std::vector<double> x, y, psi, v, delta, tan_delta, cos_psi, sin_psi, nx, ny, d, a_fb, lookahead, steer_first,
      innov_accel, innov_steer, noise_accel, noise_steer, accel, ua, udd, hx, hy, ha, hdd, body_x, body_y, w, dist;

  // Every stage once, in the kernel's order, with `k`.
  void run(const lanes::LaneKernels& k, bool stop_mode) {
    const model::VehicleParams vehicle;
    lanes::ProposeLanes p{};
    p.v = v.data();
    p.delta = delta.data();
    p.tan_delta = tan_delta.data();
    p.cos_psi = cos_psi.data();
    p.sin_psi = sin_psi.data();
    p.nx = nx.data();
    p.ny = ny.data();
    p.s = s.data();
    p.d = d.data();
    p.curvature = grid;
    p.a_fb = a_fb.data();
    p.lookahead = lookahead.data();
    p.steer_first = steer_first.data();
    p.innov_accel = innov_accel.data();
    p.innov_steer = innov_steer.data();
    p.noise_accel = noise_accel.data();
    p.noise_steer = noise_steer.data();
    p.accel = accel.data();
    p.ua = ua.data();
    p.udd = udd.data();
    p.slip_per_tan = 0.5;
    p.d_target = 3.5;
    p.wheelbase = vehicle.geometry.wheelbase_m;
    p.steer_gain = 2.5;
    p.steer_first_below_mps = 3.0;
    p.steer_first_rad = 0.05;
    p.rho = 0.9;
    p.innovation = std::sqrt(1.0 - 0.81);
    p.sigma_accel = 0.5;
    p.sigma_steer_rate = 0.05;
    p.max_accel_step = 0.5;
    p.lat_jerk_l = 2.7;
    p.max_jerk = 2.0;
    p.stop_mode = stop_mode;
    p.dt = 0.25;
    p.limits = vehicle.limits;
    lanes::PreviewLanes pre{v.data(), s.data(), lookahead.data(), kappa_ahead.data(), grid, 8.0, 0.5, 3.5};
    k.preview(pre, n);
    k.propose(p, n);
    lanes::PropagateLanes g{x.data(),
                            y.data(),
                            v.data(),
                            delta.data(),
                            tan_delta.data(),
                            cos_psi.data(),
                            sin_psi.data(),
                            ua.data(),
                            udd.data(),
                            hx.data(),
                            hy.data(),
                            ha.data(),
                            hdd.data(),
                            body_x.data(),
                            body_y.data(),
                            0.25,
                            vehicle.geometry.wheelbase_m,
                            1.35};
    k.propagate(g, n);
    lanes::BodyLanes b{v.data(),
                       s.data(),
                       d.data(),
                       cos_psi.data(),
                       sin_psi.data(),
                       nx.data(),
                       ny.data(),
                       tan_delta.data(),
                       cos_rel.data(),
                       sin_rel.data(),
                       extent.data(),
                       v_lat.data(),
                       band_lo.data(),
                       band_hi.data(),
                       grid,
                       2.25,
                       0.9,
                       0.5,
                       2.4};
    k.body(b, n);
    k.reweigh({w.data(), dist.data(), 12.5}, n);
  }
  std::vector<const std::vector<double>*> outputs() const {
    return {&x,     &y,         &v,           &delta,   &tan_delta, &cos_psi, &sin_psi, &noise_accel, &noise_steer,
            &accel, &ua,        &udd,         &hx,      &hy,        &ha,      &hdd,     &body_x,      &body_y,
            &w,     &lookahead, &kappa_ahead, &cos_rel, &sin_rel,   &extent,  &v_lat,   &band_lo,     &band_hi};
  }
};

constexpr int kLanes = 4096;  // a multiple of lanes::kLaneBlock

// The wider builds give the SSE2 build's bits.
class PfLanesWidthTest : public ::testing::TestWithParam<PfArithmetic> {};

TEST_P(PfLanesWidthTest, GivesTheSse2BuildsBits) {
  if (!lanes::arithmeticAvailable(PfArithmetic::kSse2) || !lanes::arithmeticAvailable(GetParam())) {
    GTEST_SKIP() << "this build or CPU lacks SSE2 or " << (GetParam() == PfArithmetic::kAvx2 ? "AVX2" : "AVX-512");
  }
  for (const bool stop_mode : {false, true}) {
    LaneInputs a(kLanes, 7);
    LaneInputs b(kLanes, 7);
    for (int step = 0; step < 5; ++step) {
      a.run(lanes::laneKernels(PfArithmetic::kSse2), stop_mode);
      b.run(lanes::laneKernels(GetParam()), stop_mode);
    }
    const auto oa = a.outputs();
    const auto ob = b.outputs();
    for (std::size_t f = 0; f < oa.size(); ++f) {
      EXPECT_EQ(std::memcmp(oa[f]->data(), ob[f]->data(), sizeof(double) * kLanes), 0) << "output " << f;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Builds, PfLanesWidthTest, ::testing::Values(PfArithmetic::kAvx2, PfArithmetic::kAvx512),
                         [](const auto& info) { return info.param == PfArithmetic::kAvx2 ? "Avx2" : "Avx512"; });

// The noise stage draws the same numbers in every build: particle i's two variates are the next two draws of
// stream i mod 8, whatever the batch's width, and over many draws they have mean 0 and variance 1.
TEST(PfLanes, EveryBuildDrawsTheSameNoiseForTheSameParticle) {
  const int lanes = 1024;
  std::vector<std::vector<double>> firsts;
  for (const PfArithmetic a :
       {PfArithmetic::kScalar, PfArithmetic::kSse2, PfArithmetic::kAvx2, PfArithmetic::kAvx512}) {
    if (!lanes::arithmeticAvailable(a)) continue;
    NoiseStreams streams;
    streams.reseed(42);
    std::vector<double> first(lanes);
    std::vector<double> second(lanes);
    std::vector<double> all;
    for (int draw = 0; draw < 3; ++draw) {
      lanes::laneKernels(a).noise({streams.state.data(), first.data(), second.data()}, lanes);
      all.insert(all.end(), first.begin(), first.end());
      all.insert(all.end(), second.begin(), second.end());
    }
    firsts.push_back(all);
  }
  // The scalar reference by hand: stream l's draws in particle order.
  NoiseStreams by_hand;
  by_hand.reseed(42);
  std::vector<double> want;
  for (int draw = 0; draw < 3; ++draw) {
    std::vector<double> first(lanes);
    std::vector<double> second(lanes);
    for (int i = 0; i < lanes; ++i) {
      std::uint64_t s[4];
      for (int w = 0; w < 4; ++w) s[w] = by_hand.state[w * NoiseStreams::kStreams + i % NoiseStreams::kStreams];
      first[i] = irwinHallNormal(asDouble(irwinHallBits(xoshiroNext(s))));
      second[i] = irwinHallNormal(asDouble(irwinHallBits(xoshiroNext(s))));
      for (int w = 0; w < 4; ++w) by_hand.state[w * NoiseStreams::kStreams + i % NoiseStreams::kStreams] = s[w];
    }
    want.insert(want.end(), first.begin(), first.end());
    want.insert(want.end(), second.begin(), second.end());
  }
  ASSERT_GE(firsts.size(), 2u);
  for (const auto& got : firsts) EXPECT_EQ(std::memcmp(got.data(), want.data(), sizeof(double) * want.size()), 0);
  double mean = 0.0;
  double square = 0.0;
  for (const double x : want) {
    mean += x / static_cast<double>(want.size());
    square += x * x / static_cast<double>(want.size());
  }
  EXPECT_NEAR(mean, 0.0, 0.03);
  EXPECT_NEAR(square - mean * mean, 1.0, 0.05);
}

TEST(PfLanes, SimdAgreesWithTheScalarReferenceToRounding) {
  for (const bool stop_mode : {false, true}) {
    LaneInputs ref(kLanes, 11);
    LaneInputs simd(kLanes, 11);
    ref.run(lanes::laneKernels(PfArithmetic::kScalar), stop_mode);
    simd.run(lanes::laneKernels(PfArithmetic::kSimd), stop_mode);
    const auto o_ref = ref.outputs();
    const auto o_simd = simd.outputs();
    for (std::size_t f = 0; f < o_ref.size(); ++f) {
      for (int i = 0; i < kLanes; ++i) {
        const double r = (*o_ref[f])[i];
        const double s = (*o_simd[f])[i];
        ASSERT_NEAR(s, r, 1e-12 * std::max(1.0, std::abs(r))) << "output " << f << " lane " << i;
      }
    }
  }
}

// The kernel's step is model::step with the heading carried as its cos and sin (model::arcStepTurning): the
// input is model::clampInput's bit for bit, the speed and steering angle model::step's, the position and the
// heading's cos and sin model::step's to rounding.
TEST(PfLanes, TheScalarModelStepIsModelStepToRounding) {
  LaneInputs in(kLanes, 3);
  const LaneInputs before = in;
  const model::VehicleParams vehicle;
  in.run(lanes::laneKernels(PfArithmetic::kScalar), false);
  for (int i = 0; i < kLanes; ++i) {
    model::State x;
    x << before.x[i], before.y[i], before.psi[i], before.v[i], before.delta[i];
    model::Input u;
    u << in.ua[i], in.udd[i];
    // The proposal's input is model::clampInput of the raw input, itself inside the box.
    ASSERT_EQ(model::clampInput(x, u, 0.25, vehicle), u) << "lane " << i;
    const model::State xn = model::step(x, u, 0.25, vehicle.geometry.wheelbase_m);
    ASSERT_NEAR(in.x[i], xn[model::kPX], 1e-12 * std::max(1.0, std::abs(xn[model::kPX]))) << "lane " << i;
    ASSERT_NEAR(in.y[i], xn[model::kPY], 1e-12 * std::max(1.0, std::abs(xn[model::kPY]))) << "lane " << i;
    ASSERT_NEAR(in.cos_psi[i], std::cos(xn[model::kPsi]), 1e-13) << "lane " << i;
    ASSERT_NEAR(in.sin_psi[i], std::sin(xn[model::kPsi]), 1e-13) << "lane " << i;
    ASSERT_NEAR(in.tan_delta[i], std::tan(xn[model::kDelta]), 1e-15) << "lane " << i;
    ASSERT_EQ(in.v[i], xn[model::kVx]) << "lane " << i;
    ASSERT_EQ(in.delta[i], xn[model::kDelta]) << "lane " << i;
  }
}

// The Frenet solve uses no function but sqrt: every build gives Road::toFrenet's bits, on and off the road, with
// the cells gathered (points all over the road) or broadcast (points in one cell), from the cell that holds the
// point or from the one before it. Where it says it found the cell, Road::cellOf from the hint finds the same.
TEST(PfLanes, TheFrenetSolveInCellsIsToFrenetBitForBit) {
  const road::Road road = test::stadiumRoad();
  const int cells = road.cellTable().count;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> along(0.0, road.length());
  std::uniform_real_distribution<double> across(-12.0, 15.0);
  std::uniform_real_distribution<double> nearby(-0.2, 0.2);
  for (const bool one_cell : {false, true}) {
    std::vector<double> px(kLanes), py(kLanes), hint(kLanes), held(kLanes), s(kLanes), d(kLanes), nx(kLanes),
        ny(kLanes);
    std::vector<road::FrenetPoint> want(kLanes);
    const double s_one = along(rng);
    for (int i = 0; i < kLanes; ++i) {
      const road::Pose pose =
          one_cell ? road.toWorld(s_one + nearby(rng), across(rng)) : road.toWorld(along(rng), across(rng));
      px[i] = pose.position.x();
      py[i] = pose.position.y();
      int found = -1;
      const int c = road.cellOf(pose.position, &found);
      // Every third point from the cell before: it has moved on since the last step.
      hint[i] = i % 3 == 1 ? (c + cells - 1) % cells : c;
      want[i] = road.toFrenet(pose.position);
    }
    if (one_cell) std::fill(hint.begin(), hint.end(), hint[0]);
    for (const PfArithmetic a :
         {PfArithmetic::kScalar, PfArithmetic::kSse2, PfArithmetic::kAvx2, PfArithmetic::kAvx512}) {
      if (!lanes::arithmeticAvailable(a)) continue;
      std::vector<double> cell = hint;
      lanes::FrenetLanes f{};
      f.px = px.data();
      f.py = py.data();
      f.cell = cell.data();
      f.table = road.cellTable();
      f.held = held.data();
      f.s = s.data();
      f.d = d.data();
      f.nx = nx.data();
      f.ny = ny.data();
      f.closed = road.closed();
      f.length = road.length();
      lanes::laneKernels(a).frenet(f, kLanes);
      int held_count = 0;
      int moved_count = 0;
      for (int i = 0; i < kLanes; ++i) {
        const geometry::Vec2 p(px[i], py[i]);
        int from = static_cast<int>(hint[i]);
        const int found = road.cellOf(p, &from);
        if (held[i] == 0.0) {
          ASSERT_EQ(cell[i], hint[i]) << lanes::laneKernels(a).isa << " point " << i;
          continue;
        }
        ++held_count;
        moved_count += cell[i] != hint[i] ? 1 : 0;
        ASSERT_EQ(found, static_cast<int>(cell[i])) << lanes::laneKernels(a).isa << " point " << i;
        const road::FrenetPoint in_cell = road.solveInCell(p, found);
        ASSERT_EQ(s[i], in_cell.s) << lanes::laneKernels(a).isa << " point " << i;
        ASSERT_EQ(d[i], in_cell.d) << lanes::laneKernels(a).isa << " point " << i;
        ASSERT_EQ(nx[i], in_cell.nx);
        ASSERT_EQ(ny[i], in_cell.ny);
        if (!one_cell) {
          ASSERT_EQ(s[i], want[i].s) << lanes::laneKernels(a).isa << " point " << i;
          ASSERT_EQ(d[i], want[i].d) << lanes::laneKernels(a).isa << " point " << i;
        }
      }
      // Most points lie within 10 m of the reference line, and so many in one cell as well; the points a cell
      // ahead of their hint are found there.
      EXPECT_GT(held_count, one_cell ? kLanes / 4 : kLanes / 2) << lanes::laneKernels(a).isa;
      if (!one_cell) EXPECT_GT(moved_count, kLanes / 6) << lanes::laneKernels(a).isa;
    }
  }
}

TEST(PfLanes, RequirementDistanceIsTheMahalanobisDistanceOfEq10) {
  // A particle at 8 m/s against v_target 12 (nothing ahead caps it), 0.5 m off the target's centre, with two OVs:
  // one far off (g = 0), one 9.5 m ahead in its strip, boxes 5 m apart against d_min = 8 m (g = 3).
  // (4 / 2)^2 + (0.5 / 0.5)^2 + 0 + (3 / 1)^2 = 4 + 1 + 9 = 14, in every arithmetic.
  const int lanes = lanes::paddedLanes(1);
  std::vector<double> v(lanes, 8.0), s(lanes, 100.0), d(lanes, 0.5), accel(lanes, 0.0), v_allowed(lanes, 1e9);
  std::vector<double> dist(lanes), near(2 * lanes);
  const double ov_s[2] = {400.0, 109.5};
  const double ov_d[2] = {0.0, 0.5};
  const double ov_half_length[2] = {2.25, 2.25};
  const double ov_half_width[2] = {0.9, 0.9};
  lanes::RequirementLanes q{};
  q.v = v.data();
  q.s = s.data();
  q.d = d.data();
  q.accel = accel.data();
  q.v_allowed = v_allowed.data();
  q.dist = dist.data();
  q.near = near.data();
  q.ov = {ov_s, ov_d, ov_half_length, ov_half_width, nullptr};
  q.m = 2;
  q.closed = false;
  q.length = 1000.0;
  q.half_l = 2.25;
  q.half_w = 0.9;
  q.v_target = 12.0;
  q.d_target = 0.0;
  q.sigma_speed = 2.0;
  q.sigma_lateral = 0.5;
  q.sigma_gap = 1.0;
  q.sigma_comfort_accel = 1.0;
  q.safety_distance = 8.0;
  q.safety_headway = 0.0;
  q.safety_lateral = 1.0;
  q.near_s = 10.0;
  q.near_d = 3.0;
  for (const PfArithmetic a : {PfArithmetic::kScalar, PfArithmetic::kSimd}) {
    lanes::laneKernels(a).requirement(q, lanes);
    EXPECT_DOUBLE_EQ(dist[0], 14.0) << lanes::laneKernels(a).isa;
    EXPECT_EQ(near[0], 0.0);      // the far OV
    EXPECT_EQ(near[lanes], 1.0);  // the one ahead
  }
}

class PfKernelArithmeticTest : public ::testing::Test, protected test::PlanningScene {};

TEST_F(PfKernelArithmeticTest, SimdAndScalarFindTheSameSurvivorsAndMmse) {
  // Particle counts on and off the SIMD blocks; free road, a lane change past a slower OV, a stop behind a
  // standing one.
  struct Case {
    Mode mode;
    int target_lane;
    double v0;
    std::vector<ObstacleState> ovs;
  };
  const std::vector<Case> cases = {
      {Mode::kStayLane, 1, 12.0, {}},
      {Mode::kChangeRight, 0, 10.0, {ov("slow", 70.0, 1, 5.0), ov("behind", 15.0, 0, 11.0)}},
      {Mode::kChangeLeft, 1, 10.0, {ov("a", 70.0, 0, 4.0), ov("b", 110.0, 1, 9.0), ov("c", 0.0, 1, 12.0)}},
      {Mode::kStop, 1, 8.0, {ov("standing", 75.0, 1, 0.0)}},
  };
  int compared = 0;
  for (const int n : {37, 100, 250}) {
    params.particles = n;
    PfKernel scalar(params, vehicle, PfArithmetic::kScalar);
    PfKernel simd(params, vehicle, PfArithmetic::kSimd);
    EXPECT_STREQ(scalar.arithmetic(), "scalar");
    for (const Case& c : cases) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        PfCallInput in;
        in.x0 = egoAt(45.0, c.mode == Mode::kChangeLeft ? 0 : 1, c.v0);
        in.steps = 17;
        in.mode = c.mode;
        in.target_lane = c.target_lane;
        in.v_target_mps = c.mode == Mode::kStop ? 0.0 : params.nominal_speed_mps;
        const PfCallResult r = runAmong(scalar, in, c.ovs, seed);
        const PfCallResult s = runAmong(simd, in, c.ovs, seed);
        ASSERT_EQ(r.ok, s.ok) << "n " << n << " seed " << seed;
        ASSERT_EQ(r.steps_done, s.steps_done);
        EXPECT_EQ(r.resamples, s.resamples);
        for (int i = 0; i < n; ++i) {
          ASSERT_EQ(scalar.weight(i) > 0.0, simd.weight(i) > 0.0) << "particle " << i << " n " << n;
          EXPECT_NEAR(scalar.weight(i), simd.weight(i), 1e-9);
        }
        ASSERT_EQ(r.u.size(), s.u.size());
        for (std::size_t k = 0; k < r.u.size(); ++k) {
          EXPECT_NEAR(r.u[k][model::kAccel], s.u[k][model::kAccel], 1e-9) << "step " << k;
          EXPECT_NEAR(r.u[k][model::kSteerRate], s.u[k][model::kSteerRate], 1e-9) << "step " << k;
        }
        compared += r.ok ? 1 : 0;
      }
    }
  }
  EXPECT_GE(compared, 30);  // of 36: most calls find a plan, so the comparison covers whole horizons
}

TEST_F(PfKernelArithmeticTest, TheWiderBuildsKernelsGiveTheSse2KernelsBits) {
  params.particles = 101;
  PfCallInput in;
  in.x0 = egoAt(45.0, 1, 10.0);
  in.steps = 17;
  in.mode = Mode::kChangeRight;
  in.target_lane = 0;
  in.v_target_mps = params.nominal_speed_mps;
  const std::vector<ObstacleState> ovs = {ov("slow", 70.0, 1, 5.0), ov("behind", 15.0, 0, 11.0)};
  int compared = 0;
  for (const PfArithmetic wide : {PfArithmetic::kAvx2, PfArithmetic::kAvx512}) {
    if (!lanes::arithmeticAvailable(PfArithmetic::kSse2) || !lanes::arithmeticAvailable(wide)) continue;
    PfKernel sse2(params, vehicle, PfArithmetic::kSse2);
    PfKernel other(params, vehicle, wide);
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      const PfCallResult a = runAmong(sse2, in, ovs, seed);
      const PfCallResult b = runAmong(other, in, ovs, seed);
      ASSERT_TRUE(a.ok);
      ASSERT_EQ(a.ok, b.ok) << other.arithmetic();
      ASSERT_EQ(a.u.size(), b.u.size());
      for (std::size_t k = 0; k < a.u.size(); ++k) {
        EXPECT_EQ(a.u[k], b.u[k]) << other.arithmetic() << " seed " << seed << " step " << k;
        EXPECT_EQ(a.x[k + 1], b.x[k + 1]);
      }
      for (int i = 0; i < params.particles; ++i) EXPECT_EQ(sse2.weight(i), other.weight(i));
    }
    ++compared;
  }
  if (compared == 0) GTEST_SKIP() << "this build or CPU lacks SSE2 or AVX2";
}

}  // namespace
}  // namespace pfdrive::planner
