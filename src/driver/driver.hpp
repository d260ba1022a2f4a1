#pragma once
// An ego driver acts every simulation step: it sees the ego state, the road and the OVs, and returns the
// inputs u = [a, delta_dot] for the next step. The loop clamps them to the limits (2) before the plant
// uses them.
#include <string>
#include <vector>

#include "model/vehicle_model.hpp"
#include "prediction/prediction.hpp"
#include "road/road.hpp"

namespace pfdrive::driver {

struct Observation {
  double t_s = 0.0;                            // time since the run started
  model::State ego = model::State::Zero();     // rear-axle reference
  std::vector<prediction::ObstacleState> ovs;  // every OV SUMO has now
};

class Driver {
 public:
  virtual ~Driver() = default;
  virtual std::string name() const = 0;
  virtual model::Input act(const Observation& obs) = 0;
};

}  // namespace pfdrive::driver
