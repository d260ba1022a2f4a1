// Scenario YAML -> Scenario. Two helpers do all the checking: Field (one value and its key path; reads it
// as a number, integer, boolean, string, list or map, or throws) and MapField (a map checked against its
// table of keys). Below them, one short function per map of the schema: a table that names each key once
// with how it is read (number("length_m", Range, g.length_m), ...), then the checks between keys. The
// first error ends the load: a scenario is fixed by hand one message at a time, and later messages often
// follow from the first.
#include "scenario/loader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <optional>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>
#include <vector>

#include "common/errors.hpp"
#include "control/controllers.hpp"

namespace pfdrive::scenario {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;
// Sums of lengths read from decimal text (0.9 + 2.7 vs 3.6) must not fail on rounding.
constexpr double kLengthTolerance_m = 1e-9;

std::string formatNumber(double v) {
  std::ostringstream out;
  out << std::setprecision(15) << v;
  return out.str();
}

std::string joined(const std::vector<std::string_view>& words) {
  std::string out;
  for (const std::string_view w : words) {
    out += out.empty() ? "" : ", ";
    out += w;
  }
  return out;
}

bool contains(const std::vector<std::string_view>& words, std::string_view w) {
  return std::find(words.begin(), words.end(), w) != words.end();
}

// "<file>: <key path>: <what>", the one format of every error about a value.
std::string message(const std::string& display_name, const std::string& path, const std::string& what) {
  return display_name + ": " + (path.empty() ? "" : path + ": ") + what;
}

// The admissible values of a number, and what to say about one outside them. Built by chaining bounds:
// `Range::positive().atMost(20)`. A bound taken from another field carries its name, so the message reads
// "must be <= type.max_speed_mps (10)".
class Range {
 public:
  static Range any() { return Range{}; }
  static Range positive() { return any().above(0.0); }
  static Range nonNegative() { return any().atLeast(0.0); }

  Range above(double v, std::string name = {}) const { return with({v, ">", std::move(name)}); }
  Range atLeast(double v, std::string name = {}) const { return with({v, ">=", std::move(name)}); }
  Range below(double v, std::string name = {}) const { return with({v, "<", std::move(name)}); }
  Range atMost(double v, std::string name = {}) const { return with({v, "<=", std::move(name)}); }

  // What is wrong with `v` ("must be > 0"), or nothing when it is admissible.
  std::optional<std::string> violation(double v) const {
    for (const Bound& b : bounds_) {
      if (!b.admits(v)) {
        return "must be " + b.op + " " + (b.name.empty() ? "" : b.name + " (") + formatNumber(b.value) +
               (b.name.empty() ? "" : ")");
      }
    }
    return std::nullopt;
  }

 private:
  struct Bound {
    double value;
    std::string op;
    std::string name;

    bool admits(double v) const {
      if (op == ">") return v > value;
      if (op == ">=") return v >= value;
      if (op == "<") return v < value;
      return v <= value;
    }
  };

  Range with(Bound b) const {
    Range r = *this;
    r.bounds_.push_back(std::move(b));
    return r;
  }

  std::vector<Bound> bounds_;
};

// Text from the file as a message shows it. Printable ASCII stays as it is; any other character (non-ASCII,
// invisible, control) is written <U+XXXX>, so a Cyrillic о or a zero-width space in a misspelt key can be
// seen. Past kMaxShownChars characters the text is cut and its length given: a 200 KB value is no message.
constexpr std::size_t kMaxShownChars = 80;

struct Shown {
  std::string head;       // the first kMaxShownChars characters, escaped
  std::size_t chars = 0;  // characters in the whole text
  bool cut = false;
};

Shown escaped(std::string_view text) {
  Shown out;
  for (std::size_t i = 0; i < text.size(); ++out.chars) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t length = c < 0x80 ? 1 : c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 0;
    char32_t code = length == 1 ? c : length == 2 ? c & 0x1F : length == 3 ? c & 0x0F : c & 0x07;
    bool valid = length != 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      valid = (next & 0xC0) == 0x80;
      code = (code << 6) | (next & 0x3F);
    }
    if (out.chars < kMaxShownChars) {
      std::ostringstream hex;
      hex << std::uppercase << std::hex << std::setfill('0');
      if (!valid) {
        hex << "<0x" << std::setw(2) << static_cast<int>(c) << ">";
      } else if (c < 0x20 || c >= 0x7F) {
        hex << "<U+" << std::setw(4) << static_cast<std::uint32_t>(code) << ">";
      } else {
        hex << static_cast<char>(c);
      }
      out.head += hex.str();
    }
    i += valid ? length : 1;
  }
  out.cut = out.chars > kMaxShownChars;
  return out;
}

// A key or a bare value as a message shows it: `len<U+043E>gth_m`, `aaaa… (204800 characters)`.
std::string shown(std::string_view text) {
  const Shown s = escaped(text);
  return s.head + (s.cut ? "… (" + std::to_string(s.chars) + " characters)" : "");
}

// A string value in quotes: `"8"`, `"aaaa…" (204800 characters)`.
std::string inQuotes(std::string_view text) {
  const Shown s = escaped(text);
  return "\"" + s.head + (s.cut ? "…\" (" + std::to_string(s.chars) + " characters)" : "\"");
}

class Field;
class MapField;

// One key of a map's schema: its name, whether the map must have it, and how its value is read (into a
// field of the struct being filled, usually). `read` also gets the map, for the few keys whose value
// decides which other keys the map may hold (an event's action). Built by the helpers below
// (number, integer, boolean, degrees, choice, key, keyWithMap).
struct Key {
  std::string_view name;
  std::function<void(const Field& value, const MapField& map)> read;
  bool is_required = false;

  Key required() const {
    Key k = *this;
    k.is_required = true;
    return k;
  }
};

// One YAML value and the key path that led to it ("ovs[1].events[0]"). Reading it as a number, an
// integer, ... either returns the value or throws an InputError naming the file and the path: the first
// error ends the load.
class Field {
 public:
  Field(YAML::Node node, std::string path, std::string display_name)
      : node_(std::move(node)), path_(std::move(path)), display_name_(std::move(display_name)) {}

  [[noreturn]] void fail(const std::string& what) const { throw InputError(message(display_name_, path_, what)); }

  Field child(std::string_view key, YAML::Node node) const {
    const std::string name = shown(key);
    return Field(std::move(node), path_.empty() ? name : path_ + "." + name, display_name_);
  }

  double number(const Range& range) const {
    double v = 0.0;
    if (!isPlainScalar(kFloatTag, kIntTag) || !YAML::convert<double>::decode(node_, v)) {
      fail("expected a number, got " + describe());
    }
    if (!std::isfinite(v)) fail("must be finite");
    check(v, range);
    return v;
  }

  // A whole number that fits in a long long; "1.5" and "1e3" are not integers.
  long long integer(const Range& range) const {
    const std::optional<long long> v = isPlainScalar(kIntTag) ? parseInteger(node_.Scalar()) : std::nullopt;
    if (!v) fail("expected an integer, got " + describe());
    check(static_cast<double>(*v), range);
    return *v;
  }

  int smallInteger(const Range& range) const {
    return static_cast<int>(
        integer(range.atMost(std::numeric_limits<int>::max()).atLeast(std::numeric_limits<int>::min())));
  }

  // Only true and false: YAML 1.1's yes/no/on/off are too easy to write by accident.
  bool boolean() const {
    if (isPlainScalar(kBoolTag)) {
      const std::string& t = node_.Scalar();
      if (t == "true" || t == "True" || t == "TRUE") return true;
      if (t == "false" || t == "False" || t == "FALSE") return false;
    }
    fail("expected a boolean (true or false), got " + describe());
  }

