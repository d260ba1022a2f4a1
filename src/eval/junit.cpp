#include "eval/junit.hpp"

#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>

#include "common/errors.hpp"
#include "eval/metrics.hpp"

namespace pfdrive::eval {

namespace {

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) v = 0.0;
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", digits, v);
  return buf;
}

// The run's key figures, one per line.
std::string figures(const RunReport& r) {
  std::string s;
  s += "collisions: " + std::to_string(r.collisions) + " (ego at fault: " + std::to_string(r.collisions_ego_at_fault) +
       ")\n";
  s += "road departures: " + std::to_string(r.road_departures) + "\n";
  s += "mean speed: " + fixed(r.mean_speed_mps, 2) + " m/s\n";
  s += "min TTC: " + (std::isfinite(r.min_ttc_s) ? fixed(r.min_ttc_s, 2) + " s" : std::string("none")) + "\n";
  if (r.score) s += "score: " + fixed(*r.score, 3) + "\n";
  if (!r.status.empty()) s += "status: " + r.status + "\n";
  if (!r.run_dir.empty()) s += "outputs: " + r.run_dir + "\n";
  return s;
}

// Why a run is an error, in one line.
std::string errorMessage(const RunReport& r) {
  std::string m;
  if (r.signal != 0) {
    m = "killed by signal " + std::to_string(r.signal);
  } else if (r.exit_code < 0) {
    m = "did not exit normally";
  } else {
    m = "exit code " + std::to_string(r.exit_code);
    if (r.exit_code == 2) m += " (bad input)";
    if (r.exit_code == 3) m += " (the simulator failed)";
  }
  if (!r.has_metrics) m += "; no metrics.json";
  if (r.has_metrics && !r.status.empty() && !succeeded(r.status)) m += ": " + r.status;
  return m;
}

// Decodes one UTF-8 sequence at text[i]; returns the code point (or -1 when invalid) and advances i.
long decodeUtf8(std::string_view text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  int extra = 0;
  long cp = 0;
  if (b0 < 0x80) {
    ++i;
    return b0;
  } else if (b0 >= 0xC2 && b0 <= 0xDF) {
    extra = 1;
    cp = b0 & 0x1F;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    extra = 2;
    cp = b0 & 0x0F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    extra = 3;
    cp = b0 & 0x07;
  } else {
    ++i;
    return -1;
  }
  if (i + static_cast<std::size_t>(extra) >= text.size()) {  // truncated sequence
    ++i;
    return -1;
  }
  for (int k = 1; k <= extra; ++k) {
    const unsigned char b = byte(i + static_cast<std::size_t>(k));
    if ((b & 0xC0) != 0x80) {
      ++i;
      return -1;
    }
    cp = (cp << 6) | (b & 0x3F);
  }
  // Overlong forms, surrogates and code points beyond U+10FFFF are not UTF-8.
  static constexpr long kMin[] = {0, 0x80, 0x800, 0x10000};
  if (cp < kMin[extra] || (cp >= 0xD800 && cp <= 0xDFFF) || cp > 0x10FFFF) {
    ++i;
    return -1;
  }
  i += static_cast<std::size_t>(extra) + 1;
  return cp;
}

bool allowedInXml(long cp) {
  return cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) || (cp >= 0xE000 && cp <= 0xFFFD) ||
         (cp >= 0x10000 && cp <= 0x10FFFF);
}

std::string attr(const char* name, const std::string& value) {
  return std::string(" ") + name + "=\"" + xmlEscape(value, true) + "\"";
}

}  // namespace

std::string xmlEscape(std::string_view text, bool attribute) {
  static constexpr const char* kReplacement = "\xEF\xBF\xBD";  // U+FFFD
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t start = i;
    const long cp = decodeUtf8(text, i);
    if (cp < 0 || !allowedInXml(cp)) {
      out += kReplacement;
      continue;
    }
    switch (cp) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += attribute ? "&quot;" : "\"";
        break;
      case '\'':
        out += attribute ? "&apos;" : "'";
        break;
      case '\t':
        out += attribute ? "&#9;" : "\t";
        break;
      case '\n':
        out += attribute ? "&#10;" : "\n";
        break;
      case '\r':
        out += "&#13;";
        break;  // a literal CR would be read back as a newline
      default:
        out.append(text.substr(start, i - start));
        break;
    }
  }
  return out;
}

