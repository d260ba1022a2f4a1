#include "planner/pf/pf_lanes.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace pfdrive::planner::lanes {

namespace {
bool cpuHasAvx2() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}
// What the AVX-512 build uses (xsimd::avx512bw): F, CD, DQ and BW.
bool cpuHasAvx512() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512cd") &&
         __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512bw");
#else
  return false;
#endif
}

const LaneKernels* byName(PfArithmetic a) {
  switch (a) {
    case PfArithmetic::kScalar:
      return &scalarLaneKernels();
    case PfArithmetic::kSse2:
      return sse2LaneKernels();
    case PfArithmetic::kAvx2:
      return cpuHasAvx2() ? avx2LaneKernels() : nullptr;
    case PfArithmetic::kAvx512:
      return cpuHasAvx512() ? avx512LaneKernels() : nullptr;
    case PfArithmetic::kSimd:
      break;
  }
  return nullptr;
}

// The kernels PFDRIVE_SIMD names: null when it is unset or empty, or when it names none this build and CPU
// run (then `problem` says why).
const LaneKernels* fromEnvironment(std::string* problem) {
  const char* env = std::getenv("PFDRIVE_SIMD");
  if (env == nullptr || *env == '\0') return nullptr;
  const std::string name(env);
  const LaneKernels* k = name == "scalar"   ? byName(PfArithmetic::kScalar)
                         : name == "sse2"   ? byName(PfArithmetic::kSse2)
                         : name == "avx2"   ? byName(PfArithmetic::kAvx2)
                         : name == "avx512" ? byName(PfArithmetic::kAvx512)
                                            : nullptr;
  if (k == nullptr) {
    *problem = name == "scalar" || name == "sse2" || name == "avx2" || name == "avx512"
                   ? "PFDRIVE_SIMD: this build or CPU has no " + name
                   : "PFDRIVE_SIMD: '" + name + "' is none of scalar, sse2, avx2, avx512";
  }
  return k;
}

// kSimd: PFDRIVE_SIMD if set, else the widest build the CPU runs.
const LaneKernels& simdKernels() {
  static const LaneKernels* const chosen = [] {
    std::string problem;
    if (const LaneKernels* k = fromEnvironment(&problem)) return k;
    if (!problem.empty()) throw std::invalid_argument(problem);
    if (const LaneKernels* k = byName(PfArithmetic::kAvx512)) return k;
    if (const LaneKernels* k = byName(PfArithmetic::kAvx2)) return k;
    if (const LaneKernels* k = byName(PfArithmetic::kSse2)) return k;
    return &scalarLaneKernels();
  }();
  return *chosen;
}
}  // namespace

const LaneKernels& laneKernels(PfArithmetic a) {
  if (a == PfArithmetic::kSimd) return simdKernels();
  const LaneKernels* k = byName(a);
  if (k == nullptr) throw std::invalid_argument("PF arithmetic: this build or CPU has no such instruction set");
  return *k;
}

std::string simdEnvironmentProblem() {
  std::string problem;
  fromEnvironment(&problem);
  return problem;
}

bool arithmeticAvailable(PfArithmetic a) { return a == PfArithmetic::kSimd || byName(a) != nullptr; }

#if !defined(__x86_64__)
const LaneKernels* sse2LaneKernels() { return nullptr; }
const LaneKernels* avx2LaneKernels() { return nullptr; }
const LaneKernels* avx512LaneKernels() { return nullptr; }
#endif

}  // namespace pfdrive::planner::lanes