  // A non-empty string without control characters (a quoted string can hold them as escapes: "\0").
  std::string text() const {
    if (!node_.IsScalar()) fail("expected a string, got " + describe());
    const std::string& t = node_.Scalar();
    if (t.empty()) fail("must not be empty");
    if (std::any_of(t.begin(), t.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7F; })) {
      fail("must not contain control characters (got " + inQuotes(t) + ")");
    }
    return t;
  }

  std::string choice(const std::vector<std::string_view>& names) const {
    std::string t = text();
    if (!contains(names, t)) fail("must be one of: " + joined(names) + " (got " + inQuotes(t) + ")");
    return t;
  }

  bool isList() const { return node_.IsSequence(); }

  std::vector<Field> list() const {
    if (!node_.IsSequence()) fail("expected a list, got " + describe());
    std::vector<Field> items;
    for (std::size_t i = 0; i < node_.size(); ++i) {
      items.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]", display_name_);
    }
    return items;
  }

  // A map whose keys are all in `table` (the schema of this map), each once: checked first, before any
  // value is read, so a misspelt key is reported as unknown and not as a missing one. Then the keys of
  // the table that the map holds are read, in the table's order; a required one it lacks is an error
  // when its turn comes. The MapField returned is for the checks between keys.
  MapField map(const std::vector<Key>& table) const;

 private:
  static constexpr std::string_view kStrTag = "tag:yaml.org,2002:str";
  static constexpr std::string_view kIntTag = "tag:yaml.org,2002:int";
  static constexpr std::string_view kFloatTag = "tag:yaml.org,2002:float";
  static constexpr std::string_view kBoolTag = "tag:yaml.org,2002:bool";

  void check(double v, const Range& range) const {
    if (const auto what = range.violation(v)) fail(*what);
  }

  // A scalar written plain (8, true) or with one of the YAML tags `tags` (!!float 8). A quoted '8' or a
  // !!str 8 is a string, as YAML reads it (yaml-cpp tags a quoted scalar "!" and a plain one "?"): a
  // strict schema does not turn it into a number.
  template <typename... Tags>
  bool isPlainScalar(Tags... tags) const {
    return node_.IsScalar() && (node_.Tag() == "?" || ((node_.Tag() == tags) || ...));
  }

  static std::optional<long long> parseInteger(std::string_view t) {
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    long long v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || ec != std::errc() || end != t.data() + t.size()) return std::nullopt;
    return v;
  }

  // How the value looks, for "expected a number, got ...".
  std::string describe() const {
    if (node_.IsMap()) return "a map";
    if (node_.IsSequence()) return "a list";
    if (!node_.IsScalar()) return "nothing";
    const std::string& tag = node_.Tag();
    if (tag == "!" || tag == kStrTag) return "the string " + inQuotes(node_.Scalar());
    double v = 0.0;
    const std::string value =
        YAML::convert<double>::decode(node_, v) ? shown(node_.Scalar()) : inQuotes(node_.Scalar());
    const bool core_tag = tag == "?" || tag == kIntTag || tag == kFloatTag || tag == kBoolTag;
    return core_tag ? value : value + " tagged " + shown(tag);
  }

  YAML::Node node_;
  std::string path_;
  std::string display_name_;
};

// The entries of a map, already checked against its schema (Field::map), for the checks that involve
// more than one key.
class MapField {
 public:
  MapField(Field self, std::vector<std::pair<std::string, YAML::Node>> entries, std::vector<std::string_view> schema)
      : self_(std::move(self)), entries_(std::move(entries)), schema_(std::move(schema)) {}

  std::optional<Field> optional(std::string_view key) const {
    if (!contains(schema_, key)) throw std::logic_error("scenario loader: key not in the schema: " + std::string(key));
    for (const auto& [k, node] : entries_) {
      if (k == key) return self_.child(key, node);
    }
    return std::nullopt;
  }

  bool has(std::string_view key) const { return optional(key).has_value(); }

  void require(std::string_view key) const {
    if (!has(key)) fail(key, "required key is missing");
  }

  [[noreturn]] void fail(std::string_view key, const std::string& what) const {
    self_.child(key, YAML::Node()).fail(what);
  }

  // Keys present that are not in `keys` are errors: "speed_mps: <why>".
  void onlyKeys(const std::vector<std::string_view>& keys, const std::string& why) const {
    for (const auto& entry : entries_) {
      if (!contains(keys, entry.first)) fail(entry.first, why);
    }
  }

 private:
  Field self_;
  std::vector<std::pair<std::string, YAML::Node>> entries_;  // in file order
  std::vector<std::string_view> schema_;
};

MapField Field::map(const std::vector<Key>& table) const {
  if (!node_.IsMap()) fail("expected a map, got " + describe());
  std::vector<std::string_view> schema;
  for (const Key& k : table) schema.push_back(k.name);
  std::vector<std::pair<std::string, YAML::Node>> entries;
  for (const auto& entry : node_) {
    if (!entry.first.IsScalar()) fail("map keys must be strings");
    const std::string key = entry.first.Scalar();
    if (!contains(schema, key)) child(key, entry.second).fail("unknown key (allowed: " + joined(schema) + ")");
    // yaml-cpp keeps both entries of a duplicated key and finds the first; the second would be ignored.
    for (const auto& seen : entries) {
      if (seen.first == key) child(key, entry.second).fail("duplicate key");
    }
    entries.emplace_back(key, entry.second);
  }
  const MapField m(*this, std::move(entries), std::move(schema));
  for (const Key& k : table) {
    if (const std::optional<Field> value = m.optional(k.name)) {
      k.read(*value, m);
    } else if (k.is_required) {
      m.fail(k.name, "required key is missing");
    }
  }
  return m;
}

// --- the entries of a key table ---------------------------------------------------------------------------

// A key read by `read(value)`: a nested map, a list, a conversion, a bound taken from another field.
Key key(std::string_view name, std::function<void(const Field&)> read) {
  return {name, [read = std::move(read)](const Field& value, const MapField&) { read(value); }};
}

// A key whose value decides which other keys the map may hold.
Key keyWithMap(std::string_view name, std::function<void(const Field&, const MapField&)> read) {
  return {name, std::move(read)};
}

template <typename T>  // double or std::optional<double>
Key number(std::string_view name, Range range, T& into) {
  return key(name, [range = std::move(range), &into](const Field& v) { into = v.number(range); });
}

template <typename T>  // int or std::optional<int>
Key integer(std::string_view name, Range range, T& into) {
  return key(name, [range = std::move(range), &into](const Field& v) { into = v.smallInteger(range); });
}

template <typename T>  // bool or std::optional<bool>
Key boolean(std::string_view name, T& into) {
  return key(name, [&into](const Field& v) { into = v.boolean(); });
}

// Degrees in the file (`range` is in degrees), radians in the struct.
Key degrees(std::string_view name, Range range, double& into_rad) {
  return key(name, [range = std::move(range), &into_rad](const Field& v) { into_rad = v.number(range) * kRadPerDeg; });
}

Key choice(std::string_view name, std::vector<std::string_view> names, std::string& into) {
  return key(name, [names = std::move(names), &into](const Field& v) { into = v.choice(names); });
}

// --- the schema, one function per map ------------------------------------------------------------------

const Range kLane = Range::nonNegative();
constexpr double kMaxSpeed_mps = 100.0;  // max_speed_mps of the ego and of an OV type
// SUMO's step has a resolution of 1 ms: a step_s of 0.0125 would run as 0.013, one under 1 ms as 0.
constexpr double kMinStep_s = 0.001;
constexpr double kMaxStep_s = 1.0;
constexpr double kMaxSensingRangeM = 10000.0;  // ego.sensing_range_m: beyond any sensor, still a finite query
// The PF planner's work in one cycle is budget.calls runs of Algorithm 2 over `particles` particles and up
// to horizon_s / step_s steps, about 300 ns a particle-step (README, "Kernels"). Bounded so that a cycle at
// the maxima, 10^6 particle-calls of 100 steps, takes about 30 s, and a run at them finishes in hours.
constexpr double kMaxParticles = 10000.0;
constexpr double kMaxCallsPerCycle = 10000.0;
constexpr double kMaxParticleCallsPerCycle = 1e6;
constexpr double kMaxBudgetWallS = 10.0;  // delta-t of a real-time cycle
constexpr double kMaxStepsPerCall = 100.0;
// And a whole run: the cycles of duration_s / exec_s at that work, at most about 3 hours.
constexpr double kMaxParticleStepsPerRun = 3.6e10;

// The actions an OV event can take, the keys each one takes besides t_s and action, and those of them it
// must have.
struct ActionSchema {
  std::string_view name;
  EventAction action;
  std::vector<std::string_view> keys;
  std::vector<std::string_view> required;
};

const std::array<ActionSchema, 6>& actionSchemas() {
  static const std::array<ActionSchema, 6> schemas = {{
      {"set_speed", EventAction::kSetSpeed, {"speed_mps"}, {"speed_mps"}},
      {"stop", EventAction::kStop, {"decel_mps2"}, {"decel_mps2"}},
      {"resume", EventAction::kResume, {}, {}},
      {"change_lane", EventAction::kChangeLane, {"lane", "duration_s"}, {"lane"}},
      {"remove", EventAction::kRemove, {}, {}},
      {"teleport", EventAction::kTeleport, {"lane", "s_m"}, {"lane", "s_m"}},
  }};
  return schemas;
}

