#include "driver/right_of_way.hpp"

#include <algorithm>
#include <cmath>

namespace pfdrive::driver {

namespace {

bool hasPriority(char state) { return state == 'G' || state == 'M' || state == 'O'; }
bool isRed(char state) { return state == 'r' || state == 'u'; }
bool isStopSign(char state) { return state == 's' || state == '='; }

}  // namespace

double RightOfWay::travelTime(double distance_m, double v_mps) const {
  if (distance_m <= 0.0) return 0.0;
  const double v = std::max(v_mps, 0.0);
  const double a = p_.start_accel_mps2;
  const double v_max = std::max(v, p_.crossing_speed_mps);
  if (v >= v_max || a <= 0.0) return distance_m / std::max(v, 1e-3);
  const double accel_run = (v_max * v_max - v * v) / (2.0 * a);
  if (distance_m <= accel_run) return (std::sqrt(v * v + 2.0 * a * distance_m) - v) / a;
  return (v_max - v) / a + (distance_m - accel_run) / v_max;
}

bool RightOfWay::conflicts(const JunctionFoe& foe, double crossing_m, double t_in, double t_out) const {
  if (foe.speed_mps < p_.foe_moving_mps) return false;
  const double foe_in = std::max(foe.distance_m, 0.0) / foe.speed_mps;
  const double foe_out = (std::max(foe.distance_m, 0.0) + crossing_m + foe.length_m) / foe.speed_mps;
  return foe_in < t_out + p_.time_gap_s && foe_out > t_in - p_.time_gap_s;
}

std::vector<StopWall> RightOfWay::update(const std::vector<JunctionApproach>& ahead, double v_mps) {
  std::vector<StopWall> walls;
  for (auto& entry : memory_) entry.second.seen = false;
  const double v = std::max(v_mps, 0.0);
  const double comfort_stop = v * v / (2.0 * p_.comfort_decel_mps2);
  const double hardest_stop = v * v / (2.0 * p_.max_decel_mps2);
  for (const JunctionApproach& j : ahead) {
    Memory& m = memory_[j.id];
    m.seen = true;
    if (!walls.empty()) continue;  // behind a wall the junctions beyond wait
    if (j.distance_m < 0.0) {
      m.committed = true;  // in it
      continue;
    }
    if (j.state != 'y') m.amber_decided = false;
    if (isStopSign(j.state) && !m.halted && v <= p_.halt_speed_mps && j.distance_m <= p_.halt_distance_m) {
      m.halted = true;
    }
    const char* reason = nullptr;
    if (!p_.enabled || m.committed || hasPriority(j.state)) {
      // go
    } else if (isRed(j.state)) {
      if (j.distance_m >= hardest_stop) reason = "red light";
    } else if (j.state == 'y') {
      if (!m.amber_decided) {
        m.amber_decided = true;
        m.amber_stop = j.distance_m >= comfort_stop;
      }
      if (m.amber_stop && j.distance_m >= hardest_stop) reason = "amber light";
    } else if (isStopSign(j.state) && !m.halted) {
      reason = "stop sign";
    } else if (j.distance_m <= 2.0 * comfort_stop + p_.decision_margin_m) {
      // Yield: a foe due while the ego would cross (from here, at its speed) holds it at the line.
      const double t_in = travelTime(j.distance_m, v);
      const double t_out = travelTime(j.distance_m + j.crossing_m + p_.ego_length_m, v);
      const bool blocked = std::any_of(j.foes.begin(), j.foes.end(),
                                       [&](const JunctionFoe& f) { return conflicts(f, j.crossing_m, t_in, t_out); });
      if (blocked && j.distance_m >= hardest_stop) reason = isStopSign(j.state) ? "stop sign" : "yield";
    }
    if (reason != nullptr) {
      walls.push_back({j.distance_m, reason});
    } else if (j.distance_m <= comfort_stop + p_.commit_margin_m) {
      m.committed = true;  // too close to stop comfortably: it goes through, whatever appears now
    }
  }
  std::erase_if(memory_, [](const auto& entry) { return !entry.second.seen; });
  return walls;
}

}  // namespace pfdrive::driver
