#pragma once
// Behaviour events of a run, extracted from its trace (trace.csv): what the ego did, in time order —
// lane changes, returns to the preferred lane, following a slow OV, passing an OV. Used to check that a
// run shows a sequence of behaviours (the paper's Figs. 3 and 4) and written to events.csv.
#include <cstddef>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace pfdrive::eval {

// The columns of one trace.csv row that the extractor reads.
struct TraceSample {
  double t_s = 0.0;
  double v_mps = 0.0;
  int lane = -1;           // -1: off the road
  std::string nearest_ov;  // the OV nearest to the ego (box distance), empty when none
  double nearest_ds_m = std::numeric_limits<double>::quiet_NaN();  // its centre's arc length - the ego's
                                                                   // (+ ahead), shortest way round [m]
  std::string lead_ov;  // the nearest OV ahead reaching into the ego's lane, empty when none
  double lead_gap_m = std::numeric_limits<double>::quiet_NaN();  // bumper to bumper along the road [m]
  double lead_v_mps = std::numeric_limits<double>::quiet_NaN();
};

enum class EventKind {
  kLaneChange,           // the ego's lane index changed: from_lane -> to_lane; ov = the leader it left
  kReturnedToPreferred,  // a lane change into the preferred lane (right after its kLaneChange)
  kSlowedBehind,         // the ego followed ov below the nominal speed, matching its speed, for a while
  kPassed,               // ov went from ahead of the ego to behind it
};

struct Event {
  double t_s = 0.0;
  EventKind kind = EventKind::kLaneChange;
  std::string ov;
  int from_lane = -1;
  int to_lane = -1;
  double gap_m = std::numeric_limits<double>::quiet_NaN();  // lane change: to the leader left behind;
                                                            // slowed behind: at its start [m]
};

struct EventParams {
  int preferred_lane = 1;
  double nominal_speed_mps = 14.0;
  // Slowed behind: the ego and its leader at least this much below the nominal speed ...
  double slow_margin_mps = 1.0;
  // ... the ego within this of the leader's speed ...
  double speed_match_mps = 1.5;
  // ... the leader at most this far ahead (bumper to bumper) ...
  double follow_gap_max_m = 30.0;
  // ... for at least this long; interruptions shorter than follow_break_s do not end it.
  double follow_min_s = 2.0;
  double follow_break_s = 1.0;
  // Passed: the OV's centre went from ahead to behind within this window of arc length [m], seen as the
  // nearest OV at most pass_max_dt_s apart (the nearest OV may change in between).
  double pass_window_m = 20.0;
  double pass_max_dt_s = 2.0;
};

// The events of a run, sorted by time (stable: a lane change comes before its return to the preferred
// lane). Rows must be in time order.
std::vector<Event> extractEvents(const std::vector<TraceSample>& rows, const EventParams& p);

const char* eventName(EventKind kind);  // "lane_change", "returned_to_preferred", "slowed_behind", "passed"

// One element of an expected sequence: the kind, and optionally the OV and the lanes (empty / -1 = any).
struct EventPattern {
  EventKind kind = EventKind::kLaneChange;
  std::string ov;
  int from_lane = -1;
  int to_lane = -1;
};

// Indices of events matching `pattern` in order (each after the previous one, not necessarily
// adjacent), the earliest such; nullopt when the sequence does not occur.
std::optional<std::vector<std::size_t>> findInOrder(const std::vector<Event>& events,
                                                    const std::vector<EventPattern>& pattern);

// trace.csv -> samples. Needs the columns t_s, v_mps and lane; the OV columns are read when present.
// Throws InputError when the file cannot be read or a needed column is missing.
std::vector<TraceSample> readTraceSamples(const std::filesystem::path& trace_csv);

// events.csv: t_s,event,ov,from_lane,to_lane,gap_m (empty cells for what does not apply).
// Both throw InputError when the file cannot be written / read.
void writeEventsCsv(const std::filesystem::path& file, const std::vector<Event>& events);
std::vector<Event> readEventsCsv(const std::filesystem::path& file);

}  // namespace pfdrive::eval
