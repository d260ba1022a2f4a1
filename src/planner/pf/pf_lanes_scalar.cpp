// The scalar reference of Algorithm 2's data-parallel stages: one particle at a time, with <cmath>.
#include "planner/pf/pf_lanes_impl.hpp"

namespace pfdrive::planner::lanes {

const LaneKernels& scalarLaneKernels() {
  static const LaneKernels kernels = makeLaneKernels<double>("scalar");
  return kernels;
}

}  // namespace pfdrive::planner::lanes
