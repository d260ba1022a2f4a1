// Algorithm 2's data-parallel stages in AVX-512 batches of 8 (F, CD, DQ and BW). Built with -mavx512* and
// -ffp-contract=off, so that nothing fuses a multiply-add (see pf_lanes.hpp; xsimd 8 has no fused multiply-add
// of its own for AVX-512), and called only where the CPU has them (pf_lanes.cpp).
// xsimd's reduction of large trigonometric arguments is an inline function of no instruction set: renamed in
// this build, its AVX-512 copy cannot stand in for the SSE2 build's at link time.
#define __kernel_rem_pio2 pfdrive_avx512_kernel_rem_pio2
#define __ieee754_rem_pio2 pfdrive_avx512_ieee754_rem_pio2
#include "planner/pf/pf_lanes_impl.hpp"

namespace pfdrive::planner::lanes {

const LaneKernels* avx512LaneKernels() {
  static const LaneKernels kernels = makeLaneKernels<xsimd::batch<double, xsimd::avx512bw>>("avx512");
  return &kernels;
}

}  // namespace pfdrive::planner::lanes
