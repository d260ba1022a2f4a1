#include "scenario/generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace pfdrive::scenario {
namespace {

// splitmix64: one well-mixed engine seed per (sweep seed, episode), and the engine itself. Written out
// rather than std::uniform_real_distribution so that the episodes are the same on every standard library.
class Draw {
 public:
  Draw(std::uint64_t seed, int index) : state_(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(index)) {
    next();
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(next() >> 11) * 0x1.0p-53; }
  int integer(int lo, int hi) {  // in [lo, hi]
    return lo + static_cast<int>(next() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

 private:
  std::uint64_t state_;
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
};

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  return buf;
}

struct Start {
  int lane = 0;
  double s_m = 0.0;
  double speed_mps = 0.0;
};

}  // namespace

std::string generateEpisode(const EpisodeSpec& spec, const EpisodeBounds& b) {
  Draw draw(spec.sweep_seed, spec.index);
  const double length = spec.circuit_length_m;
  const int ov_count = draw.integer(b.min_ovs, b.max_ovs);
  const double ego_speed = draw.uniform(8.0, 12.0);

  std::ostringstream y;
  y << "# Safety-sweep episode " << spec.index << " of seed " << spec.sweep_seed
    << " (pfdrive sweep; bounds in README, \"Safety sweep\").\n";
  y << "name: sweep_" << spec.sweep_seed << "_" << spec.index << "\n";
  y << "net: " << spec.net << "\n";
  if (!spec.route.empty()) {
    y << "route: [";
    for (std::size_t i = 0; i < spec.route.size(); ++i) y << (i ? ", " : "") << spec.route[i];
    y << "]\n";
  }
  y << "preferred_lane: " << spec.preferred_lane << "\n";
  y << "duration_s: " << num(spec.duration_s) << "\n";
  y << "seed: " << spec.index + 1 << "\n";
  y << "ego:\n  lane: " << spec.preferred_lane << "\n  s_m: 0\n  speed_mps: " << num(ego_speed) << "\n";
  // The real vehicle differs from the planner's model as in the paper's experiments (Sec. V-B).
  y << "  plant:\n    steer_time_constant_s: 0.1\n    speed_time_constant_s: 0.3\n    steer_offset_deg: 0.3\n"
       "    noise: {position_m: 0.02, heading_deg: 0.1, speed_mps: 0.02, steer_deg: 0.05}\n";
  y << "  driver: {name: " << spec.planner << "}\n";

  // Starts: rejection sampling. In one lane, the vehicle behind needs the minimum gap plus a headway at
  // its own speed (SUMO refuses to insert a car its follower could not brake for), and nothing starts
  // right ahead of the ego.
  std::vector<Start> starts;
  const Start ego{spec.preferred_lane, 0.0, ego_speed};
  const auto clear = [&bounds = b, length](const Start& a, const Start& b) {
    if (a.lane != b.lane) return true;
    const double a_behind_b = std::fmod(b.s_m - a.s_m + length, length);  // driving direction: increasing s
    return a_behind_b >= bounds.min_start_gap_m + bounds.start_headway_s * a.speed_mps &&
           length - a_behind_b >= bounds.min_start_gap_m + bounds.start_headway_s * b.speed_mps;
  };
  for (int tries = 0; static_cast<int>(starts.size()) < ov_count && tries < 1000; ++tries) {
    const Start c{draw.integer(0, spec.lanes - 1), draw.uniform(0.0, length),
                  draw.uniform(b.min_speed_mps, b.max_speed_mps)};
    bool ok = clear(c, ego) && !(c.lane == ego.lane && c.s_m < b.ego_free_ahead_m);
    for (const Start& o : starts) ok = ok && clear(c, o);
    if (ok) starts.push_back(c);
  }

  y << "ovs:\n";
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const double speed = starts[i].speed_mps;
    y << "  - id: ov" << i << "\n    type: {max_speed_mps: " << num(b.ov_max_speed_mps) << "}\n";
    y << "    lane: " << starts[i].lane << "\n    s_m: " << num(starts[i].s_m) << "\n    speed_mps: " << num(speed)
      << "\n";
    const int events = draw.integer(0, b.max_events_per_ov);
    std::vector<double> times;
    for (int e = 0; e < events; ++e) times.push_back(draw.uniform(b.first_event_s, spec.duration_s - 5.0));
    std::sort(times.begin(), times.end());
    std::ostringstream ev;
    double free_from = 0.0;  // no event while the OV stands (its resume comes first)
    int lane = starts[i].lane;
    for (double t : times) {
      if (t < free_from) continue;
      if (spec.lanes > 1 && draw.chance(b.cut_in_probability)) {
        int to = draw.integer(0, spec.lanes - 2);
        if (to >= lane) ++to;
        lane = to;
        ev << "      - {t_s: " << num(t) << ", action: change_lane, lane: " << to << "}\n";
        free_from = t + 3.0;
      } else if (draw.chance(0.6)) {
        const double decel = draw.uniform(b.min_stop_decel_mps2, b.max_stop_decel_mps2);
        const double resume = t + speed / decel + draw.uniform(b.min_stop_hold_s, b.max_stop_hold_s);
        ev << "      - {t_s: " << num(t) << ", action: stop, decel_mps2: " << num(decel) << "}\n";
        if (resume < spec.duration_s) ev << "      - {t_s: " << num(resume) << ", action: resume}\n";
        free_from = resume + 1.0;
      } else {
        ev << "      - {t_s: " << num(t)
           << ", action: set_speed, speed_mps: " << num(draw.uniform(b.min_speed_mps, b.max_speed_mps)) << "}\n";
        free_from = t;
      }
    }
    if (!ev.str().empty()) y << "    events:\n" << ev.str();
  }
  y << "expectations:\n  no_collision: true\n  no_road_departure: true\n";
  return y.str();
}

}  // namespace pfdrive::scenario
