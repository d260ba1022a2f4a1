#pragma once
// The ego plant: the vehicle that really moves, with a configurable mismatch against the planner's model.
//
// Off (the default) it is exactly model::step with the inputs clamped to the limits. On, it adds what made
// the paper's executed motion differ from the plan (Sec. V-B): a first-order actuator lag on the steering
// angle and on the speed (the commanded delta and v, integrated from delta_dot and a, are followed with
// time constants tau_delta and tau_v), a constant offset between the commanded and the real steering
// angle, and optional Gaussian noise on the measured state. The state's delta is the wheels' real angle.
// The kinematics are still model::step; only its inputs and the reported state differ.
#include <cstdint>
#include <random>

#include "model/vehicle_model.hpp"

namespace pfdrive::model {

struct PlantMismatch {
  double steer_time_constant_s = 0.0;  // tau_delta; 0 = no lag
  double speed_time_constant_s = 0.0;  // tau_v; 0 = no lag
  double steer_offset_rad = 0.0;       // real steering angle minus the commanded one
  double noise_position_m = 0.0;       // standard deviations of the measurement noise
  double noise_heading_rad = 0.0;
  double noise_speed_mps = 0.0;
  double noise_steer_rad = 0.0;

  bool any() const {
    return steer_time_constant_s > 0.0 || speed_time_constant_s > 0.0 || steer_offset_rad != 0.0 || noisy();
  }
  bool noisy() const {
    return noise_position_m > 0.0 || noise_heading_rad > 0.0 || noise_speed_mps > 0.0 || noise_steer_rad > 0.0;
  }
};

class Plant {
 public:
  Plant(const VehicleParams& params, const PlantMismatch& mismatch, const State& start, std::uint64_t seed);

  // Applies u (clamped to the limits against the commanded state) for dt.
  void step(const Input& u, double dt);
  // The true state (what SUMO shows).
  const State& state() const { return x_; }
  // What the ego's own sensors report: the true state plus noise. Drawn once per step.
  const State& measured() const { return measured_; }

 private:
  VehicleParams p_;
  PlantMismatch m_;
  State x_;           // true state; x_[kDelta] is the steering angle the wheels really have
  double delta_cmd_;  // commanded steering angle (the integral of delta_dot)
  double v_cmd_;      // commanded speed (the integral of a)
  State measured_;
  std::mt19937_64 rng_;
  void measure();
};

}  // namespace pfdrive::model
