#include "app/drivers.hpp"

#include <algorithm>
#include <stdexcept>

#include "app/fault_injection.hpp"
#include "baselines/ompl_planners.hpp"
#include "driver/lanekeep.hpp"
#include "planner/pf/pf_planner.hpp"

// A planner kind of the table without its case in makeDriver is a compile error, not a warning.
#pragma GCC diagnostic error "-Wswitch"

namespace pfdrive::app {

namespace {

// The plan follower around `p`: the schedule, budget and v_nom of ego.driver.pf for every planner.
DriverSetup following(std::unique_ptr<planner::Planner> p, const std::string& controller, const scenario::Scenario& s,
                      const road::Road& road) {
  if (TimeWindows silent = faultWindows(s, scenario::FaultKind::kPlannerSilent); !silent.empty()) {
    p = std::make_unique<SilencedPlanner>(std::move(p), std::move(silent));
  }
  const planner::PfParams& pf = s.ego.driver.pf;
  auto follower = std::make_unique<driver::PlanFollower>(
      road, s.ego.vehicle, std::move(p), driver::PlanSchedule(pf, pf.margins, s.step_s), pf.budget, s.preferred_lane,
      pf.nominal_speed_mps, s.ego.driver.prediction, makeTracker(controller, s));
  DriverSetup out;
  out.follower = follower.get();
  out.driver = std::move(follower);
  return out;
}

// The `sumo` driver asks nothing of pfdrive's model: SUMO moves the ego (the loop reads it back).
class SumoDriven final : public driver::Driver {
 public:
  std::string name() const override { return "sumo"; }
  model::Input act(const driver::Observation&) override { return model::Input::Zero(); }
};

}  // namespace

DriverSetup makeDriver(const planner::PlannerInfo& info, const std::string& controller, const scenario::Scenario& s,
                       const road::Road& road, bool record_particles, int threads) {
  switch (info.kind) {
    case planner::PlannerKind::kLaneKeep: {
      DriverSetup out;
      out.driver = std::make_unique<driver::LaneKeep>(road, s.ego.vehicle, s.ego.driver.lanekeep, s.preferred_lane);
      return out;
    }
    case planner::PlannerKind::kPf: {
      auto pf = std::make_unique<planner::PfPlanner>(s.ego.driver.pf, s.ego.vehicle, s.seed);
      pf->recordParticles(record_particles);
      pf->setThreads(threads);
      return following(std::move(pf), controller, s, road);
    }
    case planner::PlannerKind::kRrt:
    case planner::PlannerKind::kSst:
    case planner::PlannerKind::kRrtStar:
      // The baselines plan the same problem on the same schedule under the same budget.
      return following(baselines::makeOmplPlanner(std::string(info.name), s.ego.driver.pf, s.ego.vehicle, s.seed),
                       controller, s, road);
    case planner::PlannerKind::kSumo: {
      DriverSetup out;
      out.driver = std::make_unique<SumoDriven>();
      out.sumo_drives = true;
      return out;
    }
  }
  throw std::logic_error("makeDriver: planner kind of \"" + std::string(info.name) + "\" has no factory");
}

double nominalSpeedMps(const planner::PlannerInfo& info, const scenario::Scenario& s) {
  if (info.kind == planner::PlannerKind::kLaneKeep) {
    return std::min(s.ego.driver.lanekeep.desired_speed_mps, s.ego.vehicle.limits.max_speed_mps);
  }
  return s.ego.driver.pf.nominal_speed_mps;
}

bool repeatable(const planner::PlannerInfo& info, const scenario::Scenario& s) {
  return info.kind == planner::PlannerKind::kLaneKeep || info.kind == planner::PlannerKind::kSumo ||
         s.ego.driver.pf.budget.kind == planner::Budget::Kind::kDeterministic;
}

}  // namespace pfdrive::app
