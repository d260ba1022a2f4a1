#pragma once
// The names of planners and of planning budgets: one table of each, as OMPL lists its planners once. The
// scenario loader checks ego.driver.name and ego.driver.pf.budget.mode against them, the command line
// --planner, --planners and --budget (and their help texts), and the app's factory (app/drivers.cpp) has
// one case per planner kind. Names and descriptions only, no planner code: the scenario library reads
// this header without linking a planner, OMPL or Ipopt.
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "common/name_table.hpp"
#include "planner/planner.hpp"

namespace pfdrive::planner {

// What builds the ego's driver (app/drivers.cpp switches over it).
enum class PlannerKind { kLaneKeep, kPf, kRrt, kSst, kRrtStar, kSumo };

struct PlannerInfo {
  std::string_view name;  // --planner, --planners, ego.driver.name
  PlannerKind kind;
  std::string_view params;       // the scenario block that configures it
  std::string_view description;  // one line, for --help
  bool budgeted = true;          // plans each cycle under the Budget (a bench's --budgets sweeps it)
};

inline constexpr std::array<PlannerInfo, 6> kPlanners = {{
    {"lanekeep", PlannerKind::kLaneKeep, "ego.driver.lanekeep",
     "lane following with IDM car following; never overtakes", false},
    {"pf", PlannerKind::kPf, "ego.driver.pf", "the particle-filter planner"},
    {"rrt", PlannerKind::kRrt, "ego.driver.pf", "OMPL's kinodynamic RRT on the PF planner's problem"},
    {"sst", PlannerKind::kSst, "ego.driver.pf", "OMPL's SST on the PF planner's problem"},
    {"rrtstar", PlannerKind::kRrtStar, "ego.driver.pf", "OMPL's RRT* path with a speed profile"},
    {"sumo", PlannerKind::kSumo, "ego.driver.sumo",
     "SUMO's own car-following and lane-change models drive the ego, as any vehicle of SUMO's", false},
}};

// The entry named `name`; nullptr when there is none.
inline const PlannerInfo* findPlanner(std::string_view name) { return findByName(kPlanners, name); }

// How much a planning cycle may compute (Budget::Kind), by the name of --budget and
// ego.driver.pf.budget.mode.
struct BudgetModeInfo {
  std::string_view name;
  Budget::Kind kind;
  std::string_view description;  // one line, for --help
};

inline constexpr std::array<BudgetModeInfo, 2> kBudgetModes = {{
    {"deterministic", Budget::Kind::kDeterministic,
     "a fixed number of Algorithm-2 calls or planner iterations per cycle; runs repeat bit for bit"},
    {"realtime", Budget::Kind::kRealTime, "the paper's wall-clock delta-t per cycle"},
}};

inline const BudgetModeInfo* findBudgetMode(std::string_view name) { return findByName(kBudgetModes, name); }

using pfdrive::joinedNames;
using pfdrive::namesOf;

}  // namespace pfdrive::planner
