#pragma once
// Parameters of the NMPC tracker (control/nmpc_tracker.hpp), plain data with units; read from the
// scenario's ego.driver.nmpc. No Ipopt here: the scenario gathers these without linking the solver.

namespace pfdrive::control {

struct NmpcParams {
  int horizon_steps = 10;           // N: shooting intervals over the horizon
  double step_s = 0.1;              // length of one interval [s] (horizon N * step_s = 1 s)
  double control_period_s = 0.025;  // how long the returned input is applied [s] (warm-start shift, clamp)
  // A new solve at most this often [s] while the plan stays the same; in the periods between, the last
  // solution's input at the new time (the NMPC's own inputs are held step_s anyway). control_period_s or
  // less solves every period.
  double solve_period_s = 0.025;
  // Cost weights, per squared residual in SI units.
  double w_position = 1.0;    // [1/m^2]
  double w_heading = 1.0;     // [1/rad^2]
  double w_speed = 1.0;       // [1/(m/s)^2]
  double w_steer = 1.0;       // [1/rad^2] delta against the plan's steering angle
  double w_accel = 0.1;       // [1/(m/s^2)^2]
  double w_steer_rate = 1.0;  // [1/(rad/s)^2]
  // On the change of the input between successive intervals, and from the input applied last to u_0: a
  // tracker that re-solves every period from a noisy, lagging measurement otherwise moves its input to and
  // fro to chase the residuals.
  double w_accel_change = 15.0;       // [1/(m/s^2)^2]
  double w_steer_rate_change = 10.0;  // [1/(rad/s)^2]
  // The lateral acceleration the tracker may steer to (v^2 tan(delta) / L), below the vehicle's limit: the
  // plans keep the PF planner's comfort limit (3.8 m/s^2), and the tracker's corrections stay near it, with
  // room for the wheels' overshoot through the noise of the measured angle and speed.
  double max_lat_accel_mps2 = 3.9;
  // The time constant of the steering actuator [s] (as Autoware's MPC has it): the wheels lag the command,
  // so the lateral bound holds the angle the command will bring them to, not the angle they have now.
  double steer_lag_s = 0.1;
  int max_iterations = 30;  // Ipopt max_iter; 0 makes every solve fail (test hook for the fallback)
  // Real-time mode only: a solve also stops once it has used max_cpu_s of process CPU time (checked
  // between Ipopt iterations). Off (the deterministic mode), max_iterations alone bounds a solve and no
  // clock takes part in any decision, so a run does the same on any machine under any load.
  bool cpu_cap = false;
  double max_cpu_s = 0.01;  // [s], with cpu_cap
  // Ipopt tol: the KKT error, whose dual part decides (constraint violation and complementarity <= 1e-4
  // apart from it). At 1e-3 a warm solve after a measured state 2 cm off takes 1.7 Newton iterations on
  // the traffic jam, against 2.06 at 1e-4, with the same tracking errors (seeds 1-5); the step the second
  // iteration would take is ~1e-4 in any variable.
  double tolerance = 1e-3;
  bool warm_start = true;  // shift the previous primal-dual solution into the next solve
};

}  // namespace pfdrive::control
