#pragma once
// The ego's driver for a planner of the table (planner/registry.hpp): lanekeep drives by itself; every other
// planner is run by the plan follower on the receding-horizon schedule of ego.driver.pf, with the tracker
// of `controller` and the scenario's injected planner and NMPC faults. One case per planner kind: a kind
// without one does not compile.
#include <memory>
#include <string>

#include "driver/driver.hpp"
#include "driver/plan_follower.hpp"
#include "planner/registry.hpp"
#include "road/road.hpp"
#include "scenario/scenario.hpp"

namespace pfdrive::app {

struct DriverSetup {
  std::unique_ptr<driver::Driver> driver;
  driver::PlanFollower* follower = nullptr;  // set when the driver runs a planner
  bool sumo_drives = false;                  // the `sumo` driver: SUMO's models move the ego, not ours
};

// record_particles: the PF planner keeps each call's particles (particles.csv, the live view); threads: the
// threads its waves of calls run on.
DriverSetup makeDriver(const planner::PlannerInfo& info, const std::string& controller, const scenario::Scenario& s,
                       const road::Road& road, bool record_particles, int threads = 1);

// The speed the ego is asked to keep [m/s] (the metrics' nominal speed): lanekeep's desired speed within
// the vehicle's top speed, else the planner's v_nom.
double nominalSpeedMps(const planner::PlannerInfo& info, const scenario::Scenario& s);

// True when the run repeats bit for bit, reading no clock: lanekeep, or a planner on the deterministic budget.
bool repeatable(const planner::PlannerInfo& info, const scenario::Scenario& s);

}  // namespace pfdrive::app
