#include "control/blas_libraries.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <system_error>

namespace pfdrive::control {
namespace {

// The canonical path of the loaded file that defines `symbol` in the process's global scope, or "".
std::string definingFile(const char* symbol) {
  void* address = dlsym(RTLD_DEFAULT, symbol);
  Dl_info info{};
  if (address == nullptr || dladdr(address, &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::canonical(info.dli_fname, ec);
  return ec ? std::string(info.dli_fname) : canonical.string();
}

std::string canonicalOrEmpty(const char* path) {
  if (path == nullptr || *path == '\0') return {};
  std::error_code ec;
  const std::filesystem::path canonical = std::filesystem::canonical(path, ec);
  return ec ? std::string() : canonical.string();
}

}  // namespace

LinearAlgebraLibraries linearAlgebraLibraries() {
  LinearAlgebraLibraries libs;
  libs.blas = definingFile("dgemm_");
  libs.lapack = definingFile("dsytrf_");
#if defined(PFDRIVE_REFERENCE_BLAS) && defined(PFDRIVE_REFERENCE_LAPACK)
  libs.reference_blas = canonicalOrEmpty(PFDRIVE_REFERENCE_BLAS);
  libs.reference_lapack = canonicalOrEmpty(PFDRIVE_REFERENCE_LAPACK);
#endif
  libs.reference = !libs.reference_blas.empty() && libs.blas == libs.reference_blas && !libs.reference_lapack.empty() &&
                   libs.lapack == libs.reference_lapack;
  return libs;
}

}  // namespace pfdrive::control
