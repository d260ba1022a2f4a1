#pragma once
// The BLAS and LAPACK that MUMPS and Ipopt call in this process (every NMPC solve goes through them).
//
// Debian's alternatives may point libblas.so.3 and liblapack.so.3 at OpenBLAS, BLIS or MKL. Their kernels
// round differently from Netlib's reference libraries, and from CPU to CPU, so a deterministic run gives
// another machine's bytes only when both run the reference ones. pfdrive's executables load those from their
// own directories before any alternative (src/CMakeLists.txt); `linearAlgebraLibraries` says what was loaded.
#include <string>

namespace pfdrive::control {

struct LinearAlgebraLibraries {
  std::string blas;            // the file that defines dgemm_ ("" when none is loaded)
  std::string lapack;          // the file that defines dsytrf_ ("" when none is loaded)
  bool reference = false;      // both are the reference libraries this build was linked with
  std::string reference_blas;  // the pinned files ("" when the build found none)
  std::string reference_lapack;
};

LinearAlgebraLibraries linearAlgebraLibraries();

}  // namespace pfdrive::control