model::VehicleParams parseVehicle(const Field& f) {
  model::VehicleParams p;
  model::VehicleGeometry& g = p.geometry;
  model::VehicleLimits& l = p.limits;
  const MapField m = f.map({
      number("length_m", Range::positive().atMost(20.0), g.length_m),
      number("width_m", Range::positive().atMost(5.0), g.width_m),
      number("wheelbase_m", Range::positive(), g.wheelbase_m),
      number("rear_overhang_m", Range::nonNegative(), g.rear_overhang_m),
      degrees("max_steer_deg", Range::positive().below(90.0), l.max_steer_rad),
      degrees("max_steer_rate_deg_s", Range::positive().atMost(360.0), l.max_steer_rate_rad_s),
      number("max_accel_mps2", Range::positive().atMost(20.0), l.max_accel_mps2),
      number("max_decel_mps2", Range::positive().atMost(20.0), l.max_decel_mps2),
      number("max_speed_mps", Range::positive().atMost(kMaxSpeed_mps), l.max_speed_mps),
      number("max_lat_accel_mps2", Range::positive().atMost(20.0), l.max_lat_accel_mps2),
  });
  // Checked after all keys are read: a default can conflict with a given value (a 2.5 m car keeps the
  // default 2.7 m wheelbase).
  if (!(g.wheelbase_m < g.length_m)) {
    m.fail("wheelbase_m", "must be < length_m (wheelbase_m = " + formatNumber(g.wheelbase_m) +
                              ", length_m = " + formatNumber(g.length_m) + ")");
  }
  if (g.rear_overhang_m + g.wheelbase_m > g.length_m + kLengthTolerance_m) {
    m.fail("rear_overhang_m", "rear_overhang_m + wheelbase_m must be <= length_m (" + formatNumber(g.rear_overhang_m) +
                                  " + " + formatNumber(g.wheelbase_m) + " > " + formatNumber(g.length_m) + ")");
  }
  return p;
}

driver::LanekeepParams parseLanekeep(const Field& f) {
  driver::LanekeepParams p;
  f.map({
      number("desired_speed_mps", Range::positive(), p.desired_speed_mps),
      number("time_headway_s", Range::positive(), p.time_headway_s),
      number("min_gap_m", Range::positive(), p.min_gap_m),
      number("comfort_decel_mps2", Range::positive(), p.comfort_decel_mps2),
      number("accel_exponent", Range::any().atLeast(1.0).atMost(10.0), p.accel_exponent),
      number("lookahead_min_m", Range::positive(), p.lookahead_min_m),
      number("lookahead_time_s", Range::positive(), p.lookahead_time_s),
      number("steer_gain_1_s", Range::positive(), p.steer_gain_1_s),
      number("steer_integral_gain", Range::nonNegative().atMost(1.0), p.steer_integral_gain),
  });
  return p;
}

planner::SafetyMargins parseMargins(const Field& f, planner::SafetyMargins margins) {
  f.map({
      number("road_m", Range::nonNegative().atMost(5.0), margins.road_m),
      number("obstacle_m", Range::nonNegative().atMost(10.0), margins.obstacle_m),
  });
  return margins;
}

planner::LaneEntryRule parseLaneEntry(const Field& f, planner::LaneEntryRule rule) {
  f.map({
      boolean("enabled", rule.enabled),
      number("ov_decel_mps2", Range::positive().atMost(20.0), rule.ov_decel_mps2),
      number("reaction_s", Range::nonNegative().atMost(5.0), rule.reaction_s),
      number("commit_s", Range::nonNegative().atMost(10.0), rule.commit_s),
      number("follower_reaction_s", Range::nonNegative().atMost(5.0), rule.follower_reaction_s),
      number("follower_decel_mps2", Range::positive().atMost(20.0), rule.follower_decel_mps2),
  });
  return rule;
}

// Zero would freeze the acceleration or the steering: every limit is positive.
planner::RideComfort parseComfort(const Field& f, planner::RideComfort c) {
  f.map({
      number("max_accel_mps2", Range::positive().atMost(20.0), c.max_accel_mps2),
      number("max_decel_mps2", Range::positive().atMost(20.0), c.max_decel_mps2),
      number("max_jerk_mps3", Range::positive().atMost(100.0), c.max_jerk_mps3),
      number("max_lat_accel_mps2", Range::positive().atMost(20.0), c.max_lat_accel_mps2),
      number("max_lat_jerk_mps3", Range::positive().atMost(100.0), c.max_lat_jerk_mps3),
      number("curve_share", Range::positive().atMost(1.0), c.curve_share),
      number("noise_correlation_s", Range::nonNegative().atMost(60.0), c.noise_correlation_s),
  });
  return c;
}

planner::Budget parseBudget(const Field& f, planner::Budget budget) {
  f.map({
      key("mode",
          [&](const Field& mode) {
            // The modes are spelled as for --budget; the old spelling is refused with its fix.
            if (mode.text() == "real_time")
              mode.fail("write realtime, as for --budget (real_time is no longer accepted)");
            budget.kind = planner::findBudgetMode(mode.choice(planner::namesOf(planner::kBudgetModes)))->kind;
          }),
      integer("calls", Range::any().atLeast(1.0).atMost(kMaxCallsPerCycle), budget.calls),
      number("wall_s", Range::positive().atMost(kMaxBudgetWallS), budget.wall_s),
  });
  return budget;
}

// What is wrong with `particles` x `calls` Algorithm-2 calls per cycle, "calls_name" naming the calls in the
// message; empty when it is within kMaxParticleCallsPerCycle.
std::string particleCallsProblem(int particles, double calls, const std::string& calls_name) {
  const double particle_calls = static_cast<double>(particles) * calls;
  if (particle_calls <= kMaxParticleCallsPerCycle) return {};
  return "particles x " + calls_name + " must be <= " + formatNumber(kMaxParticleCallsPerCycle) + ", got " +
         std::to_string(particles) + " x " + formatNumber(calls) + " = " + formatNumber(particle_calls);
}

// The work of one cycle, from keys that may each be within their own range (see kMaxParticleCallsPerCycle).
void checkPfWork(const MapField& m, const planner::PfParams& p) {
  const std::string calls = particleCallsProblem(p.particles, p.budget.calls, "budget.calls");
  if (!calls.empty()) m.fail("particles", calls);
  const double steps = p.horizon_s / p.step_s;
  if (steps > kMaxStepsPerCall) {
    m.fail("horizon_s", "horizon_s / step_s must be <= " + formatNumber(kMaxStepsPerCall) + " steps, got " +
                            formatNumber(p.horizon_s) + " / " + formatNumber(p.step_s) + " = " + formatNumber(steps));
  }
}

// The factors of planningWork.
struct RunWork {
  int particles;
  int calls;
  double steps;   // of the horizon
  double cycles;  // duration_s / exec_s
  double total() const { return static_cast<double>(particles) * calls * steps * cycles; }
};

RunWork runWork(const Scenario& s) {
  const planner::PfParams& p = s.ego.driver.pf;
  return {p.particles, p.budget.calls, std::ceil(p.horizon_s / p.step_s), std::ceil(s.duration_s / p.exec_s)};
}

}  // namespace

double planningWork(const Scenario& s) { return runWork(s).total(); }

void checkRunWork(const Scenario& s, const std::string& duration_key) {
  const RunWork w = runWork(s);
  if (w.total() <= kMaxParticleStepsPerRun) return;
  throw InputError(
      (duration_key.rfind("--", 0) == 0 ? "" : s.file.string() + ": ") + duration_key +
      ": the run's planning work, particles x budget.calls x horizon steps x cycles (duration_s / exec_s) = " +
      std::to_string(w.particles) + " x " + std::to_string(w.calls) + " x " + formatNumber(w.steps) + " x " +
      formatNumber(w.cycles) + " = " + formatNumber(w.total()) + " particle-steps, must be <= " +
      formatNumber(kMaxParticleStepsPerRun) + " (about 3 hours): shorten the run or lower the work of a cycle");
}