JunitCase junitCase(const RunReport& r) {
  JunitCase c;
  c.classname = r.scenario;
  c.name = r.planner + " seed " + r.seed;
  c.time_s = std::isfinite(r.wall_s) && r.wall_s > 0.0 ? r.wall_s : 0.0;
  const bool ran = r.has_metrics && r.signal == 0 && (r.exit_code == 0 || r.exit_code == 1);
  if (!ran) {
    c.result = JunitCase::Result::error;
    c.type = r.signal != 0 ? "killed" : (r.exit_code == 2 ? "bad input" : "crashed");
    c.message = errorMessage(r);
    c.details = c.message + "\n";
    if (!r.log_tail.empty()) {
      c.details += "\n" + r.log_tail;
      if (r.log_tail.back() != '\n') c.details += "\n";
    }
    if (!r.run_dir.empty()) c.system_out = "outputs: " + r.run_dir + "\n";
    return c;
  }
  c.system_out = figures(r);
  if (r.exit_code == 1) {
    c.result = JunitCase::Result::failure;
    c.type = "expectations missed";
    std::string missed;
    for (const std::string& e : r.expectations_failed) missed += (missed.empty() ? "" : "; ") + e;
    // expectations_met also needs status ok: a run that stopped early misses without a named expectation.
    if (missed.empty()) {
      missed = r.status.empty() || succeeded(r.status) ? "an expectation" : "stopped early: " + r.status;
    }
    c.message = "missed: " + missed;
    c.details = "expectations missed:\n";
    for (const std::string& e : r.expectations_failed) c.details += "  " + e + "\n";
    c.details += figures(r);
  }
  return c;
}

std::string junitXml(const JunitSuite& suite) {
  int failures = 0, errors = 0;
  double time_s = 0.0;
  for (const JunitCase& c : suite.cases) {
    failures += c.result == JunitCase::Result::failure ? 1 : 0;
    errors += c.result == JunitCase::Result::error ? 1 : 0;
    time_s += c.time_s;
  }
  const std::string counts = attr("tests", std::to_string(suite.cases.size())) +
                             attr("failures", std::to_string(failures)) + attr("errors", std::to_string(errors));
  std::string x = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x += "<testsuites" + attr("name", suite.name) + counts + attr("time", fixed(time_s, 3)) + ">\n";
  x += "  <testsuite" + attr("name", suite.name) + counts + attr("skipped", "0") + attr("time", fixed(time_s, 3)) +
       ">\n";
  if (!suite.properties.empty()) {
    x += "    <properties>\n";
    for (const auto& [k, v] : suite.properties) x += "      <property" + attr("name", k) + attr("value", v) + "/>\n";
    x += "    </properties>\n";
  }
  for (const JunitCase& c : suite.cases) {
    x += "    <testcase" + attr("classname", c.classname) + attr("name", c.name) + attr("time", fixed(c.time_s, 3));
    if (c.result == JunitCase::Result::passed && c.system_out.empty()) {
      x += "/>\n";
      continue;
    }
    x += ">\n";
    if (c.result != JunitCase::Result::passed) {
      const char* tag = c.result == JunitCase::Result::failure ? "failure" : "error";
      x += std::string("      <") + tag + attr("message", c.message) + attr("type", c.type) + ">" +
           xmlEscape(c.details, false) + "</" + tag + ">\n";
    }
    if (!c.system_out.empty()) x += "      <system-out>" + xmlEscape(c.system_out, false) + "</system-out>\n";
    x += "    </testcase>\n";
  }
  x += "  </testsuite>\n</testsuites>\n";
  return x;
}

void writeJunit(const std::filesystem::path& file, const JunitSuite& suite) {
  std::error_code ec;
  if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
  std::ofstream out(file, std::ios::binary);
  out << junitXml(suite);
  out.close();
  if (!out) throw InputError(file.string() + ": --junit: cannot write the file");
}

std::string fileTail(const std::filesystem::path& file, int lines) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    last.push_back(std::move(line));
    if (static_cast<int>(last.size()) > lines) last.pop_front();
  }
  std::string s;
  for (const std::string& l : last) s += l + "\n";
  return s;
}

}  // namespace pfdrive::eval
