#include "control/mumps_calls.hpp"

#include <cstdint>

#if defined(PFDRIVE_MUMPS_REUSE_ANALYSIS)
#include <dlfcn.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <unordered_map>
#include <vector>

#include <dmumps_c.h>
#endif

// MUMPS 5.5 computes at the end of every analysis, factorisation and solve how large a file would be that saved
// the instance (JOB=7), walking its whole structure with string compares: about 15 % of a warm solve here. Ipopt
// never saves an instance, and the sizes (KEEP8(55:58), RINFO(7:8), RINFOG(17:18)) are read by nothing else. This
// executable's definition takes the place of the library's (libdmumps calls it through its PLT; the link exports
// it, src/CMakeLists.txt) and reports a size of 0. Only built against MUMPS 5.5, whose routine takes (id,
// TOTAL_FILE_SIZE, TOTAL_STRUC_SIZE).
#if defined(PFDRIVE_MUMPS_NO_SAVE_SIZE)
extern "C" void __dmumps_save_restore_MOD_dmumps_compute_memory_save(void* /*id*/, std::int64_t* total_file_size,
                                                                     std::int64_t* total_struc_size) {
  *total_file_size = 0;
  *total_struc_size = 0;
}
#endif

#if defined(PFDRIVE_MUMPS_REUSE_ANALYSIS)
namespace pfdrive::control::mumps {
namespace {

constexpr MUMPS_INT kJobInit = -1;
constexpr MUMPS_INT kJobEnd = -2;
constexpr MUMPS_INT kJobAnalysis = 1;
constexpr MUMPS_INT kJobFactorisation = 2;
constexpr MUMPS_INT kJobSolve = 3;
constexpr MUMPS_INT kJobAnalyseAndFactorise = 4;
constexpr MUMPS_INT kJobFactoriseAndSolve = 5;
constexpr MUMPS_INT kJobAll = 6;
// KEEP(1) and KEEP(28), 0-based: NEMIN, the analysis's amalgamation of the elimination tree, and the number
// of nodes of the tree the analysis built.
constexpr int kKeepNemin = 0;
constexpr int kKeepTreeNodes = 27;

template <class T, std::size_t K>
std::vector<T> copyOf(const T (&a)[K]) {
  return std::vector<T>(a, a + K);
}
template <class T, std::size_t K>
void restore(T (&a)[K], const std::vector<T>& from) {
  std::copy(from.begin(), from.end(), a);
}
template <class T, std::size_t K>
bool same(const std::vector<T>& v, const T (&a)[K]) {
  return std::memcmp(v.data(), a, sizeof(a)) == 0;
}

// ICNTL(k), numbered as in MUMPS's guide.
MUMPS_INT icntl(const DMUMPS_STRUC_C& id, int k) { return id.icntl[k - 1]; }

// The assembled entries' count: NNZ when it is set, else NZ (MUMPS 5.5 guide, "NNZ is used if nonzero").
std::int64_t entryCount(const DMUMPS_STRUC_C& id) { return id.nnz != 0 ? id.nnz : id.nz; }

// An analysis that reads only the order, the entries' rows and columns, and the controls: centralised assembled
// entry (ICNTL(5) = 0, ICNTL(18) = 0), no value-based column permutation (ICNTL(6) = 0), no ordering given by
// the caller (ICNTL(7) != 1), no scaling computed at analysis (ICNTL(8) != -2, != 77 automatic), the ordering
// of the uncompressed graph (ICNTL(12) in {0, 1}), no Schur complement (ICNTL(19) = 0).
bool structureOnly(const DMUMPS_STRUC_C& id) {
  return icntl(id, 5) == 0 && icntl(id, 18) == 0 && icntl(id, 6) == 0 && icntl(id, 7) != 1 && icntl(id, 8) != -2 &&
         icntl(id, 8) != 77 && (icntl(id, 12) == 0 || icntl(id, 12) == 1) && icntl(id, 19) == 0 && id.n > 0 &&
         entryCount(id) > 0 && id.irn != nullptr && id.jcn != nullptr;
}

// What one analysis read and what it returned.
struct Analysis {
  MUMPS_INT sym = 0, par = 0, n = 0, nz = 0;
  MUMPS_INT8 nnz = 0;
  MUMPS_INT nemin = 0;
  std::vector<MUMPS_INT> irn, jcn, icntl, info, infog;
  std::vector<DMUMPS_REAL> cntl, rinfo, rinfog;

  explicit Analysis(const DMUMPS_STRUC_C& id)
      : sym(id.sym),
        par(id.par),
        n(id.n),
        nz(id.nz),
        nnz(id.nnz),
        nemin(id.keep[kKeepNemin]),
        irn(id.irn, id.irn + entryCount(id)),
        jcn(id.jcn, id.jcn + entryCount(id)),
        icntl(copyOf(id.icntl)),
        info(copyOf(id.info)),
        infog(copyOf(id.infog)),
        cntl(copyOf(id.cntl)),
        rinfo(copyOf(id.rinfo)),
        rinfog(copyOf(id.rinfog)) {}

