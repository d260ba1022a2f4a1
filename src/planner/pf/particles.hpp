#pragma once
// The particles of Algorithm 2: struct-of-arrays over N, every field declared once in Particles::Field.
// Sizing and resampling loop over the fields, so a field added here is resampled with the others. The fields
// are padded to whole SIMD blocks (pf_lanes.hpp); the padding is computed on and never read.
#include <array>
#include <cstddef>
#include <vector>

#include "planner/pf/pf_lanes.hpp"

namespace pfdrive::planner {

struct Particles {
  enum Field : int {
    kX,               // rear axle [m]
    kY,               // rear axle [m]
    kV,               // speed [m/s]
    kDelta,           // steering angle [rad]
    kTanDelta,        // its tangent (the proposal's slip angle and eq. (16)'s lateral speed both need it)
    kCosPsi,          // cos of the heading psi (turned by each step's heading change, model::arcStepTurning)
    kSinPsi,          // sin of the heading
    kS,               // the body centre's arc length along the road [m]
    kD,               // the body centre's offset across the road [m]
    kNx,              // the road's normal at s (unit, x)
    kNy,              // the road's normal at s (unit, y)
    kAccel,           // the last step's acceleration [m/s^2]
    kNoiseAccel,      // the proposal noise on a, in units of sigma_accel (AR(1) across steps)
    kNoiseSteerRate,  // the proposal noise on delta_dot, in units of sigma_steer_rate
    kCell,            // the road's cell of the body centre (road::Road::cellOf), a whole number
    kFieldCount
  };

  std::array<std::vector<double>, kFieldCount> field;
  int n = 0;  // the particles; the fields hold more, up to a whole SIMD block

  void resize(int count, int lanes) {
    for (auto& f : field) f.resize(static_cast<std::size_t>(lanes));
    n = count;
  }
  int size() const { return n; }
  double* operator[](Field f) { return field[f].data(); }
  const double* operator[](Field f) const { return field[f].data(); }

  // this[i] = this[from[i]] for every field and every entry (the padding too: from has as many), through
  // `scratch` (of the same size), by `kernels`' copy.
  void gather(const int* from, Particles& scratch, const lanes::LaneKernels& kernels) {
    std::array<const double*, kFieldCount> src;
    std::array<double*, kFieldCount> dst;
    for (int f = 0; f < kFieldCount; ++f) {
      src[f] = field[f].data();
      dst[f] = scratch.field[f].data();
    }
    kernels.gather({from, src.data(), dst.data(), kFieldCount}, static_cast<int>(field[0].size()));
    field.swap(scratch.field);
  }
};

}  // namespace pfdrive::planner
