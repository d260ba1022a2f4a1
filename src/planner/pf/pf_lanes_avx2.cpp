// Algorithm 2's data-parallel stages in AVX2 batches of 4. Built with -mavx2 and without FMA (see
// pf_lanes.hpp), and called only where the CPU has AVX2 (pf_lanes.cpp).
// xsimd's reduction of large trigonometric arguments is an inline function of no instruction set: renamed in
// this build, its AVX2 copy cannot stand in for the SSE2 build's at link time.
#define __kernel_rem_pio2 pfdrive_avx2_kernel_rem_pio2
#define __ieee754_rem_pio2 pfdrive_avx2_ieee754_rem_pio2
#include "planner/pf/pf_lanes_impl.hpp"

namespace pfdrive::planner::lanes {

const LaneKernels* avx2LaneKernels() {
  static const LaneKernels kernels = makeLaneKernels<xsimd::batch<double, xsimd::avx2>>("avx2");
  return &kernels;
}

}  // namespace pfdrive::planner::lanes
