#pragma once
// Right of way at junctions: where the ego must not enter the junction ahead yet, a stop wall across the
// road at the stop line, which every driver sees as a standing obstacle (the planners' prediction holds it
// still, their safety checks stop the ego behind it). Autoware's behaviour planner stops at traffic lights
// and intersections with the same kind of virtual wall.
//
// What SUMO says of the link the ego's route takes through each junction ahead decides:
//   - a red light ('r', 'u'): stop while the ego can still stop before the line at its braking limit;
//   - amber ('y'): stop when the ego can stop at the comfortable deceleration, else go on (decided once,
//     when the light turns);
//   - a link without priority (a yield sign or the minor road 'm', a green that yields 'g', a signal that
//     is off 'o', a zipper 'Z'): stop until no vehicle that has right of way over it is due at the
//     junction while the ego would be crossing it, a time gap either side (decided near the junction
//     only, see decision_margin_m);
//   - a stop sign ('s', and '=' of an all-way stop): stop at the line first, then as for a yield sign;
//   - priority ('G', 'M', 'O'): go.
// Once the ego is too close to stop comfortably before an open junction it is committed: the junction
// stays open for it, so that it never stops inside it when a foe appears.
#include <string>
#include <unordered_map>
#include <vector>

namespace pfdrive::driver {

// A vehicle that has right of way over the ego's link: on an incoming lane that it has priority from, or
// inside the junction on a lane that crosses the ego's.
struct JunctionFoe {
  double distance_m = 0.0;  // its front bumper to its stop line; 0 inside the junction
  double speed_mps = 0.0;
  double length_m = 5.0;
};

// A junction on the ego's route ahead, as SUMO has it now.
struct JunctionApproach {
  std::string id;                 // the link: SUMO's incoming lane and the lane it leads to
  double distance_m = 0.0;        // from the ego's front bumper to the stop line along the road (< 0: past it)
  double crossing_m = 0.0;        // the link's length through the junction
  char state = 'M';               // SUMO's link state (libsumo::TraCIConnection::state)
  std::vector<JunctionFoe> foes;  // filled for links without priority only
};

struct RightOfWayParams {
  bool enabled = true;
  double range_m = 150.0;           // junctions this far ahead are looked at
  double comfort_decel_mps2 = 3.0;  // amber: stops when it can at this deceleration; commitment too
  double max_decel_mps2 = 6.0;      // red: stops when it can at this one
  double time_gap_s = 1.5;          // kept to a foe at the junction, either side of the ego's crossing
  double start_accel_mps2 = 1.5;    // the ego's acceleration assumed over its crossing from low speed
  double crossing_speed_mps = 8.0;  // ... up to this speed (or its own, when faster)
  double halt_speed_mps = 0.2;      // a stop sign is obeyed once the ego is this slow ...
  double halt_distance_m = 15.0;    // ... within this distance of the line
  double foe_moving_mps = 0.5;      // a foe slower than this is not on its way (it waits itself)
  double commit_margin_m = 1.0;     // committed within the comfortable stop plus this of the line
  // A yield is decided within twice the comfortable stop plus this of the line, where holding the ego
  // takes half the comfortable deceleration; farther out, who is due when is not known well enough.
  double decision_margin_m = 15.0;
  double ego_length_m = 4.5;  // the ego clears the junction with its rear
};

// One stop wall: the ego's front must not pass `distance_m` ahead of it.
struct StopWall {
  double distance_m = 0.0;  // from the ego's front bumper to the stop line
  std::string reason;       // "red light", "amber light", "yield", "stop sign"
};

class RightOfWay {
 public:
  explicit RightOfWay(const RightOfWayParams& params = {}) : p_(params) {}

  // The walls for the ego at speed v_mps given the junctions ahead (nearest first). Keeps what it decided
  // per link from one call to the next (amber, commitment, the halt at a stop sign).
  std::vector<StopWall> update(const std::vector<JunctionApproach>& ahead, double v_mps);

  // The time the ego needs to cover `distance_m` from speed v_mps, accelerating at start_accel_mps2 up to
  // crossing_speed_mps (or at its own speed, when faster) [s].
  double travelTime(double distance_m, double v_mps) const;
  // A foe due at the junction while the ego crosses it: the ego reaching the line after t_in and clearing
  // the junction after t_out, the foe's own times from its distance and speed; a time gap either side.
  bool conflicts(const JunctionFoe& foe, double crossing_m, double t_in, double t_out) const;

 private:
  struct Memory {
    bool committed = false;
    bool amber_stop = false;
    bool amber_decided = false;
    bool halted = false;
    bool seen = false;
  };
  RightOfWayParams p_;
  std::unordered_map<std::string, Memory> memory_;
};

}  // namespace pfdrive::driver
