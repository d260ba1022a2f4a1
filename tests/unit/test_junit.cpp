// The JUnit writer: which runs are failures and errors, the counts, and XML escaping.
#include "eval/junit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "support/test_dirs.hpp"

namespace pfdrive::eval {
namespace {

using Result = JunitCase::Result;

RunReport ranReport(int exit_code) {
  RunReport r;
  r.scenario = "cut_in";
  r.planner = "pf";
  r.seed = "3";
  r.wall_s = 7.25;
  r.exit_code = exit_code;
  r.has_metrics = true;
  r.status = "ok";
  r.collisions = 1;
  r.collisions_ego_at_fault = 1;
  r.mean_speed_mps = 12.345;
  r.min_ttc_s = std::numeric_limits<double>::infinity();
  r.run_dir = "bench/runs/cut_in__pf__seed3";
  return r;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Junit, ARunThatMetItsExpectationsPasses) {
  const JunitCase c = junitCase(ranReport(0));
  EXPECT_EQ(c.result, Result::passed);
  EXPECT_EQ(c.classname, "cut_in");
  EXPECT_EQ(c.name, "pf seed 3");
  EXPECT_DOUBLE_EQ(c.time_s, 7.25);
  EXPECT_NE(c.system_out.find("collisions: 1 (ego at fault: 1)"), std::string::npos) << c.system_out;
}

TEST(Junit, AMissedExpectationIsAFailureWithTheMissedOnesAndTheFigures) {
  RunReport r = ranReport(1);
  r.expectations_failed = {"no_collision: 1 collision", "min_mean_speed_mps: 12.35 < 13"};
  r.road_departures = 2;
  r.min_ttc_s = 0.84;
  r.score = 0.4567;
  const JunitCase c = junitCase(r);
  EXPECT_EQ(c.result, Result::failure);
  EXPECT_EQ(c.message, "missed: no_collision: 1 collision; min_mean_speed_mps: 12.35 < 13");
  for (const char* s : {"  no_collision: 1 collision\n", "collisions: 1 (ego at fault: 1)", "road departures: 2",
                        "mean speed: 12.35 m/s", "min TTC: 0.84 s", "score: 0.457", "bench/runs/cut_in__pf__seed3"}) {
    EXPECT_NE(c.details.find(s), std::string::npos) << s << " in\n" << c.details;
  }
}

TEST(Junit, NoScoreNoScoreLineAndNoTtcSaysNone) {
  RunReport r = ranReport(1);
  const JunitCase c = junitCase(r);
  EXPECT_EQ(c.details.find("score"), std::string::npos);
  EXPECT_NE(c.details.find("min TTC: none"), std::string::npos);
  EXPECT_EQ(c.message, "missed: an expectation");
  r.status = "the ego stood still for 60 s";
  EXPECT_EQ(junitCase(r).message, "missed: stopped early: the ego stood still for 60 s");
}

TEST(Junit, SimulatorFailureKilledRunAndMissingMetricsAreErrorsWithTheLogTail) {
  RunReport sim = ranReport(3);
  sim.status = "SUMO no longer has the ego at t = 3.00 s";
  sim.log_tail = "last lines of stderr.txt:\npfdrive: simulator error: boom\n";
  const JunitCase a = junitCase(sim);
  EXPECT_EQ(a.result, Result::error);
  EXPECT_EQ(a.message, "exit code 3 (the simulator failed): SUMO no longer has the ego at t = 3.00 s");
  EXPECT_NE(a.details.find("pfdrive: simulator error: boom"), std::string::npos);

  RunReport killed = ranReport(-1);
  killed.signal = 9;
  killed.has_metrics = false;
  const JunitCase b = junitCase(killed);
  EXPECT_EQ(b.result, Result::error);
  EXPECT_EQ(b.type, "killed");
  EXPECT_EQ(b.message, "killed by signal 9; no metrics.json");

  RunReport no_metrics = ranReport(0);  // exit 0 but nothing written: it did not run
  no_metrics.has_metrics = false;
  EXPECT_EQ(junitCase(no_metrics).result, Result::error);
}

TEST(Junit, CountsAndTimeOnSuiteAndSuites) {
  JunitSuite s;
  s.name = "pfdrive bench";
  s.cases.push_back(junitCase(ranReport(0)));
  s.cases.push_back(junitCase(ranReport(1)));
  s.cases.push_back(junitCase(ranReport(3)));
  s.cases.push_back(junitCase(ranReport(0)));
  const std::string x = junitXml(s);
  // 4 runs of 7.25 s: 29.000 s.
  EXPECT_NE(x.find("<testsuites name=\"pfdrive bench\" tests=\"4\" failures=\"1\" errors=\"1\" time=\"29.000\">"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<testsuite name=\"pfdrive bench\" tests=\"4\" failures=\"1\" errors=\"1\" skipped=\"0\" "
                   "time=\"29.000\">"),
            std::string::npos)
      << x;
  EXPECT_EQ(count(x, "<testcase "), 4u);
  EXPECT_EQ(count(x, "<failure "), 1u);
  EXPECT_EQ(count(x, "<error "), 1u);
  EXPECT_NE(x.find("<testcase classname=\"cut_in\" name=\"pf seed 3\" time=\"7.250\">"), std::string::npos);
  EXPECT_EQ(x.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n", 0), 0u);
  EXPECT_EQ(x.find("<properties>"), std::string::npos);  // only when there are some
}

TEST(Junit, EmptySuiteIsStillADocument) {
  const std::string x = junitXml({"pfdrive sweep", {}, {{"min_score", "0.5"}}});
  EXPECT_NE(x.find("tests=\"0\" failures=\"0\" errors=\"0\""), std::string::npos) << x;
  EXPECT_NE(x.find("<property name=\"min_score\" value=\"0.5\"/>"), std::string::npos) << x;
  EXPECT_NE(x.find("</testsuite>\n</testsuites>\n"), std::string::npos);
}

TEST(Junit, EscapesMarkupInElementsAndAttributes) {
  EXPECT_EQ(xmlEscape("a<b && c>\"d\" 'e'", false), "a&lt;b &amp;&amp; c&gt;\"d\" 'e'");
  EXPECT_EQ(xmlEscape("a<b && c>\"d\" 'e'", true), "a&lt;b &amp;&amp; c&gt;&quot;d&quot; &apos;e&apos;");
  // Whitespace survives attribute normalisation only as character references; CR everywhere.
  EXPECT_EQ(xmlEscape("1\t2\n3\r4", true), "1&#9;2&#10;3&#13;4");
  EXPECT_EQ(xmlEscape("1\t2\n3\r4", false), "1\t2\n3&#13;4");
}

TEST(Junit, ControlCharactersAndBrokenUtf8BecomeReplacementCharacters) {
  const std::string fffd = "\xEF\xBF\xBD";
  // ANSI colour (ESC), NUL, bell: not allowed in XML 1.0, not even as references.
  EXPECT_EQ(xmlEscape(std::string("\x1b[31mred\x1b[0m", 12), false), fffd + "[31mred" + fffd + "[0m");
  EXPECT_EQ(xmlEscape(std::string("a\0b\x07", 4), false), "a" + fffd + "b" + fffd);
  // Valid multi-byte UTF-8 is kept: ± (2 bytes), → (3 bytes), 😀 (4 bytes).
  EXPECT_EQ(xmlEscape("± → \xF0\x9F\x98\x80", false), "± → \xF0\x9F\x98\x80");
  // A lone continuation byte, a Latin-1 byte, a truncated sequence, an overlong '<', a surrogate, U+FFFF.
  EXPECT_EQ(xmlEscape("\x80", false), fffd);
  EXPECT_EQ(xmlEscape("caf\xE9", false), "caf" + fffd);
  EXPECT_EQ(xmlEscape("\xE2\x86", false), fffd + fffd);
  EXPECT_EQ(xmlEscape("\xC0\xBC", false), fffd + fffd);
  EXPECT_EQ(xmlEscape("\xED\xA0\x80", false), fffd + fffd + fffd);
  EXPECT_EQ(xmlEscape("\xEF\xBF\xBF", false), fffd);
}

TEST(Junit, EscapingReachesEveryFieldOfTheDocument) {
  RunReport r = ranReport(3);
  r.scenario = "a&b";
  r.planner = "p<1>";
  r.status = "bad \"quote\"";
  r.log_tail = std::string("\x1b[1mboom\x1b[0m ]]> end\n");
  const std::string x = junitXml({"suite's", {junitCase(r)}, {}});
  EXPECT_NE(x.find("classname=\"a&amp;b\" name=\"p&lt;1&gt; seed 3\""), std::string::npos) << x;
  EXPECT_NE(x.find("name=\"suite&apos;s\""), std::string::npos) << x;
  EXPECT_NE(x.find("bad &quot;quote&quot;"), std::string::npos) << x;
  EXPECT_NE(x.find("]]&gt; end"), std::string::npos) << x;
  EXPECT_EQ(x.find('\x1b'), std::string::npos);
}

TEST(Junit, FileTailKeepsTheLastLines) {
  const auto file = pfdrive::test::freshPath("junit_tail.txt");
  {
    std::ofstream out(file);
    for (int i = 1; i <= 100; ++i) out << "line " << i << "\n";
  }
  const std::string tail = fileTail(file, 40);
  EXPECT_EQ(tail.rfind("line 61\n", 0), 0u) << tail;
  EXPECT_EQ(tail.substr(tail.size() - 9), "line 100\n");
  EXPECT_EQ(fileTail(file.string() + ".absent", 40), "");
  std::filesystem::remove(file);
}

TEST(Junit, WriteJunitCreatesTheDirectoryAndRefusesAnUnwritablePath) {
  const auto dir = pfdrive::test::freshPath("junit_write");
  writeJunit(dir / "sub/junit.xml", {"pfdrive run", {junitCase(ranReport(0))}, {}});
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "sub/junit.xml"));
  EXPECT_THROW(writeJunit(dir / "sub/junit.xml/inside", {"x", {}, {}}), std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pfdrive::eval
