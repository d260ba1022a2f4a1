#pragma once
// Ipopt's calls of MUMPS (the linear solver of every NMPC solve), as this executable takes them.
//
// Ipopt 3.11 re-initialises its linear solver at every ReOptimizeTNLP, and so asks MUMPS for a new analysis
// (JOB=1: ordering and symbolic factorisation) at every solve, of a matrix whose structure never changes: about
// 15 % of a warm solve. mumps_calls.cpp defines `dmumps_c` in the executable, which takes the place of
// libdmumps's for Ipopt's calls (the link exports it, src/CMakeLists.txt), and passes every call on to
// libdmumps's, except an analysis that would repeat the last one of the same MUMPS instance: the same order,
// the same entries' rows and columns, the same controls, and controls under which the analysis reads no
// values (no value-based permutation or scaling, no user ordering, no Schur complement). That call returns
// what the last analysis returned (INFO, INFOG, RINFO, RINFOG), and the instance goes on with the analysis it
// holds, which is the one MUMPS would compute again: MUMPS documents repeated factorisations after one
// analysis. Built when CMake finds the dmumps_c.h of the MUMPS that Ipopt links (PFDRIVE_MUMPS_REUSE_ANALYSIS).
//
// It also sets, in every new instance, how far MUMPS's analysis amalgamates the elimination tree: KEEP(1),
// NEMIN: a node is merged into its parent while both eliminate fewer than NEMIN variables. With MUMPS's own
// value, 5, the tracker's KKT matrix (120 x 120 at N = 10) gives a tree of 69 nodes of one or two pivots
// each, and a factorisation is mostly MUMPS's work per node. At 10 the tree has 47 nodes and a warm solve is
// faster at every horizon measured; from 14 on the fronts grow dense and slower (README, "NMPC tracker").
#include <cstdint>

namespace pfdrive::control::mumps {

// Process-wide counts of analyses, since the start.
struct AnalysisCounts {
  std::int64_t run = 0;     // passed on to MUMPS
  std::int64_t reused = 0;  // answered with the instance's last analysis
  int last_tree_nodes = 0;  // KEEP(28): the nodes of the elimination tree the last analysis run built
};

// NEMIN of the instances started from now on (KEEP(1)); 0 leaves MUMPS's own.
constexpr int kNodeAmalgamation = 10;

// True when this build interposes dmumps_c (else the functions below count nothing and switch nothing).
bool analysisReuseBuilt();
AnalysisCounts analysisCounts();
// On by default. Off, every analysis is passed on: tests compare both ways bit for bit.
void setAnalysisReuse(bool on);
void setNodeAmalgamation(int nemin);

}  // namespace pfdrive::control::mumps