void overrideBudgetCalls(Scenario& s, double calls, const std::string& option) {
  if (!(std::isfinite(calls) && calls == std::floor(calls) && calls >= 1.0 && calls <= kMaxCallsPerCycle)) {
    throw InputError(option + ": must be a whole number of calls from 1 to " + formatNumber(kMaxCallsPerCycle) +
                     ", got " + formatNumber(calls));
  }
  planner::PfParams& p = s.ego.driver.pf;
  const std::string problem = particleCallsProblem(p.particles, calls, "calls");
  if (!problem.empty()) throw InputError(option + ": " + problem);
  p.budget.calls = static_cast<int>(calls);
  checkRunWork(s, option);
}

void overrideBudgetWall(Scenario& s, double wall_s, const std::string& option) {
  if (!(std::isfinite(wall_s) && wall_s > 0.0 && wall_s <= kMaxBudgetWallS)) {
    throw InputError(option + ": must be a number of seconds > 0 and <= " + formatNumber(kMaxBudgetWallS) + ", got " +
                     formatNumber(wall_s));
  }
  s.ego.driver.pf.budget.wall_s = wall_s;
}

namespace {

// The preset comes first in the table: it gives every value, and the other keys override single fields,
// whatever their order in the file. A bound between two fields is checked on the key the file gave; when
// the other side of the bound still holds the preset's value, the message says so (exec_s: 0.05 under the
// preset's compute_s 0.1).
planner::PfParams parsePf(const Field& f, const model::VehicleLimits& vehicle) {
  std::string preset = "full_scale";
  planner::PfParams p = planner::fullScalePreset();
  const Range below_max_speed = Range::positive().atMost(vehicle.max_speed_mps, "ego.vehicle.max_speed_mps");
  const MapField m = f.map({
      key("preset",
          [&](const Field& v) {
            preset = v.choice({"full_scale", "paper"});
            p = preset == "paper" ? planner::paperPreset() : planner::fullScalePreset();
          }),
      integer("particles", Range::any().atLeast(1.0).atMost(kMaxParticles), p.particles),
      number("exec_s", Range::positive().atMost(10.0), p.exec_s),
      key("compute_s", [&](const Field& v) { p.compute_s = v.number(Range::positive().atMost(p.exec_s, "exec_s")); }),
      number("step_s", Range::positive().atMost(2.0), p.step_s),
      key("horizon_s",
          [&](const Field& v) { p.horizon_s = v.number(Range::any().atLeast(p.step_s, "step_s").atMost(60.0)); }),
      number("resample_threshold", Range::nonNegative().atMost(1.0), p.resample_threshold),
      key("budget", [&](const Field& v) { p.budget = parseBudget(v, p.budget); }),
      number("nominal_speed_mps", below_max_speed, p.nominal_speed_mps),
      number("sigma_speed_mps", Range::positive(), p.sigma_speed_mps),
      number("sigma_lateral_m", Range::positive(), p.sigma_lateral_m),
      number("sigma_gap_m", Range::positive(), p.sigma_gap_m),
      number("sigma_comfort_accel_mps2", Range::nonNegative(), p.sigma_comfort_accel_mps2),
      number("safety_distance_m", Range::nonNegative().atMost(200.0), p.safety_distance_m),
      number("safety_headway_s", Range::nonNegative().atMost(10.0), p.safety_headway_s),
      number("sigma_accel_mps2", Range::nonNegative().atMost(20.0), p.sigma_accel_mps2),
      degrees("sigma_steer_rate_deg_s", Range::nonNegative().atMost(360.0), p.sigma_steer_rate_rad_s),
      number("lookahead_min_m", Range::positive(), p.lookahead_min_m),
      number("lookahead_time_s", Range::nonNegative(), p.lookahead_time_s),
      number("steer_gain_1_s", Range::positive(), p.steer_gain_1_s),
      number("speed_gain_1_s", Range::positive(), p.speed_gain_1_s),
      number("steer_rate_fraction", Range::positive().atMost(1.0), p.steer_rate_fraction),
      number("lateral_accel_fraction", Range::positive().atMost(1.0), p.lateral_accel_fraction),
      number("cost_sigma_preferred_lane_m", Range::positive(), p.cost_sigma_preferred_lane_m),
      number("cost_mode_change", Range::nonNegative(), p.cost_mode_change),
      number("cost_overtake_preference", Range::nonNegative().atMost(1.0), p.cost_overtake_preference),
      // A weight, not a probability: the current mode's weight is multiplied by 1 + mode_keep_prob.
      number("mode_keep_prob", Range::nonNegative().atMost(10.0), p.mode_keep_prob),
      key("margins", [&](const Field& v) { p.margins = parseMargins(v, p.margins); }),
      key("lane_entry", [&](const Field& v) { p.lane_entry = parseLaneEntry(v, p.lane_entry); }),
      key("comfort", [&](const Field& v) { p.comfort = parseComfort(v, p.comfort); }),
      integer("max_tree_nodes", Range::any().atLeast(10.0).atMost(1000000.0), p.max_tree_nodes),
      integer("calls_per_wave", Range::any().atLeast(1.0).atMost(kMaxCallsPerCycle), p.calls_per_wave),
  });

  const auto fromPreset = [&](double v) { return " (" + formatNumber(v) + ", the " + preset + " preset's value)"; };
  if (!m.has("compute_s") && !(p.compute_s <= p.exec_s)) {
    m.fail("exec_s", "must be >= compute_s" + fromPreset(p.compute_s));
  }
  if (!m.has("horizon_s") && !(p.horizon_s >= p.step_s)) {
    m.fail("step_s", "must be <= horizon_s" + fromPreset(p.horizon_s));
  }
  if (const auto what = below_max_speed.violation(p.nominal_speed_mps); what && !m.has("nominal_speed_mps")) {
    m.fail("nominal_speed_mps",
           *what + ", but it is " + formatNumber(p.nominal_speed_mps) + " from the " + preset + " preset: set it");
  }
  checkPfWork(m, p);
  return p;
}

prediction::PredictionParams parsePrediction(const Field& f) {
  prediction::PredictionParams p;
  f.map({
      number("lateral_time_constant_s", Range::positive().atMost(60.0), p.lateral_time_constant_s),
      number("growth_mps", Range::nonNegative().atMost(10.0), p.growth_mps),
  });
  return p;
}

control::NmpcParams parseNmpc(const Field& f) {
  control::NmpcParams p;
  const Range weight = Range::nonNegative().atMost(1e6);
  f.map({
      integer("horizon_steps", Range::any().atLeast(1).atMost(200), p.horizon_steps),
      number("step_s", Range::positive().atMost(1.0), p.step_s),
      number("solve_period_s", Range::nonNegative().atMost(1.0), p.solve_period_s),
      number("w_position", weight, p.w_position),
      number("w_heading", weight, p.w_heading),
      number("w_speed", weight, p.w_speed),
      number("w_steer", weight, p.w_steer),
      number("w_accel", weight, p.w_accel),
      number("w_steer_rate", weight, p.w_steer_rate),
      number("w_accel_change", weight, p.w_accel_change),
      number("w_steer_rate_change", weight, p.w_steer_rate_change),
      number("max_lat_accel_mps2", Range::positive().atMost(50.0), p.max_lat_accel_mps2),
      number("steer_lag_s", Range::nonNegative().atMost(2.0), p.steer_lag_s),
      integer("max_iterations", Range::any().atLeast(1).atMost(1000), p.max_iterations),
      number("max_cpu_s", Range::positive().atMost(10.0), p.max_cpu_s),
      number("tolerance", Range::positive().atMost(1.0), p.tolerance),
      boolean("warm_start", p.warm_start),
  });
  return p;
}

SumoDriverParams parseSumoDriver(const Field& f) {
  SumoDriverParams p;
  f.map({
      key("type", [&](const Field& v) { p.type = v.text(); }),
      number("accel_mps2", Range::positive().atMost(20.0), p.accel_mps2),
      number("decel_mps2", Range::positive().atMost(20.0), p.decel_mps2),
      number("sigma", Range::nonNegative().atMost(1.0), p.sigma),
      number("tau_s", Range::positive().atMost(10.0), p.tau_s),
      number("min_gap_m", Range::nonNegative().atMost(100.0), p.min_gap_m),
      number("lc_strategic", Range::any().atLeast(-1.0).atMost(100.0), p.lc_strategic),
      number("lc_cooperative", Range::any().atLeast(-1.0).atMost(1.0), p.lc_cooperative),
      number("lc_speed_gain", Range::nonNegative().atMost(100.0), p.lc_speed_gain),
      number("lc_keep_right", Range::nonNegative().atMost(100.0), p.lc_keep_right),
  });
  return p;
}

DriverParams parseDriver(const Field& f, const model::VehicleLimits& vehicle) {
  DriverParams d;
  f.map({
      key("name", [&](const Field& name) { d.name = name.choice(planner::namesOf(planner::kPlanners)); }),
      choice("controller", namesOf(control::kControllers), d.controller),
      key("nmpc", [&](const Field& v) { d.nmpc = parseNmpc(v); }),
      key("lanekeep", [&](const Field& v) { d.lanekeep = parseLanekeep(v); }),
      key("pf", [&](const Field& v) { d.pf = parsePf(v, vehicle); }),
      key("prediction", [&](const Field& v) { d.prediction = parsePrediction(v); }),
      key("sumo", [&](const Field& v) { d.sumo = parseSumoDriver(v); }),
  });
  return d;
}

void parseNoise(const Field& f, model::PlantMismatch& p) {
  f.map({
      number("position_m", Range::nonNegative().atMost(5.0), p.noise_position_m),
      degrees("heading_deg", Range::nonNegative().atMost(30.0), p.noise_heading_rad),
      number("speed_mps", Range::nonNegative().atMost(5.0), p.noise_speed_mps),
      degrees("steer_deg", Range::nonNegative().atMost(10.0), p.noise_steer_rad),
  });
}

model::PlantMismatch parsePlant(const Field& f) {
  model::PlantMismatch p;
  f.map({
      number("steer_time_constant_s", Range::nonNegative().atMost(10.0), p.steer_time_constant_s),
      number("speed_time_constant_s", Range::nonNegative().atMost(10.0), p.speed_time_constant_s),
      degrees("steer_offset_deg", Range::any().atLeast(-5.0).atMost(5.0), p.steer_offset_rad),
      key("noise", [&](const Field& v) { parseNoise(v, p); }),
  });
  return p;
}

driver::RightOfWayParams parseRightOfWay(const Field& f) {
  driver::RightOfWayParams p;
  f.map({
      boolean("enabled", p.enabled),
      number("range_m", Range::positive().atMost(kMaxSensingRangeM), p.range_m),
      number("comfort_decel_mps2", Range::positive().atMost(10.0), p.comfort_decel_mps2),
      number("max_decel_mps2", Range::positive().atMost(15.0), p.max_decel_mps2),
      number("time_gap_s", Range::nonNegative().atMost(30.0), p.time_gap_s),
      number("start_accel_mps2", Range::positive().atMost(10.0), p.start_accel_mps2),
      number("crossing_speed_mps", Range::positive().atMost(kMaxSpeed_mps), p.crossing_speed_mps),
  });
  return p;
}

EgoSpec parseEgo(const Field& f) {
  EgoSpec ego;
  const MapField m = f.map({
      integer("lane", kLane, ego.start.lane),
      number("s_m", Range::nonNegative(), ego.start.s_m),
      number("speed_mps", Range::nonNegative(), ego.start.speed_mps),
      number("sensing_range_m", Range::positive().atMost(kMaxSensingRangeM), ego.sensing_range_m),
      number("depart_s", Range::nonNegative().atMost(kMaxDurationS), ego.depart_s),
      // SUMO's ids are any text (a flow's vehicles are "<flow id>.<n>").
      key("sumo_id", [&](const Field& v) { ego.sumo_id = v.text(); }),
      key("vehicle", [&](const Field& v) { ego.vehicle = parseVehicle(v); }),
      // After the vehicle, whatever the order in the file: the driver's speeds are bounded by the vehicle's.
      key("driver", [&](const Field& v) { ego.driver = parseDriver(v, ego.vehicle.limits); }),
      key("plant", [&](const Field& v) { ego.plant = parsePlant(v); }),
      key("right_of_way", [&](const Field& v) { ego.right_of_way = parseRightOfWay(v); }),
  });
  if (m.has("sumo_id")) {
    // The vehicle of the demand brings its start and its departure.
    for (const char* k : {"lane", "s_m", "speed_mps", "depart_s"}) {
      if (m.has(k)) m.fail(k, "not with sumo_id: the ego starts where SUMO departs that vehicle");
    }
  } else {
    m.require("lane");
  }
  // As an OV's, the start speed is bounded by the vehicle's, which may be a default or come later in the file.
  const Range below_max_speed = Range::any().atMost(ego.vehicle.limits.max_speed_mps, "vehicle.max_speed_mps");
  if (const auto what = below_max_speed.violation(ego.start.speed_mps)) m.fail("speed_mps", *what);
  return ego;
}

OvType parseOvType(const Field& f) {
  OvType t;
  f.map({
      number("length_m", Range::positive().atMost(20.0), t.length_m),
      number("width_m", Range::positive().atMost(5.0), t.width_m),
      number("max_speed_mps", Range::positive().atMost(kMaxSpeed_mps), t.max_speed_mps),
      number("accel_mps2", Range::positive().atMost(20.0), t.accel_mps2),
      number("decel_mps2", Range::positive().atMost(20.0), t.decel_mps2),
      number("min_gap_m", Range::nonNegative().atMost(50.0), t.min_gap_m),
      number("sigma", Range::nonNegative().atMost(1.0), t.sigma),
      boolean("sumo_lane_changes", t.sumo_lane_changes),
  });
  return t;
}

// `previous_t_s` is the time of the OV's event before this one, if any: events are sorted by time. The
// action decides which of the other keys apply: those of its ActionSchema, checked before they are read.
OvEvent parseEvent(const Field& f, const OvType& type, double duration_s, std::optional<double> previous_t_s) {
  OvEvent ev;
  const ActionSchema* schema = nullptr;
  const MapField m = f.map({
      key("t_s",
          [&](const Field& v) {
            ev.t_s = v.number(Range::nonNegative());
            if (ev.t_s > duration_s) {
              v.fail("after the end of the scenario (duration_s = " + formatNumber(duration_s) + ")");
            }
            if (previous_t_s && ev.t_s < *previous_t_s) {
              v.fail("events must be sorted by t_s (" + formatNumber(ev.t_s) + " comes after " +
                     formatNumber(*previous_t_s) + ")");
            }
          })
          .required(),
      keyWithMap("action",
                 [&](const Field& v, const MapField& map) {
                   std::vector<std::string_view> names;
                   for (const ActionSchema& a : actionSchemas()) names.push_back(a.name);
                   const std::string name = v.choice(names);
                   schema = &*std::find_if(actionSchemas().begin(), actionSchemas().end(),
                                           [&](const ActionSchema& a) { return a.name == name; });
                   ev.action = schema->action;
                   std::vector<std::string_view> keys = {"t_s", "action"};
                   keys.insert(keys.end(), schema->keys.begin(), schema->keys.end());
                   map.onlyKeys(keys, "does not apply to action " + name + " (it takes: " + joined(keys) + ")");
                 })
          .required(),
      number("speed_mps", Range::nonNegative().atMost(type.max_speed_mps, "type.max_speed_mps"), ev.speed_mps),
      number("decel_mps2", Range::positive().atMost(20.0), ev.decel_mps2),
      integer("lane", kLane, ev.lane),
      number("duration_s", Range::positive(), ev.duration_s),
      number("s_m", Range::nonNegative(), ev.s_m),
  });
  for (const std::string_view name : schema->required) m.require(name);
  return ev;
}

Fault parseFault(const Field& f, double duration_s, std::optional<double> previous_t_s) {
  Fault fault;
  const FaultKindInfo* kind = nullptr;
  const MapField m = f.map({
      key("t_s",
          [&](const Field& v) {
            fault.t_s = v.number(Range::nonNegative().atMost(duration_s, "duration_s"));
            if (previous_t_s && fault.t_s < *previous_t_s) {
              v.fail("faults must be sorted by t_s (" + formatNumber(fault.t_s) + " comes after " +
                     formatNumber(*previous_t_s) + ")");
            }
          })
          .required(),
      keyWithMap("kind",
                 [&](const Field& v, const MapField& map) {
                   const std::string name = v.choice(namesOf(kFaultKinds));
                   kind = findByName(kFaultKinds, name);
                   fault.kind = kind->kind;
                   if (!kind->has_duration) {
                     map.onlyKeys({"t_s", "kind"}, "does not apply to kind " + name + " (it takes: t_s, kind)");
                   }
                 })
          .required(),
      number("duration_s", Range::positive(), fault.duration_s),  // the kinds that last
  });
  if (kind->has_duration) m.require("duration_s");
  return fault;
}

// `p` as named in a file of folder `base_dir`: a relative path is taken from there (an empty folder is here).
std::filesystem::path resolvedAgainst(const std::filesystem::path& p, const std::filesystem::path& base_dir) {
  return p.is_relative() && !base_dir.empty() ? (base_dir / p).lexically_normal() : p;
}

bool isValidIdChar(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
}

// The id is unique among the OVs listed before this one (`earlier`).
std::string parseOvId(const Field& f, const std::vector<OvSpec>& earlier, std::string_view list_key = "ovs") {
  std::string id = f.text();
  if (id == "ego") f.fail("must not be \"ego\" (the name of the ego vehicle)");
  if (!std::all_of(id.begin(), id.end(), isValidIdChar)) {
    f.fail("may contain only letters, digits, '_', '.' and '-' (got " + inQuotes(id) + ")");
  }
  for (std::size_t k = 0; k < earlier.size(); ++k) {
    if (earlier[k].id == id) {
      f.fail("duplicate id " + inQuotes(id) + " (also " + std::string(list_key) + "[" + std::to_string(k) + "].id)");
    }
  }
  return id;
}

// A vehicle's events, sorted by t_s.
std::vector<OvEvent> parseEvents(const Field& f, const OvType& type, double duration_s) {
  std::vector<OvEvent> events;
  std::optional<double> previous_t_s;
  for (const Field& e : f.list()) {
    events.push_back(parseEvent(e, type, duration_s, previous_t_s));
    previous_t_s = events.back().t_s;
  }
  return events;
}

OvSpec parseOv(const Field& f, double duration_s, const std::vector<OvSpec>& earlier) {
  OvSpec ov;
  f.map({
      key("id", [&](const Field& v) { ov.id = parseOvId(v, earlier); }).required(),
      key("type", [&](const Field& v) { ov.type = parseOvType(v); }),
      integer("lane", kLane, ov.start.lane).required(),
      number("s_m", Range::nonNegative(), ov.start.s_m).required(),
      key("speed_mps",
          [&](const Field& v) {
            ov.start.speed_mps = v.number(Range::nonNegative().atMost(ov.type.max_speed_mps, "type.max_speed_mps"));
          }),
      key("events", [&](const Field& v) { ov.events = parseEvents(v, ov.type, duration_s); }),
  });
  return ov;
}

std::vector<OvSpec> parseOvs(const Field& f, double duration_s) {
  std::vector<OvSpec> ovs;
  for (const Field& item : f.list()) ovs.push_back(parseOv(item, duration_s, ovs));
  return ovs;
}

std::vector<std::string> parseRoute(const Field& f) {
  const std::vector<Field> items = f.list();
  if (items.empty()) f.fail("must not be empty (leave route out to follow the lanes' links)");
  std::vector<std::string> route;
  for (const Field& item : items) {
    std::string edge = item.text();
    if (std::find(route.begin(), route.end(), edge) != route.end()) item.fail("duplicate edge " + inQuotes(edge));
    route.push_back(std::move(edge));
  }
  return route;
}

// A file named relative to the scenario's folder (the folder SUMO resolves nothing against: it runs here).
std::filesystem::path scenarioRelative(const Field& f, const std::filesystem::path& base_dir) {
  return resolvedAgainst(f.text(), base_dir);
}

// One file or a list of them.
std::vector<std::filesystem::path> parseFiles(const Field& f, const std::filesystem::path& base_dir) {
  if (!f.isList()) return {scenarioRelative(f, base_dir)};
  const std::vector<Field> items = f.list();
  if (items.empty()) f.fail("must name at least one file");
  std::vector<std::filesystem::path> files;
  for (const Field& item : items) files.push_back(scenarioRelative(item, base_dir));
  return files;
}

// sumo.vehicles[]: a vehicle of SUMO's demand, by id, and its events. Its type is SUMO's: speeds are bounded
// by the loader's limit only.
OvSpec parseDemandVehicle(const Field& f, double duration_s, const std::vector<OvSpec>& ovs,
                          const std::vector<OvSpec>& earlier) {
  OvSpec v;
  v.type.max_speed_mps = kMaxSpeed_mps;
  f.map({
      key("id",
          [&](const Field& id) {
            v.id = parseOvId(id, earlier, "sumo.vehicles");
            for (std::size_t k = 0; k < ovs.size(); ++k) {
              if (ovs[k].id == v.id) id.fail("is ovs[" + std::to_string(k) + "].id, which pfdrive inserts itself");
            }
          })
          .required(),
      key("events", [&](const Field& list) { v.events = parseEvents(list, v.type, duration_s); }).required(),
  });
  return v;
}

SumoInputs parseSumo(const Field& f, const std::filesystem::path& base_dir, double duration_s,
                     const std::vector<OvSpec>& ovs) {
  SumoInputs in;
  f.map({
      key("config", [&](const Field& v) { in.config = scenarioRelative(v, base_dir); }),
      key("routes", [&](const Field& v) { in.routes = parseFiles(v, base_dir); }),
      key("additional", [&](const Field& v) { in.additional = parseFiles(v, base_dir); }),
      key("vehicles",
          [&](const Field& v) {
            for (const Field& item : v.list())
              in.vehicles.push_back(parseDemandVehicle(item, duration_s, ovs, in.vehicles));
          }),
  });
  if (in.empty()) f.fail("must name a config, routes or additional files");
  return in;
}

Expectations parseExpectations(const Field& f) {
  Expectations e;
  f.map({
      boolean("no_collision", e.no_collision),
      boolean("no_road_departure", e.no_road_departure),
      boolean("arrive", e.arrive),
      number("min_distance_m", Range::nonNegative(), e.min_distance_m),
      number("min_gap_m", Range::nonNegative(), e.min_gap_m),
      number("min_mean_speed_mps", Range::nonNegative(), e.min_mean_speed_mps),
      integer("min_lane_changes", Range::nonNegative(), e.min_lane_changes),
      key("max_lane_changes",
          [&](const Field& v) {
            e.max_lane_changes = v.smallInteger(
                e.min_lane_changes ? Range::nonNegative().atLeast(*e.min_lane_changes, "min_lane_changes")
                                   : Range::nonNegative());
          }),
  });
  return e;
}

// The name is part of the run directory's (runs/<name>-<planner>-seed<n>): one safe file-name component.
constexpr std::size_t kMaxNameChars = 100;

std::string parseName(const Field& f) {
  std::string name = f.text();
  if (!std::all_of(name.begin(), name.end(), isValidIdChar)) {
    f.fail("may contain only letters, digits, '_', '.' and '-', as it names the run directory (got " + inQuotes(name) +
           ")");
  }
  if (name == "." || name == "..") f.fail("must not be \".\" or \"..\", as it names the run directory");
  if (name.size() > kMaxNameChars) {
    f.fail("must be at most " + std::to_string(kMaxNameChars) + " characters, as it names the run directory (got " +
           std::to_string(name.size()) + ")");
  }
  return name;
}

double parseStep(const Field& f) {
  const double step_s = f.number(Range::positive().atLeast(kMinStep_s).atMost(kMaxStep_s));
  const double step_ms = step_s * 1000.0;
  if (std::abs(step_ms - std::round(step_ms)) > 1e-6) {
    f.fail("must be a whole number of milliseconds (SUMO steps by 1 ms), got " + formatNumber(step_s));
  }
  return step_s;
}

Scenario parseRoot(const Field& root, const std::string& display_name, const std::filesystem::path& base_dir) {
  Scenario s;
  s.file = display_name;
  const MapField m = root.map({
      key("name", [&](const Field& v) { s.name = parseName(v); }).required(),
      key("net",
          [&](const Field& v) {
            // Existence is the runner's to check: it knows whether the net comes from disk or is embedded.
            s.net = resolvedAgainst(v.text(), base_dir);
          })
          .required(),
      key("route", [&](const Field& v) { s.route = parseRoute(v); }),
      key("from", [&](const Field& v) { s.route_from = v.text(); }),
      key("to", [&](const Field& v) { s.route_to = v.text(); }),
      key("preferred_lane",
          [&](const Field& v) {
            s.preferred_lane = v.smallInteger(kLane);
            s.preferred_lane_given = true;
          }),
      // step_s before duration_s, which must last at least one step.
      key("step_s", [&](const Field& v) { s.step_s = parseStep(v); }),
      key("duration_s",
          [&](const Field& v) {
            s.duration_s = v.number(Range::positive().atMost(kMaxDurationS).atLeast(s.step_s, "step_s"));
          })
          .required(),
      key("seed",
          [&](const Field& v) {
            s.seed = static_cast<std::uint64_t>(v.integer(Range::nonNegative().atMost(static_cast<double>(kMaxSeed))));
          }),
      key("ego", [&](const Field& v) { s.ego = parseEgo(v); }).required(),
      key("ovs", [&](const Field& v) { s.ovs = parseOvs(v, s.duration_s); }),
      key("sumo", [&](const Field& v) { s.sumo = parseSumo(v, base_dir, s.duration_s, s.ovs); }),
      key("expectations", [&](const Field& v) { s.expectations = parseExpectations(v); }),
      key("faults",
          [&](const Field& v) {
            std::optional<double> previous_t_s;
            for (const Field& item : v.list()) {
              s.faults.push_back(parseFault(item, s.duration_s, previous_t_s));
              previous_t_s = s.faults.back().t_s;
            }
          }),
  });
  if (m.has("from") != m.has("to")) m.fail(m.has("from") ? "from" : "to", m.has("from") ? "needs to" : "needs from");
  if (m.has("from") && m.has("route")) m.fail("from", "give either route or from and to");
  if (!s.ego.sumo_id.empty()) {
    for (const char* k : {"route", "from"}) {
      if (m.has(k)) m.fail(k, "not with ego.sumo_id: the ego drives the route of that vehicle of the SUMO demand");
    }
    if (s.sumo.empty()) {
      m.optional("ego")
          ->child("sumo_id", YAML::Node())
          .fail("needs SUMO's demand (sumo: config or routes) to take the vehicle from");
    }
  }
  checkRunWork(s, "duration_s");
  return s;
}

// Distance along a closed circuit of length `circuit_m` between arc lengths a and b, the short way round.
double circuitDistance(double a, double b, double circuit_m) {
  const double d = std::fmod(std::abs(a - b), circuit_m);
  return std::min(d, circuit_m - d);
}

// Scenario files are small hand-written text; anything far bigger is a mistake (or an attack on the
// parser) and is refused before yaml-cpp sees it.
constexpr std::size_t kMaxScenarioBytes = 1 << 20;
// Aliases can make a small file a huge tree; the schema is 5 levels deep and has a few thousand values.
constexpr std::size_t kMaxScenarioValues = 200000;
constexpr int kMaxScenarioDepth = 16;

std::string hexByte(unsigned char c) {
  std::ostringstream hex;
  hex << "0x" << std::hex << std::setw(2) << std::setfill('0') << static_cast<int>(c);
  return hex.str();
}

// The text must be UTF-8 without control characters other than tab, newline and carriage return.
void checkText(const std::string& text, const std::string& display_name) {
  int line = 1;
  int column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t length = 1;
    bool valid = true;
    if (c < 0x80) {
      valid = c >= 0x20 || c == '\t' || c == '\n' || c == '\r';
    } else {
      length = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c < 0xE0 ? 2 : 0;
      valid = length != 0 && i + length <= text.size();
      for (std::size_t k = 1; valid && k < length; ++k) {
        valid = (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
      }
    }
    if (!valid) {
      throw InputError(display_name + ":" + std::to_string(line) + ":" + std::to_string(column) +
                       (c < 0x80 ? ": control character " : ": not UTF-8 text (byte ") + hexByte(c) +
                       (c < 0x80 ? "" : ")"));
    }
    if (c == '\n') {
      ++line;
      column = 0;
    }
    ++column;
    i += length;
  }
}

// Counts the values of the tree, aliases included, and stops at the first limit passed.
void checkSize(const YAML::Node& root, const std::string& display_name) {
  std::size_t values = 0;
  const std::function<void(const YAML::Node&, int)> visit = [&](const YAML::Node& node, int depth) {
    if (++values > kMaxScenarioValues) {
      throw InputError(display_name + ": more than " + std::to_string(kMaxScenarioValues) +
                       " values (aliases included): too large for a scenario");
    }
    if (depth > kMaxScenarioDepth) {
      throw InputError(display_name + ": nested more than " + std::to_string(kMaxScenarioDepth) +
                       " levels deep: not a scenario");
    }
    if (node.IsSequence()) {
      for (const YAML::Node& child : node) visit(child, depth + 1);
    } else if (node.IsMap()) {
      for (const auto& entry : node) {
        visit(entry.first, depth + 1);
        visit(entry.second, depth + 1);
      }
    }
  };
  visit(root, 0);
}

std::string fileTypeName(std::filesystem::file_type type) {
  switch (type) {
    case std::filesystem::file_type::directory:
      return "a directory";
    case std::filesystem::file_type::fifo:
      return "a named pipe";
    case std::filesystem::file_type::character:
      return "a character device";
    case std::filesystem::file_type::block:
      return "a block device";
    case std::filesystem::file_type::socket:
      return "a socket";
    default:
      return "of an unknown type";
  }
}

// Receives the events of documents that are only counted.
class DiscardEvents final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The checks that need the road (validateAgainstRoad), each throwing an InputError that names the key.
class RoadCheck {
 public:
  RoadCheck(std::string display_name, int lane_count, double circuit_length_m,
            const std::function<double(int lane)>& lane_width_m,
            std::function<std::pair<int, int>(double s_m)> lanes_at)
      : display_name_(std::move(display_name)),
        lane_count_(lane_count),
        circuit_length_m_(circuit_length_m),
        lanes_at_(std::move(lanes_at)) {
    for (int lane = 0; lane_width_m && lane < lane_count; ++lane) {
      if (!narrowest_lane_ || lane_width_m(lane) < narrowest_width_m_) {
        narrowest_lane_ = lane;
        narrowest_width_m_ = lane_width_m(lane);
      }
    }
  }

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    throw InputError(message(display_name_, path, what));
  }

