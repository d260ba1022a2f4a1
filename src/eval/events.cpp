#include "eval/events.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "common/errors.hpp"

namespace pfdrive::eval {
namespace {

// An OV counts as ahead / behind once its centre is this far from the ego's along the road: an OV
// driving beside the ego at its speed must not produce a pass at every sign change of the noise.
constexpr double kPassHysteresisM = 1.0;

struct Follow {
  bool active = false;
  bool emitted = false;
  std::string ov;
  double t_start = 0.0;
  double t_last = 0.0;
  double gap_start = 0.0;
};

bool following(const TraceSample& r, const EventParams& p) {
  const double slow = p.nominal_speed_mps - p.slow_margin_mps;
  return !r.lead_ov.empty() && std::isfinite(r.lead_gap_m) && std::isfinite(r.lead_v_mps) &&
         r.lead_gap_m <= p.follow_gap_max_m && r.v_mps <= slow && r.lead_v_mps <= slow &&
         std::abs(r.v_mps - r.lead_v_mps) <= p.speed_match_mps;
}

// Where an OV was last seen as the nearest one: ahead (+1), behind (-1) or beside (0), and when.
struct Relative {
  int side = 0;
  double ds = 0.0;
  double t_s = 0.0;
};

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ls(line);
  for (std::string cell; std::getline(ls, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

double number(const std::string& cell) {
  return cell.empty() ? std::numeric_limits<double>::quiet_NaN() : std::strtod(cell.c_str(), nullptr);
}

}  // namespace

const char* eventName(EventKind kind) {
  switch (kind) {
    case EventKind::kLaneChange:
      return "lane_change";
    case EventKind::kReturnedToPreferred:
      return "returned_to_preferred";
    case EventKind::kSlowedBehind:
      return "slowed_behind";
    case EventKind::kPassed:
      return "passed";
  }
  return "?";
}

std::vector<Event> extractEvents(const std::vector<TraceSample>& rows, const EventParams& p) {
  std::vector<Event> out;
  int lane = -1;
  const TraceSample* before_change = nullptr;  // the last on-road row: its leader is the one left behind
  Follow follow;
  std::map<std::string, Relative> seen;

  for (const TraceSample& r : rows) {
    // Lane changes, counted as the metrics count them: every change of the on-road lane index.
    if (r.lane >= 0) {
      if (lane >= 0 && r.lane != lane) {
        Event e;
        e.t_s = r.t_s;
        e.kind = EventKind::kLaneChange;
        e.from_lane = lane;
        e.to_lane = r.lane;
        if (before_change) {
          e.ov = before_change->lead_ov;
          e.gap_m = before_change->lead_gap_m;
        }
        out.push_back(e);
        if (r.lane == p.preferred_lane) {
          e.kind = EventKind::kReturnedToPreferred;
          out.push_back(e);
        }
      }
      lane = r.lane;
      before_change = &r;
    }

    // Slowed behind: episodes of following the same leader; emitted once one lasts follow_min_s.
    if (following(r, p)) {
      if (!follow.active || follow.ov != r.lead_ov) {
        follow = Follow{true, false, r.lead_ov, r.t_s, r.t_s, r.lead_gap_m};
      }
      follow.t_last = r.t_s;
      if (!follow.emitted && follow.t_last - follow.t_start >= p.follow_min_s) {
        Event e;
        e.t_s = follow.t_start;
        e.kind = EventKind::kSlowedBehind;
        e.ov = follow.ov;
        e.gap_m = follow.gap_start;
        out.push_back(e);
        follow.emitted = true;
      }
    } else if (follow.active && r.t_s - follow.t_last > p.follow_break_s) {
      follow.active = false;
    }

    // Passed: the nearest OV's side changes from ahead to behind, close to the ego.
    if (!r.nearest_ov.empty() && std::isfinite(r.nearest_ds_m) && std::abs(r.nearest_ds_m) <= p.pass_window_m) {
      const int side = r.nearest_ds_m > kPassHysteresisM ? 1 : (r.nearest_ds_m < -kPassHysteresisM ? -1 : 0);
      auto it = seen.find(r.nearest_ov);
      if (it != seen.end() && r.t_s - it->second.t_s > p.pass_max_dt_s) it->second.side = 0;
      if (it == seen.end()) it = seen.emplace(r.nearest_ov, Relative{}).first;
      Relative& rel = it->second;
      if (side == -1 && rel.side == 1) {
        Event e;
        e.t_s = r.t_s;
        e.kind = EventKind::kPassed;
        e.ov = r.nearest_ov;
        out.push_back(e);
      }
      if (side != 0) rel.side = side;
      rel.ds = r.nearest_ds_m;
      rel.t_s = r.t_s;
    }
  }
  // Slowed-behind events carry their episode's start time: sort, keeping the order of equal times.
  std::stable_sort(out.begin(), out.end(), [](const Event& a, const Event& b) { return a.t_s < b.t_s; });
  return out;
}

std::optional<std::vector<std::size_t>> findInOrder(const std::vector<Event>& events,
                                                    const std::vector<EventPattern>& pattern) {
  // Greedy: matching each element at its earliest chance leaves the most room for the rest.
  std::vector<std::size_t> found;
  std::size_t i = 0;
  for (const EventPattern& want : pattern) {
    for (; i < events.size(); ++i) {
      const Event& e = events[i];
      if (e.kind == want.kind && (want.ov.empty() || e.ov == want.ov) &&
          (want.from_lane < 0 || e.from_lane == want.from_lane) && (want.to_lane < 0 || e.to_lane == want.to_lane)) {
        break;
      }
    }
    if (i == events.size()) return std::nullopt;
    found.push_back(i++);
  }
  return found;
}

std::vector<TraceSample> readTraceSamples(const std::filesystem::path& trace_csv) {
  std::ifstream in(trace_csv);
  if (!in) throw InputError(trace_csv.string() + ": cannot open file");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> names = splitCsv(line);
  auto column = [&](const std::string& name, bool required) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end() && required) throw InputError(trace_csv.string() + ": no column " + name);
    return it == names.end() ? -1 : static_cast<int>(it - names.begin());
  };
  const int c_t = column("t_s", true), c_v = column("v_mps", true), c_lane = column("lane", true);
  const int c_near = column("nearest_ov", false), c_ds = column("nearest_ds_m", false);
  const int c_lead = column("lead_ov", false), c_gap = column("lead_gap_m", false), c_lv = column("lead_v_mps", false);
  std::vector<TraceSample> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = splitCsv(line);
    auto cell = [&](int c) { return c >= 0 && c < static_cast<int>(cells.size()) ? cells[c] : std::string(); };
    TraceSample r;
    r.t_s = number(cell(c_t));
    r.v_mps = number(cell(c_v));
    r.lane = cell(c_lane).empty() ? -1 : std::atoi(cell(c_lane).c_str());
    r.nearest_ov = cell(c_near);
    r.nearest_ds_m = number(cell(c_ds));
    r.lead_ov = cell(c_lead);
    r.lead_gap_m = number(cell(c_gap));
    r.lead_v_mps = number(cell(c_lv));
    rows.push_back(std::move(r));
  }
  return rows;
}

