// Linked into every executable of a sanitized build (PFDRIVE_SANITIZE): the sanitizers' options and the
// leak suppressions, built in, so that ctest, a pfdrive process started by a test and a developer's shell
// all run with the same ones. Environment variables (ASAN_OPTIONS, ...) still override them.
extern "C" {

// A UBSan finding stops the process like an ASan one.
const char* __asan_default_options() { return "detect_leaks=1"; }
const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }
// No table of the suppressed leaks at exit: after a net SUMO refused (its suppressed leaks below) it would
// be printed after pfdrive's own error line, which must stay the last one.
const char* __lsan_default_options() { return "print_suppressions=0"; }

// Allocations the dependencies never free, reached through their own code paths.
const char* __lsan_default_suppressions() {
  return
      // OMPL 1.5.2: SST's witness states and controls (SST::findClosestWitness) are not freed by
      // SST::freeMemory. OMPL is built without frame pointers, so the fast unwinder sees no further than
      // OMPL's allocator: every leak of OMPL's own allocations is suppressed (ours are still checked).
      // Full unwinding (fast_unwind_on_malloc=0) would name the frame but makes the suite 5x slower.
      "leak:libompl.so\n"
      // SUMO's XML reading (Xerces-C with ICU converters) keeps its parser state until exit.
      "leak:libxerces-c\n"
      "leak:libicuuc\n"
      // SUMO 1.15: a net that fails to load leaves the edge being parsed behind.
      "leak:NLEdgeControlBuilder::beginEdgeParsing\n";
}

}  // extern "C"