  void lane(const std::string& path, int lane) const {
    if (lane >= lane_count_) {
      fail(path, "lane " + std::to_string(lane) + " does not exist (the net has " + std::to_string(lane_count_) +
                     (lane_count_ == 1 ? " lane)" : " lanes)"));
    }
  }

  // A start on `lane` at s_m: the lane exists there (where the road's lanes vary).
  void laneThere(const std::string& path, int lane, double s_m) const {
    this->lane(path, lane);
    if (!lanes_at_) return;
    const auto [first, last] = lanes_at_(s_m);
    if (lane < first || lane > last) {
      fail(path, "lane " + std::to_string(lane) + " does not exist at s_m " + formatNumber(s_m) + " (lanes " +
                     std::to_string(first) + "-" + std::to_string(last) + " there)");
    }
  }

  void arcLength(const std::string& path, double s_m) const {
    if (s_m >= circuit_length_m_) {
      fail(path, "must be < the circuit length (" + formatNumber(circuit_length_m_) + " m), got " + formatNumber(s_m));
    }
  }

  // Two vehicles on one lane need their half lengths plus 1 m between their arc lengths, the short way
  // round the circuit.
  void clear(const std::string& path, const Placement& a, double a_length_m, const Placement& b, double b_length_m,
             const std::string& other) const {
    const double need_m = 0.5 * (a_length_m + b_length_m) + 1.0;
    const double apart_m = circuitDistance(a.s_m, b.s_m, circuit_length_m_);
    if (a.lane == b.lane && apart_m < need_m) {
      fail(path, "overlaps " + other + " (" + formatNumber(apart_m) + " m apart on lane " + std::to_string(a.lane) +
                     ", at least " + formatNumber(need_m) + " m needed)");
    }
  }

