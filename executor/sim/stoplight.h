// The baseline of the paper's experiment: a stoplight system. Before the
// mission, a script per vehicle is fixed from the plan, one role each:
// the inspectors are the vehicles that can inspect targets (the template's
// leaves) and do nothing else the plan asks, or, when no vehicle is that
// specialised, every vehicle that can inspect. Every static leaf goes to the
// vehicles that can do it and are not inspectors (or, when none can, to
// any that can), split in contiguous runs in document order, each
// vehicle's share proportional to its speed. Scripts synchronise at
// stoplights: nobody starts until it has heard every other vehicle, and a
// scripted goal waits until its dependencies are known complete.
// Inspectors take targets as they come (the nearest known one that no
// report says is done or taken), choosing in their own transmit slot so
// the claim goes out at once, and never reconsider once started (no
// reconciliation: a lost claim means two inspectors on one target). They
// end when every other vehicle's script is known complete and no target
// is left.
// Floating goals (leak, battery) are event handlers, as in script systems.
#ifndef BIIMAPS_EXECUTOR_SIM_STOPLIGHT_H_
#define BIIMAPS_EXECUTOR_SIM_STOPLIGHT_H_

#include <memory>
#include <vector>

#include "executor/goal_graph.h"
#include "executor/sim/controller.h"

namespace biimaps::executor::sim {

struct StoplightScript {
  std::vector<std::vector<NodeIndex>> steps;  // by vehicle, in order
  std::vector<bool> inspector;                // by vehicle
};

// Scripts for vehicles [0, vehicles) of `plan`'s fleet.
StoplightScript BuildStoplightScript(const Plan& plan, uint32_t vehicles);

// REQUIRES: script outlives the controller.
std::unique_ptr<Controller> MakeStoplightController(
    const Plan& plan, uint32_t self, uint32_t vehicles,
    const StoplightScript& script);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_STOPLIGHT_H_
