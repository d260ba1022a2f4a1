#include "eval/comfort.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pfdrive::eval {

namespace {

double wrapPi(double a) { return std::remainder(a, 2.0 * M_PI); }

std::string describe(const char* key, double value, const char* op, double bound) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%s %.3f %s %.2f", key, value, op, bound);
  return buf;
}

}  // namespace

std::vector<std::string> exceededComfortBounds(const ComfortSummary& s, const ComfortBounds& b) {
  struct Check {
    const char* key;
    double value;
    bool below;  // the bound is a minimum
    double bound;
  };
  const Check checks[] = {
      {"lon_accel_min_mps2", s.lon_accel_min_mps2, true, b.min_lon_accel_mps2},
      {"lon_accel_max_mps2", s.lon_accel_max_mps2, false, b.max_lon_accel_mps2},
      {"lat_accel_max_abs_mps2", s.lat_accel_max_abs_mps2, false, b.max_abs_lat_accel_mps2},
      {"lon_jerk_max_abs_mps3", s.lon_jerk_max_abs_mps3, false, b.max_abs_lon_jerk_mps3},
      {"jerk_max_abs_mps3", s.jerk_max_abs_mps3, false, b.max_abs_jerk_mps3},
      {"yaw_rate_max_abs_rad_s", s.yaw_rate_max_abs_rad_s, false, b.max_abs_yaw_rate_rad_s},
      {"yaw_accel_max_abs_rad_s2", s.yaw_accel_max_abs_rad_s2, false, b.max_abs_yaw_accel_rad_s2},
  };
  std::vector<std::string> out;
  for (const Check& c : checks) {
    if (c.below ? c.value < c.bound : c.value > c.bound)
      out.push_back(describe(c.key, c.value, c.below ? "<" : ">", c.bound));
  }
  return out;
}

ComfortFilter::ComfortFilter(double step_s)
    : n_(std::max(1, static_cast<int>(std::lround(0.5 * kWindowS / step_s)))),
      ring_(static_cast<std::size_t>(4 * n_ + 1)) {
  s_.window_s = exempt_.window_s = total_.window_s = 2.0 * n_ * step_s;
}

const ComfortFilter::Sample& ComfortFilter::ago(int k) const {
  const std::size_t size = ring_.size();
  return ring_[(head_ + size - static_cast<std::size_t>(k)) % size];
}

// Centred on the sample k steps back: from n steps older to n steps newer.
double ComfortFilter::accelAt(int k) const {
  const Sample& newer = ago(k - n_);
  const Sample& older = ago(k + n_);
  return (newer.v_mps - older.v_mps) / (newer.t_s - older.t_s);
}

double ComfortFilter::yawRateAt(int k) const {
  const Sample& newer = ago(k - n_);
  const Sample& older = ago(k + n_);
  return (newer.psi_rad - older.psi_rad) / (newer.t_s - older.t_s);
}

void ComfortFilter::addFirst(ComfortSummary& into, double a, double a_lat, double r) {
  const bool first = into.accel_samples == 0;
  into.lon_accel_min_mps2 = first ? a : std::min(into.lon_accel_min_mps2, a);
  into.lon_accel_max_mps2 = first ? a : std::max(into.lon_accel_max_mps2, a);
  into.lat_accel_max_abs_mps2 = std::max(into.lat_accel_max_abs_mps2, std::abs(a_lat));
  into.yaw_rate_max_abs_rad_s = std::max(into.yaw_rate_max_abs_rad_s, std::abs(r));
  ++into.accel_samples;
}

void ComfortFilter::addSecond(ComfortSummary& into, double j_lon, double j_abs, double r_dot) {
  into.lon_jerk_max_abs_mps3 = std::max(into.lon_jerk_max_abs_mps3, std::abs(j_lon));
  into.jerk_max_abs_mps3 = std::max(into.jerk_max_abs_mps3, j_abs);
  into.yaw_accel_max_abs_rad_s2 = std::max(into.yaw_accel_max_abs_rad_s2, std::abs(r_dot));
  ++into.jerk_samples;
}

void ComfortFilter::add(double t_s, double speed_mps, double yaw_rad, bool exempt) {
  // Unwrap: the heading moves by far less than pi in one step.
  psi_unwrapped_ = count_ == 0 ? yaw_rad : psi_unwrapped_ + wrapPi(yaw_rad - last_raw_psi_);
  last_raw_psi_ = yaw_rad;
  if (count_ > 0) head_ = (head_ + 1) % ring_.size();
  ring_[head_] = {t_s, speed_mps, psi_unwrapped_};
  ++count_;
  if (exempt) last_exempt_t_s_ = t_s;
  // A derivative's window ends at the newest sample: it reaches an exempt one when that is no older than
  // the window's first sample.
  const auto window_exempt = [&](int span_steps) { return last_exempt_t_s_ >= ago(span_steps).t_s; };

  // First derivatives at the sample n steps back, once it has n samples on either side.
  if (count_ >= 2 * n_ + 1) {
    const double a = accelAt(n_);
    const double r = yawRateAt(n_);
    const double a_lat = ago(n_).v_mps * r;
    addFirst(window_exempt(2 * n_) ? exempt_ : s_, a, a_lat, r);
    addFirst(total_, a, a_lat, r);
  }
  // Second derivatives at the sample 2n steps back: differences of the first ones n steps either side.
  if (count_ >= 4 * n_ + 1) {
    const int newer = n_;
    const int older = 3 * n_;
    const double span_s = ago(newer).t_s - ago(older).t_s;
    const double r_newer = yawRateAt(newer);
    const double r_older = yawRateAt(older);
    const double j_lon = (accelAt(newer) - accelAt(older)) / span_s;
    const double j_lat = (ago(newer).v_mps * r_newer - ago(older).v_mps * r_older) / span_s;
    const double j_abs = std::hypot(j_lon, j_lat);
    const double r_dot = (r_newer - r_older) / span_s;
    addSecond(window_exempt(4 * n_) ? exempt_ : s_, j_lon, j_abs, r_dot);
    addSecond(total_, j_lon, j_abs, r_dot);
  }
}

}  // namespace pfdrive::eval
