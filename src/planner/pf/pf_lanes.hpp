#pragma once
// The data-parallel stages of Algorithm 2, over every particle in SIMD lanes: the proposal's car following behind
// the OVs and its inputs from the feedback law and the noise (eq. (14)), clamped to the box (2); the model step
// (eq. (1)) with the heading's cos and sin; the Frenet frame in the road's cells; the requirement distance of
// eq. (10); eq. (16)'s box tests, lane-entry rule and paved band; the weight update of eq. (15). What stays scalar
// reads the road where it is not one strip of lanes (lane ends, junctions).
//
// Written once (pf_lanes_impl.hpp) and built four times: over one double with <cmath> (the scalar reference,
// PfArithmetic::kScalar), and over xsimd batches for SSE2 (2 lanes, every x86-64 machine), AVX2 (4 lanes) and
// AVX-512 (8 lanes), chosen at run time. No batch build uses fused multiply-adds, and xsimd's functions compute
// the same operations whatever the width, so SSE2, AVX2 and AVX-512 give the same bits (test_pf_lanes.cpp): a
// deterministic run repeats on every x86-64 machine. The sin, cos, tan and atan of every build, the scalar
// reference's too, are common/lane_math.hpp's; the scalar reference agrees with the batches to the rounding of
// libm against xsimd's exp (a few ulp), and of libm against xsimd where an argument leaves lane_math's ranges.
//
// Arrays are of `lanes` entries, a multiple of kLaneBlock; entries beyond the particles are computed and never
// read.
#include <cstdint>
#include <string>

#include "model/vehicle_model.hpp"
#include "planner/common/lane_entry.hpp"
#include "planner/common/lane_following.hpp"
#include "road/road_lanes.hpp"

