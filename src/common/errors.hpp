#pragma once
// pfdrive's own error types. Thrown at set-up, converted to exit codes in src/app:
// InputError -> 2 (bad input), SimulatorError -> 3 (the simulator failed).
#include <stdexcept>
#include <string>

namespace pfdrive {

// Bad user input. The message names the file and the key path or line, e.g.
// "scenarios/x.yaml: ovs[1].events[0].decel_mps2: must be > 0".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// SUMO refused to start, raised an error mid-run, or lost the ego.
class SimulatorError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace pfdrive
