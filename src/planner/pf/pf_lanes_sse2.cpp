// Algorithm 2's data-parallel stages in SSE2 batches of 2 (every x86-64 CPU has SSE2).
#include "planner/pf/pf_lanes_impl.hpp"

namespace pfdrive::planner::lanes {

const LaneKernels* sse2LaneKernels() {
  static const LaneKernels kernels = makeLaneKernels<xsimd::batch<double, xsimd::sse2>>("sse2");
  return &kernels;
}

}  // namespace pfdrive::planner::lanes