namespace pfdrive::planner {

// How Algorithm 2's arithmetic runs: the scalar reference, or SIMD with the widest instruction set the CPU has
// (kSimd), or one of them by name.
enum class PfArithmetic { kScalar, kSimd, kSse2, kAvx2, kAvx512 };

namespace lanes {

// Every lane array is sized to a multiple of this (the widest batch).
constexpr int kLaneBlock = 8;
inline int paddedLanes(int n) { return (n + kLaneBlock - 1) / kLaneBlock * kLaneBlock; }

// The proposal's last part, after the scalar pass that reads the road and the OVs (PfKernel::propose).
struct ProposeLanes {
  // Per particle, read.
  const double* v;
  const double* delta;
  const double* tan_delta;
  const double* cos_psi;
  const double* sin_psi;
  const double* nx;
  const double* ny;
  const double* s;
  const double* d;
  const double* a_fb;         // the longitudinal feedback [m/s^2]
  const double* lookahead;    // pure pursuit's look-ahead [m]
  const double* steer_first;  // 1 where the particle pulls out of an ending lane (it steers before it rolls)
  const double* innov_accel;  // this step's standard normal innovations of the noise
  const double* innov_steer;
  // Per particle, read and written: the AR(1) noise, the acceleration.
  double* noise_accel;
  double* noise_steer;
  double* accel;
  // Per particle, written: the input.
  double* ua;
  double* udd;
  // Constants of the call.
  road::CurvatureGrid curvature;  // the road's: the lane steering law's feed-forward is the target lane's at s
  double slip_per_tan, d_target, wheelbase, steer_gain;
  double steer_first_below_mps, steer_first_rad;
  double rho, innovation, sigma_accel, sigma_steer_rate;
  double max_accel_step, lat_jerk_l, max_jerk;
  bool stop_mode;
  double dt;
  model::VehicleLimits limits;
};

// The proposal's longitudinal feedback (PfKernel::propose): the IDM towards v_target, or the comfortable speed of
// the curve at the look-ahead point and of the tight curves ahead, behind every OV that leads the particle in the
// target lane (in its own strip, at close range, while it changes lanes), braking for the end of its lane; and
// the speed its gap to the leaders in the target lane allows. Mode S brakes.
struct FollowLanes {
  // Per particle, read.
  const double* v;
  const double* s;
  const double* d;
  const double* kappa_ahead;  // |kappa| of the target lane at the look-ahead point
  const double* even;         // 1 for the even particles: where the change is forced they aim in front of an OV
  // Per particle, written.
  double* a_fb;
  double* v_allowed;
  // The OVs at the step and the IDM's equilibrium gap behind each.
  ObstacleFrenet::Row ov;
  const double* eq_gap;
  int m;
  const Idm* idm;
  bool stop_mode;
  double max_decel, speed_gain;
  double v_target, v_free, curve_lat_accel;
  // The tight curves' cap: every cap_step along the road from s_root, read cap_preview_s ahead.
  bool tight_ahead;
  const double* curve_cap;
  int n_cap;
  double s_root, cap_preview_s, cap_step;
  double half_l, half_w, own_slack;  // own_slack: the particle's own strip is its body widened by this
  LateralStrip target_strip;
  bool forced, changing;
  double headway;
  // The target lane's end (infinite where it runs on), and the start lane's where a particle still reaches
  // into it (start_end_active): the car following stops lane_end_room, resp. road_margin, short of it, braking
  // once that takes more than lane_end_brake.
  double target_end_s;
  bool start_end_active;
  double start_end_s;
  LateralStrip start_strip;
  double lane_end_room, road_margin, lane_end_brake;
  bool closed;
  double length;
};

// Before the proposal's scalar pass: the look-ahead of the open road (lookahead_min + lookahead_time v) and the
// target lane's curvature |kappa| there, for the car following's curve speed.
struct PreviewLanes {
  const double* v;
  const double* s;
  double* lookahead;
  double* kappa_ahead;
  road::CurvatureGrid curvature;
  double lookahead_min, lookahead_time, d_target;
};

// Before eq. (16)'s scalar pass: each particle's heading relative to the road (cos, sin), its body's half
// extent across the road, its body centre's lateral speed, and the band across the road it covers, on the road's
// curve, until that motion stops (planner/common/safety.hpp, bodyReach and lateralStopBand).
struct BodyLanes {
  const double* v;
  const double* s;
  const double* d;
  const double* cos_psi;
  const double* sin_psi;
  const double* nx;
  const double* ny;
  const double* tan_delta;
  double* cos_rel;
  double* sin_rel;
  double* extent;
  double* v_lat;
  double* band_lo;
  double* band_hi;
  road::CurvatureGrid curvature;
  double half_l, half_w, slip_per_tan, lat_reserve;
};

// Eq. (1) for every particle, its heading's cos and sin, tan(delta), the step's histories and the body
// centre (for the Frenet pass that follows).
struct PropagateLanes {
  double* x;
  double* y;
  double* v;
  double* delta;
  double* tan_delta;
  double* cos_psi;
  double* sin_psi;
  const double* ua;
  const double* udd;
  double* hx;  // the histories' row of step k + 1
  double* hy;
  double* ha;
  double* hdd;
  double* body_x;
  double* body_y;
  double dt, wheelbase, c_off;
};

// The body centres' Frenet points in the cells of the last step (road/road_lanes.hpp), or in the next cell where
// the point has moved on into it; 1 in `held` where that is the cell Road::cellOf would find from the last one
// (road::cellTest). The kernel searches and solves the others.
struct FrenetLanes {
  const double* px;
  const double* py;
  double* cell;  // the road's cell index, a whole number: the last step's, then this one's where held
  road::CellTable table;
  double* held;
  double* s;
  double* d;
  double* nx;
  double* ny;
  bool closed;
  double length;
};

// The requirement distance of eq. (10) for every particle (the speed and lateral terms, each OV's g of eq. (9),
// the comfort term), and which OVs come near enough for the box test of eq. (16) (near[o * lanes + i]).
struct RequirementLanes {
  const double* v;
  const double* s;
  const double* d;
  const double* accel;
  const double* v_allowed;
  double* dist;
  double* near;            // 1 or 0
  ObstacleFrenet::Row ov;  // the OVs at the step (their speeds unread)
  int m;
  bool closed;
  double length;
  double half_l, half_w, v_target, d_target;
  double sigma_speed, sigma_lateral, sigma_gap, sigma_comfort_accel;
  double safety_distance, safety_headway, safety_lateral;
  double near_s, near_d;  // |ds| and |dd| below these: the box test
};

// Eq. (16)'s tests against the OVs for every particle: its body's box (grown by the margin) against the box of
// every OV near enough (near[o * lanes + i], RequirementLanes), and the lane-entry rule (common/lane_entry.hpp).
struct ClearLanes {
  // Per particle, read: the rear axle, the heading's cos and sin, the body centre's road frame and half extent
  // across the road, the speed.
  const double* x;
  const double* y;
  const double* cos_psi;
  const double* sin_psi;
  const double* s;
  const double* d;
  const double* extent;
  const double* v;
  const double* near;
  // Per particle, written: 1 where the body is clear of every OV, else 0.
  double* clear;
  // The OV boxes at the step: centre, unit forward vector, half length and width.
  const double* ov_cx;
  const double* ov_cy;
  const double* ov_fx;
  const double* ov_fy;
  const double* ov_half_length;
  const double* ov_half_width;
  int m;
  double c_off;                   // rear axle to body centre [m]
  double box_half_l, box_half_w;  // the body's box, grown by the margin
  // The lane-entry rule's OVs (none where it is off: entry.count 0).
  LaneEntryOvs entry;
  LateralStrip start_band;
  double half_l, ego_decel, entry_margin;
  LaneEntryRule rule;
  bool closed;
  double length;
};

// Eq. (16)'s verdict for every particle: zero weight (and an infinite distance) where ClearLanes found an OV in
// the way, or where the band across the road it covers until its lateral motion stops (BodyLanes) leaves the paved
// strip less the margin by more than the tolerance (planner::bandOnRoad); an infinite distance too where the weight
// is zero already (the dead, and the padding, which never survives). The strip is the same for every particle
// (paved_right, paved_left null), or one per particle.
struct SurviveLanes {
  const double* band_lo;
  const double* band_hi;
  const double* clear;
  const double* paved_right;
  const double* paved_left;
  double* w;
  double* dist;
  road::Strip paved;
  double margin, tolerance;
};

// Eq. (15): w <- w exp(-(dist - min_dist) / 2), and 0 where dist is infinite.
struct ReweighLanes {
  double* w;
  const double* dist;
  double min_dist;
};

// Two standard normal variates for every particle (planner/pf/fast_noise.hpp): particle i's from stream
// i mod NoiseStreams::kStreams, the first into `first`, the second into `second`.
struct NoiseLanes {
  std::uint64_t* state;  // NoiseStreams::state
  double* first;
  double* second;
};

// Resampling's copy of the particles (Particles::gather): dst[f][i] = src[f][from[i]] for every field f < fields
// and every entry i < lanes, with from[i] < lanes.
struct GatherLanes {
  const int* from;
  const double* const* src;
  double* const* dst;
  int fields;
};

struct LaneKernels {
  const char* isa;
  int width;
  void (*noise)(const NoiseLanes&, int lanes);
  void (*preview)(const PreviewLanes&, int lanes);
  void (*follow)(const FollowLanes&, int lanes);
  void (*propose)(const ProposeLanes&, int lanes);
  void (*propagate)(const PropagateLanes&, int lanes);
  void (*frenet)(const FrenetLanes&, int lanes);
  void (*body)(const BodyLanes&, int lanes);
  void (*requirement)(const RequirementLanes&, int lanes);
  void (*clear)(const ClearLanes&, int lanes);
  void (*survive)(const SurviveLanes&, int lanes);
  void (*reweigh)(const ReweighLanes&, int lanes);
  void (*gather)(const GatherLanes&, int lanes);
};

// The kernels of `a`; kSimd resolves to AVX-512 where the CPU has it (F, CD, DQ and BW), else AVX2, else SSE2.
// PFDRIVE_SIMD=scalar|sse2|avx2|avx512 in the environment overrides kSimd (for comparisons; an instruction set the CPU
// lacks is refused).
const LaneKernels& laneKernels(PfArithmetic a);
// What is wrong with PFDRIVE_SIMD, or "" (unset, or a build this CPU runs).
std::string simdEnvironmentProblem();
// Whether this build and this CPU run `a`.
bool arithmeticAvailable(PfArithmetic a);

// The four builds (pf_lanes_scalar.cpp, pf_lanes_sse2.cpp, pf_lanes_avx2.cpp, pf_lanes_avx512.cpp).
const LaneKernels& scalarLaneKernels();
const LaneKernels* sse2LaneKernels();  // null where the build has none
const LaneKernels* avx2LaneKernels();
const LaneKernels* avx512LaneKernels();

}  // namespace lanes
}  // namespace pfdrive::planner
