#include "planner/planner.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/box.hpp"

namespace pfdrive::planner {

const char* modeName(Mode m) {
  switch (m) {
    case Mode::kStop:
      return "S";
    case Mode::kStayLane:
      return "SL";
    case Mode::kChangeLeft:
      return "CLL";
    case Mode::kChangeRight:
      return "CLR";
  }
  return "?";
}

const char* statusName(PlanStatus s) {
  switch (s) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kKeptCommitted:
      return "kept_committed";
    case PlanStatus::kFallbackBrake:
      return "fallback_brake";
  }
  return "?";
}

model::Input Trajectory::inputAt(double t) const {
  if (u.empty()) return model::Input::Zero();
  const double k = std::floor((t - t0_s) / dt_s + 1e-9);
  const auto i = static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(u.size() - 1)));
  return u[i];
}

model::State Trajectory::stateAt(double t) const {
  if (x.empty()) return model::State::Zero();
  const double r = std::clamp((t - t0_s) / dt_s, 0.0, static_cast<double>(x.size() - 1));
  const auto i = static_cast<std::size_t>(std::floor(r));
  if (i + 1 >= x.size()) return x.back();
  const double a = r - static_cast<double>(i);
  model::State out = (1.0 - a) * x[i] + a * x[i + 1];
  out[model::kPsi] = x[i][model::kPsi] + a * geometry::wrapAngle(x[i + 1][model::kPsi] - x[i][model::kPsi]);
  return out;
}

}  // namespace pfdrive::planner
