#pragma once
// How a run is judged at every step, from plain data (no simulator): the StepSample the metrics add up
// (progress, lane, the road boundary of eq. (3), gaps, contacts and whose fault each was, the TTC to the
// leader, the inputs of the comfort figures), and the incidents of OVs that vanish or jump. The loop hands
// in the OVs as the driver sees them (prediction::ObstacleState) and, in the same order, the simulator's
// lane index of each. Nothing here allocates per step once its containers have grown to the OV count.
#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "eval/metrics.hpp"
#include "geometry/box.hpp"
#include "model/vehicle_model.hpp"
#include "planner/common/lane_following.hpp"
#include "prediction/prediction.hpp"
#include "road/road.hpp"

namespace pfdrive::eval {

// Time to collision with the leader [s]: its bumper gap (0 once they overlap) over the closing speed; inf
// when there is no leader or the ego is not faster than it.
double timeToCollision(const planner::Leader& leader, double ego_speed_mps);

// Who caused a contact, by the simple rule of the safety sweep. Not the ego when it was standing
// (< 0.5 m/s); when the OV hit it from behind (the OV's centre behind the ego's rear bumper, in the ego's
// frame, and the OV not slower than the ego); or when the OV cut in: it changed into the ego's lane ahead
// of it (or SUMO inserted it there) less than kCutInWindow_s before the contact, with a time to collision
// below kCutInTtc_s or less than kCutInGap_m between the bumpers then.
class FaultJudge {
 public:
  // Notes the OVs that changed into the ego's lane (ego_lane, a simulator lane index like lanes[i]) ahead
  // of the ego since the last call, with their TTC then. lanes[i] is the simulator's lane of ovs[i].
  void observe(double t_s, const road::Road& road, const road::FrenetPoint& ego_f, int ego_lane, double ego_speed_mps,
               double ego_half_length_m, const std::vector<prediction::ObstacleState>& ovs,
               const std::vector<int>& lanes);

  // An OV that cut in ahead of the ego within the last kCutInWindow_s with a TTC below kCutInTtc_s (what
  // the ego could not have avoided, as for a contact): "cut-in by <id>"; empty when none.
  std::string recentCutIn(double t_s) const;

  // Empty when the ego is at fault for its contact with `ov`, else why it is not.
  std::string notEgoFault(double t_s, const geometry::OrientedBox& ego, double ego_speed_mps,
                          const prediction::ObstacleState& ov) const;

 private:
  static constexpr double kCutInWindow_s = 5.0;
  static constexpr double kCutInTtc_s = 2.0;
  static constexpr double kCutInGap_m = 1.0;  // bumper to bumper: closer than anyone follows, faster or not
  struct CutIn {
    double t_s = 0.0;
    double ttc_s = 0.0;
    double gap_m = 0.0;
    // Within kCutInWindow_s of t_s, with a TTC below kCutInTtc_s or a gap below kCutInGap_m (SUMO's lane
    // change is instantaneous: a car pulling away from beside the ego lands right on its bumper): the ego
    // could not have avoided it.
    bool unavoidableAt(double now_s) const {
      return now_s - t_s < kCutInWindow_s && (ttc_s < kCutInTtc_s || gap_m < kCutInGap_m);
    }
  };
  std::map<std::string, int> lane_;  // simulator lane index of each OV at the last call
  std::map<std::string, CutIn> cut_in_;
};

// OVs that left the simulation, or moved further in one step than they could drive, without a scheduled
// event saying so (SUMO removes or teleports a vehicle it considers stuck): each becomes an incident.
class IncidentWatch {
 public:
  // A scheduled event removes or teleports `id`: its next disappearance or jump is no incident.
  void expectGone(const std::string& id) { expected_gone_.insert(id); }
  void expectJump(const std::string& id) { expected_jump_.insert(id); }
  // Adds an incident to `recorder` for each OV of the last call that is gone or jumped (dt_s since then).
  void notice(const std::vector<prediction::ObstacleState>& ovs, double t_s, double dt_s, MetricsRecorder& recorder);

 private:
  struct Seen {
    std::string id;
    geometry::Vec2 centre = geometry::Vec2::Zero();
    bool present = false;  // in this call's OVs
  };
  std::vector<Seen> last_;  // the OVs of the last call, sorted by id
  std::set<std::string> expected_gone_;
  std::set<std::string> expected_jump_;
};

// Turns (road, the ego's true state, the OVs) into the step's StepSample, with what it needs of the steps
// before: the progress since the last sample, the acceleration and steering rate over the step, the
// Frenet hint, the cut-ins of the FaultJudge.
class StepJudge {
 public:
  // start: the ego's state before the first step; step_s: the loop's step [s].
  StepJudge(const road::Road& road, const model::VehicleGeometry& g, int preferred_lane, double step_s,
            const model::State& start);

  // The sample at t_s of the ego in true state x among `ovs` (lanes[i]: the simulator's lane of ovs[i];
  // sumo_colliding: the OVs the simulator reported in contact with the ego).
  StepSample measure(double t_s, const model::State& x, const std::vector<prediction::ObstacleState>& ovs,
                     const std::vector<int>& lanes, const std::vector<std::string>& sumo_colliding);

  // Of the last measure(), for the trace: the body centre's Frenet point, the nearest OV (index into its
  // ovs, -1 with none) and the leader in the ego's lane (the one of the TTC).
  const road::FrenetPoint& frenet() const { return f_; }
  int nearestIndex() const { return nearest_; }
  const planner::Leader& leader() const { return leader_; }

 private:
  const road::Road& road_;
  model::VehicleGeometry g_;
  int preferred_lane_;
  double dt_s_;
  model::State x_prev_;
  double last_s_;
  int hint_ = -1;
  std::array<int, 4> corner_hints_{-1, -1, -1, -1};  // the road cells of the ego box's corners
  FaultJudge faults_;
  road::FrenetPoint f_;
  int nearest_ = -1;
  planner::Leader leader_;

  void contacts(const geometry::OrientedBox& ego, const std::vector<prediction::ObstacleState>& ovs,
                const std::vector<std::string>& sumo_colliding, StepSample& s);
};

}  // namespace pfdrive::eval