  // A vehicle may drive in any lane (the ego changes lanes, SUMO may move an OV): it must fit the
  // narrowest. Checked when the lane widths are known.
  void width(const std::string& path, double width_m) const {
    if (narrowest_lane_ && width_m > narrowest_width_m_) {
      fail(path, "must be <= the width of the narrowest lane (lane " + std::to_string(*narrowest_lane_) + ", " +
                     formatNumber(narrowest_width_m_) + " m), got " + formatNumber(width_m));
    }
  }

 private:
  std::string display_name_;
  int lane_count_;
  double circuit_length_m_;
  std::function<std::pair<int, int>(double s_m)> lanes_at_;
  std::optional<int> narrowest_lane_;
  double narrowest_width_m_ = 0.0;
};

// ovs[i]: its lanes and arc lengths, its width, and no overlap with the ego or an OV listed before it, at
// the start or by a teleport in the first step (t_s < step_s), while the ego is still where it started.
// The lanes and arc lengths of the events of `ov` (at `path`), and no teleport onto the ego in the first step.
void checkEventsAgainstRoad(const RoadCheck& road, const Scenario& s, const OvSpec& ov, const std::string& path) {
  for (std::size_t j = 0; j < ov.events.size(); ++j) {
    const OvEvent& ev = ov.events[j];
    const std::string event_path = path + ".events[" + std::to_string(j) + "]";
    if (ev.action == EventAction::kChangeLane) {
      road.lane(event_path + ".lane", ev.lane);
    }
    if (ev.action == EventAction::kTeleport) {
      road.arcLength(event_path + ".s_m", ev.s_m);
      road.laneThere(event_path + ".lane", ev.lane, ev.s_m);
      if (ev.t_s < s.step_s) {
        road.clear(event_path + ".s_m", Placement{ev.lane, ev.s_m}, ov.type.length_m, s.ego.start,
                   s.ego.vehicle.geometry.length_m, "the ego at the start");
      }
    }
  }
}

