#pragma once
// The names of the controllers that track a planner's plan: one table, read by the scenario loader
// (ego.driver.controller), the command line (--controller and its help text), the app's factory
// (app/fault_injection.cpp) and the metrics. Names only: the scenario library reads it without Ipopt.
#include <array>
#include <string_view>

#include "common/name_table.hpp"

namespace pfdrive::control {

enum class ControllerKind { kNmpc, kFeedforward };

struct ControllerInfo {
  std::string_view name;  // --controller, ego.driver.controller, metrics.json's planner.controller
  ControllerKind kind;
  std::string_view description;  // one line, for --help
};

inline constexpr std::array<ControllerInfo, 2> kControllers = {{
    {"nmpc", ControllerKind::kNmpc, "Ipopt's NMPC, every step"},
    {"feedforward", ControllerKind::kFeedforward, "the plan's own inputs"},
}};

inline const ControllerInfo* findController(std::string_view name) { return findByName(kControllers, name); }

// The name of a kind ("nmpc").
inline constexpr std::string_view controllerName(ControllerKind kind) {
  for (const ControllerInfo& c : kControllers) {
    if (c.kind == kind) return c.name;
  }
  return {};
}

}  // namespace pfdrive::control