  // Would an analysis of `id` read what this one read?
  bool repeatedBy(const DMUMPS_STRUC_C& id) const {
    if (id.sym != sym || id.par != par || id.n != n || id.nz != nz || id.nnz != nnz) return false;
    if (id.keep[kKeepNemin] != nemin) return false;
    const auto count = static_cast<std::size_t>(entryCount(id));
    return count == irn.size() && std::equal(irn.begin(), irn.end(), id.irn) &&
           std::equal(jcn.begin(), jcn.end(), id.jcn) && same(icntl, id.icntl) && same(cntl, id.cntl);
  }
  void returnTo(DMUMPS_STRUC_C& id) const {
    restore(id.info, info);
    restore(id.infog, infog);
    restore(id.rinfo, rinfo);
    restore(id.rinfog, rinfog);
  }
};

struct Instance {
  bool layout_known = false;  // JOB=-1 reported the version of the header this file was built with
  std::unique_ptr<Analysis> last;
};

struct Registry {
  std::mutex mutex;
  std::unordered_map<const DMUMPS_STRUC_C*, Instance> instances;
  std::atomic<bool> reuse{true};
  std::atomic<int> nemin{kNodeAmalgamation};
  std::atomic<int> last_tree_nodes{0};
  std::atomic<std::int64_t> run{0};
  std::atomic<std::int64_t> reused{0};
};

// Never destroyed: an instance may end during the process's exit.
Registry& registry() {
  static auto* r = new Registry;
  return *r;
}

using DmumpsC = void (*)(DMUMPS_STRUC_C*);

// libdmumps's own dmumps_c, the next definition after this executable's.
DmumpsC libraryDmumpsC() {
  static const auto f = reinterpret_cast<DmumpsC>(dlsym(RTLD_NEXT, "dmumps_c"));
  if (f == nullptr) {
    std::fputs("pfdrive: libdmumps's dmumps_c is not loaded\n", stderr);
    std::abort();
  }
  return f;
}

bool answeredWithLastAnalysis(Registry& r, DMUMPS_STRUC_C& id) {
  if (!r.reuse.load(std::memory_order_relaxed)) return false;
  const std::lock_guard lock(r.mutex);
  const auto it = r.instances.find(&id);
  if (it == r.instances.end() || !it->second.last || !structureOnly(id) || !it->second.last->repeatedBy(id)) {
    return false;
  }
  it->second.last->returnTo(id);
  r.reused.fetch_add(1, std::memory_order_relaxed);
  return true;
}

void afterCall(Registry& r, DMUMPS_STRUC_C& id, MUMPS_INT job) {
  // Factorisations and solves keep the analysis; any other job may change it.
  if (job == kJobFactorisation || job == kJobSolve || job == kJobFactoriseAndSolve) return;
  const std::lock_guard lock(r.mutex);
  if (job == kJobEnd) {
    r.instances.erase(&id);
    return;
  }
  Instance& in = r.instances[&id];
  if (job == kJobInit) {
    in = Instance{};
    in.layout_known = std::strncmp(id.version_number, MUMPS_VERSION, sizeof(id.version_number)) == 0;
    const int nemin = r.nemin.load(std::memory_order_relaxed);
    if (in.layout_known && id.info[0] == 0 && nemin > 0) id.keep[kKeepNemin] = nemin;
    return;
  }
  if (job == kJobAnalysis || job == kJobAnalyseAndFactorise || job == kJobAll) {
    r.run.fetch_add(1, std::memory_order_relaxed);
    if (in.layout_known && id.info[0] == 0) r.last_tree_nodes.store(id.keep[kKeepTreeNodes], std::memory_order_relaxed);
  }
  const bool keep = job == kJobAnalysis && in.layout_known && id.info[0] == 0 && structureOnly(id);
  in.last = keep ? std::make_unique<Analysis>(id) : nullptr;
}

}  // namespace

bool analysisReuseBuilt() { return true; }

AnalysisCounts analysisCounts() {
  const Registry& r = registry();
  return {r.run.load(), r.reused.load(), r.last_tree_nodes.load()};
}

void setNodeAmalgamation(int nemin) { registry().nemin.store(std::max(nemin, 0)); }

void setAnalysisReuse(bool on) { registry().reuse.store(on); }

}  // namespace pfdrive::control::mumps

// Every call of libdmumps's C interface in this process (Ipopt's), passed on to libdmumps except a repeated
// analysis (mumps_calls.hpp).
extern "C" void dmumps_c(DMUMPS_STRUC_C* id) {
  using namespace pfdrive::control::mumps;
  Registry& r = registry();
  const MUMPS_INT job = id->job;
  if (job == kJobAnalysis && answeredWithLastAnalysis(r, *id)) return;
  if (job == kJobEnd) afterCall(r, *id, job);  // before: the call frees the instance
  libraryDmumpsC()(id);
  if (job != kJobEnd) afterCall(r, *id, job);
}

#else

namespace pfdrive::control::mumps {
bool analysisReuseBuilt() { return false; }
AnalysisCounts analysisCounts() { return {}; }
void setAnalysisReuse(bool /*on*/) {}
void setNodeAmalgamation(int /*nemin*/) {}
}  // namespace pfdrive::control::mumps

#endif