void checkOvAgainstRoad(const RoadCheck& road, const Scenario& s, std::size_t i) {
  const OvSpec& ov = s.ovs[i];
  const double ego_length_m = s.ego.vehicle.geometry.length_m;
  const std::string path = "ovs[" + std::to_string(i) + "]";
  road.arcLength(path + ".s_m", ov.start.s_m);
  road.laneThere(path + ".lane", ov.start.lane, ov.start.s_m);
  road.width(path + ".type.width_m", ov.type.width_m);
  checkEventsAgainstRoad(road, s, ov, path);
  road.clear(path + ".s_m", ov.start, ov.type.length_m, s.ego.start, ego_length_m, "the ego");
  for (std::size_t k = 0; k < i; ++k) {
    road.clear(path + ".s_m", ov.start, ov.type.length_m, s.ovs[k].start, s.ovs[k].type.length_m,
               "ovs[" + std::to_string(k) + "] (" + inQuotes(s.ovs[k].id) + ")");
  }
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& display_name,
                       const std::filesystem::path& base_dir) {
  if (yaml_text.size() > kMaxScenarioBytes) {
    throw InputError(display_name + ": " + std::to_string(yaml_text.size()) +
                     " bytes is too large for a scenario (at most " + std::to_string(kMaxScenarioBytes) + ")");
  }
  checkText(yaml_text, display_name);
  YAML::Node root;
  try {
    // YAML::LoadAll can loop for ever on a malformed stream (yaml-cpp 0.7, e.g. a line starting with ","):
    // load the first document, then count documents with at most two parser calls.
    root = YAML::Load(yaml_text);
    if (!root.IsMap()) {
      throw InputError(display_name + ": expected a map at the top level");
    }
    std::istringstream stream(yaml_text);
    YAML::Parser parser(stream);
    DiscardEvents discard;
    if (parser.HandleNextDocument(discard) && parser.HandleNextDocument(discard)) {
      throw InputError(display_name + ": expected one YAML document, got more than one");
    }
  } catch (const YAML::Exception& e) {
    const std::string where = e.mark.is_null()
                                  ? std::string()
                                  : ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1);
    throw InputError(display_name + where + ": invalid YAML: " + e.msg);
  }
  checkSize(root, display_name);
  return parseRoot(Field(root, "", display_name), display_name, base_dir);
}

