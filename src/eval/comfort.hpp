#pragma once
// Comfort of the executed motion as nuPlan judges it (its ego_is_comfortable metric): longitudinal
// acceleration, lateral acceleration, longitudinal jerk, jerk magnitude, yaw rate and yaw acceleration, each
// held to nuPlan's bound (ComfortBounds).
//
// Input: the ego's true state at every step (the plant's, not the noisy measurement the driver sees): time t,
// speed v of the rear-axle centre, heading psi. Differences of successive 25 ms samples are no measure of
// comfort: the tracker changes its input every control period, and a step of the acceleration over one
// sample reads as tens of m/s^3 of jerk. So every derivative here is a centred difference over a window of
// 2h = 0.5 s (nuPlan smooths with a Savitzky-Golay filter of order 2 instead; both average over about half a
// second):
//   a(t)     = (v(t+h) - v(t-h)) / 2h            longitudinal acceleration [m/s^2]
//   r(t)     = (psi(t+h) - psi(t-h)) / 2h        yaw rate [rad/s], psi unwrapped
//   a_lat(t) = v(t) r(t)                         lateral acceleration of the rear-axle centre [m/s^2]
//   j(t)     = (a(t+h) - a(t-h)) / 2h            longitudinal jerk [m/s^3]
//   |J|(t)   = |(j(t), (a_lat(t+h) - a_lat(t-h)) / 2h)|   jerk magnitude [m/s^3]
//   r'(t)    = (r(t+h) - r(t-h)) / 2h            yaw acceleration [rad/s^2]
// h is n = round(0.25 s / step) steps (10 at 25 ms), and each difference divides by its samples' own time
// difference. The first derivatives exist from n steps after the start to n before the end, the second ones
// from 2n to 2n: what the filter sees of a run's first and last 0.25 s (0.5 s) is in the neighbouring
// values. A window's difference is the mean of the derivative over it: an acceleration step of Δa reads as a
// ramp over 0.5 s, a jerk of Δa / 0.5 s.
//
// Emergencies (a brake fallback, a cut-in the ego could not have avoided) may exceed the bounds: a sample
// marked exempt puts every derivative whose window reaches it (within h of a first derivative's centre, 2h of
// a second one's) into exceptions() instead of summary(). total() has them all.
//
// Memory: a ring buffer of the last 4n + 1 samples, sized once; nothing is allocated per sample.
#include <string>
#include <vector>

namespace pfdrive::eval {

// nuPlan's bounds (nuplan-devkit, ego_is_comfortable).
struct ComfortBounds {
  double min_lon_accel_mps2 = -4.05;
  double max_lon_accel_mps2 = 2.40;
  double max_abs_lat_accel_mps2 = 4.89;
  double max_abs_lon_jerk_mps3 = 4.13;
  double max_abs_jerk_mps3 = 8.37;  // magnitude of the jerk vector (longitudinal, lateral)
  double max_abs_yaw_rate_rad_s = 0.95;
  double max_abs_yaw_accel_rad_s2 = 1.93;
};

// Extremes of the filtered values over a run; 0 where the run was too short to have any.
struct ComfortSummary {
  double window_s = 0.0;   // 2h as used: 2n steps
  long accel_samples = 0;  // samples with a first derivative
  long jerk_samples = 0;   // samples with a second derivative
  double lon_accel_min_mps2 = 0.0;
  double lon_accel_max_mps2 = 0.0;
  double lat_accel_max_abs_mps2 = 0.0;
  double lon_jerk_max_abs_mps3 = 0.0;
  double jerk_max_abs_mps3 = 0.0;
  double yaw_rate_max_abs_rad_s = 0.0;
  double yaw_accel_max_abs_rad_s2 = 0.0;
};

// The bounds s exceeds, each as "<key> <value> <op> <bound>" (the keys of metrics.json's comfort block);
// empty: comfortable.
std::vector<std::string> exceededComfortBounds(const ComfortSummary& s, const ComfortBounds& b = {});

class ComfortFilter {
 public:
  static constexpr double kWindowS = 0.5;
  explicit ComfortFilter(double step_s);
  // One sample of the executed motion: time [s], speed [m/s], heading [rad] (wrapped or not); exempt: in an
  // emergency.
  void add(double t_s, double speed_mps, double yaw_rad, bool exempt = false);
  // Outside the emergencies: what the bounds are held to.
  const ComfortSummary& summary() const { return s_; }
  // Inside them, and over the whole run.
  const ComfortSummary& exceptions() const { return exempt_; }
  const ComfortSummary& total() const { return total_; }
  int halfWindowSteps() const { return n_; }

 private:
  struct Sample {
    double t_s;
    double v_mps;
    double psi_rad;  // unwrapped
  };
  int n_;
  std::vector<Sample> ring_;  // the last 4n + 1 samples; ring_[head_] is the newest
  std::size_t head_ = 0;
  long count_ = 0;
  double last_raw_psi_ = 0.0;
  double psi_unwrapped_ = 0.0;
  double last_exempt_t_s_ = -1e300;  // the newest exempt sample's time
  ComfortSummary s_, exempt_, total_;

  // Into `into`: a first-derivative sample (a, a_lat, r), or a second-derivative one (j_lon, |J|, r').
  static void addFirst(ComfortSummary& into, double a, double a_lat, double r);
  static void addSecond(ComfortSummary& into, double j_lon, double j_abs, double r_dot);

  // The sample k steps before the newest (k < count_, k <= 4n).
  const Sample& ago(int k) const;
  // Centred first differences at k steps before the newest: speed (a) and heading (r).
  double accelAt(int k) const;
  double yawRateAt(int k) const;
};

}  // namespace pfdrive::eval