void writeEventsCsv(const std::filesystem::path& file, const std::vector<Event>& events) {
  std::ofstream out(file);
  if (!out) throw InputError(file.string() + ": cannot create file");
  out << "t_s,event,ov,from_lane,to_lane,gap_m\n";
  char buf[64];
  for (const Event& e : events) {
    std::snprintf(buf, sizeof(buf), "%.3f", e.t_s);
    out << buf << ',' << eventName(e.kind) << ',' << e.ov << ',';
    if (e.from_lane >= 0) out << e.from_lane;
    out << ',';
    if (e.to_lane >= 0) out << e.to_lane;
    out << ',';
    if (std::isfinite(e.gap_m)) {
      std::snprintf(buf, sizeof(buf), "%.3f", e.gap_m);
      out << buf;
    }
    out << '\n';
  }
}

std::vector<Event> readEventsCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open file");
  std::string line;
  std::getline(in, line);
  std::vector<Event> events;
  const EventKind kinds[] = {EventKind::kLaneChange, EventKind::kReturnedToPreferred, EventKind::kSlowedBehind,
                             EventKind::kPassed};
  while (std::getline(in, line)) {
    const std::vector<std::string> c = splitCsv(line);
    if (c.size() < 6) throw InputError(file.string() + ": expected 6 cells in \"" + line + "\"");
    Event e;
    e.t_s = number(c[0]);
    const auto kind =
        std::find_if(std::begin(kinds), std::end(kinds), [&](EventKind k) { return c[1] == eventName(k); });
    if (kind == std::end(kinds)) throw InputError(file.string() + ": unknown event \"" + c[1] + "\"");
    e.kind = *kind;
    e.ov = c[2];
    e.from_lane = c[3].empty() ? -1 : std::atoi(c[3].c_str());
    e.to_lane = c[4].empty() ? -1 : std::atoi(c[4].c_str());
    e.gap_m = number(c[5]);
    events.push_back(std::move(e));
  }
  return events;
}

}  // namespace pfdrive::eval
