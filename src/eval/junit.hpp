#pragma once
// JUnit XML for CI reporters (GitLab, Jenkins, GitHub test-report actions): one <testcase> per run,
// <failure> for a run that missed its expectations, <error> for one that crashed or could not run.
// The common schema: testsuites > testsuite > (properties?, testcase*), testcase > (failure | error)?,
// system-out?.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pfdrive::eval {

// What CI needs to know of one finished (or failed) run.
struct RunReport {
  std::string scenario;  // the scenario's name (file stem): the test case's classname
  std::string planner;
  std::string seed;     // as text: a run that could not start may not know its seed
  double wall_s = 0.0;  // the run's wall-clock seconds
  int exit_code = -1;   // of `pfdrive run`; -1 when it did not exit normally
  int signal = 0;       // the signal that killed it, 0 when none
  bool has_metrics = false;
  std::string status;  // metrics.json status (ok, or why the run stopped)
  std::vector<std::string> expectations_failed;
  int collisions = 0;
  int collisions_ego_at_fault = 0;
  int road_departures = 0;
  double mean_speed_mps = 0.0;
  double min_ttc_s = 0.0;       // inf when never closing on a leader
  std::optional<double> score;  // metrics.json score in [0, 1], when the run has one
  std::string run_dir;          // where the run's outputs are
  std::string log_tail;         // for an error: the last lines of the run's stderr (or message)
};

struct JunitCase {
  enum class Result { passed, failure, error };
  std::string classname;
  std::string name;
  double time_s = 0.0;
  Result result = Result::passed;
  std::string message;     // failure/error message attribute (one line)
  std::string type;        // failure/error type attribute
  std::string details;     // failure/error text
  std::string system_out;  // the run's key figures and where its outputs are
};

struct JunitSuite {
  std::string name;  // e.g. "pfdrive bench"
  std::vector<JunitCase> cases;
  std::vector<std::pair<std::string, std::string>> properties;  // <properties> of the suite
};

// The rule that turns a run into a test case: exit 0 passed; exit 1 with metrics a failure carrying the
// missed expectations and the key figures; anything else (exit 2/3, killed, no metrics) an error carrying
// the log tail.
JunitCase junitCase(const RunReport& r);

// The document: <testsuites> with one <testsuite>, counts and total time on both.
std::string junitXml(const JunitSuite& suite);
// Writes it (creating the parent directory). Throws InputError naming the file when it cannot.
void writeJunit(const std::filesystem::path& file, const JunitSuite& suite);

// Text made safe for XML 1.0 element content or attribute values: & < > " ' escaped, in attributes also
// tab, newline and carriage return (as character references, which attribute normalisation keeps); bytes
// that are not valid UTF-8 and characters XML 1.0 forbids (control characters other than tab, newline,
// carriage return; U+FFFE, U+FFFF) become U+FFFD.
std::string xmlEscape(std::string_view text, bool attribute);

// The last `lines` lines of a text file; empty when it cannot be read.
std::string fileTail(const std::filesystem::path& file, int lines);

}  // namespace pfdrive::eval