namespace {

// The text of a regular file of at most kMaxScenarioBytes; `what` names it in the message when it is larger.
std::string readInputFile(const std::filesystem::path& file, const std::string& what) {
  // Checked before the file is opened: opening a named pipe waits for a writer, and /dev/zero never ends.
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(file, ec);  // through symlinks
  if (ec || !std::filesystem::exists(status)) throw InputError(file.string() + ": cannot open file");
  if (!std::filesystem::is_regular_file(status)) {
    throw InputError(file.string() + ": not a regular file (" + fileTypeName(status.type()) + ")");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open file");
  // One byte past the cap at most, whatever the file's size says (it may grow while it is read).
  std::string text(kMaxScenarioBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxScenarioBytes) {
    throw InputError(file.string() + ": more than " + std::to_string(kMaxScenarioBytes) + " bytes, too large for " +
                     what);
  }
  return text;
}

// A run directory's name from a file's: its characters outside [A-Za-z0-9_.-] become '_'.
std::string nameFrom(const std::filesystem::path& file) {
  std::string name = file.stem().string();
  for (char& c : name) {
    if (!isValidIdChar(c)) c = '_';
  }
  if (name.empty() || name == "." || name == "..") name = "sumocfg";
  return name.substr(0, kMaxNameChars);
}

}  // namespace

Scenario loadScenario(const std::filesystem::path& file) {
  return parseScenario(readInputFile(file, "a scenario"), file.string(), file.parent_path());
}

namespace {
constexpr double kPassengerCarSteerDeg = 35.0;
constexpr double kPassengerCarSteerRateDegS = 25.0;
}  // namespace

Scenario sumocfgScenario(const std::filesystem::path& config, const std::vector<std::string>& route,
                         const std::string& ego_id) {
  const std::string text = readInputFile(config, "a SUMO configuration");
  // <net-file value="..."/>, as SUMO writes and reads it; SUMO itself reads the rest of the file.
  static const std::regex kNetFile(R"re(<net-file\s+value\s*=\s*"([^"]*)")re");
  std::smatch m;
  if (!std::regex_search(text, m, kNetFile) || m[1].str().empty()) {
    throw InputError(config.string() + ": no <net-file value=\"...\"/> in the configuration");
  }
  const std::string net = m[1].str();
  if (net.find(',') != std::string::npos) {
    throw InputError(config.string() + ": net-file: one net, got " + inQuotes(net));
  }
  if (route.empty() && ego_id.empty()) throw InputError("--sumocfg: needs --ego-route or --ego-id");
  if (!route.empty() && !ego_id.empty()) throw InputError("--ego-id: give either --ego-route or --ego-id");
  Scenario s;
  s.file = config.string();
  s.name = nameFrom(config);
  s.net = resolvedAgainst(net, config.parent_path());
  s.route = route;
  s.route_key = "--ego-route";
  s.preferred_lane = 0;
  s.duration_s = 3600.0;
  s.ego_lane_given = !ego_id.empty();  // a taken-over vehicle starts where SUMO departs it
  s.ego.start.s_m = 0.5 * s.ego.vehicle.geometry.length_m + 0.5;
  s.ego.start.speed_mps = 0.0;
  s.ego.driver.name = "pf";
  // A SUMO user's net turns at junctions: the ego steers like a passenger car there, not with the paper's
  // 15 deg of a highway model (a 10 m turning radius, wider than a right turn of most junctions).
  s.ego.vehicle.limits.max_steer_rad = kPassengerCarSteerDeg * M_PI / 180.0;
  s.ego.vehicle.limits.max_steer_rate_rad_s = kPassengerCarSteerRateDegS * M_PI / 180.0;
  s.ego.sumo_id = ego_id;
  s.ego.sumo_id_key = "--ego-id";
  s.sumo.config = config;
  s.expectations.no_collision = true;
  s.expectations.no_road_departure = true;
  s.expectations.arrive = true;  // checked on an open route only (closedLoop knows which)
  return s;
}

void validateAgainstRoad(const Scenario& s, int lane_count, double circuit_length_m,
                         const std::function<double(int lane)>& lane_width_m,
                         const std::function<std::pair<int, int>(double s_m)>& lanes_at) {
  if (lane_count < 1 || !(circuit_length_m > 0.0)) {
    throw std::invalid_argument("validateAgainstRoad: the road needs at least one lane and a positive length");
  }
  const RoadCheck road(s.file.string(), lane_count, circuit_length_m, lane_width_m, lanes_at);
  road.lane("preferred_lane", s.preferred_lane);
  road.arcLength("ego.s_m", s.ego.start.s_m);
  road.laneThere("ego.lane", s.ego.start.lane, s.ego.start.s_m);
  road.width("ego.vehicle.width_m", s.ego.vehicle.geometry.width_m);
  for (std::size_t i = 0; i < s.ovs.size(); ++i) checkOvAgainstRoad(road, s, i);
  for (std::size_t i = 0; i < s.sumo.vehicles.size(); ++i) {
    checkEventsAgainstRoad(road, s, s.sumo.vehicles[i], "sumo.vehicles[" + std::to_string(i) + "]");
  }
}

}  // namespace pfdrive::scenario
