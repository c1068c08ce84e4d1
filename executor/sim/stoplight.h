// SPDX-License-Identifier: Apache-2.0
// The baseline of the paper's experiment: a stoplight system
// (docs/stoplight.md). Each vehicle runs its script (stoplight_script.h:
// the default rule's or the user's), one step after another:
//   - the start: nobody starts until it has heard every other vehicle;
//   - a stoplight point: it waits until it has heard, since reaching the
//     point, a status report from every other vehicle taking part;
//   - a goal: it waits until the goal's dependencies are known complete
//     (or the goal is known done or no longer needed, then skips it), and
//     executes it to the end: no second thoughts.
// Vehicles whose role takes targets take them as they come: the nearest
// known target no report says is done or taken, chosen in their own
// transmit slot so the claim goes out at once, and never reconsidered
// (no reconciliation: a lost claim means two inspectors on one target).
// Role "inspect" takes targets before its steps, "both" after them.
// Reports of one mine by several vehicles are merged as BIIMAPS merges
// them (BlackboardOptions::same_target_radius_m = kSameContactMetres). A
// vehicle that takes targets ends when every other vehicle's script is
// known complete and no target is left; a surveyor when its script is.
// Floating goals (leak, battery) are event handlers, as in script systems.
#ifndef BIIMAPS_EXECUTOR_SIM_STOPLIGHT_H_
#define BIIMAPS_EXECUTOR_SIM_STOPLIGHT_H_

#include <memory>
#include <vector>

#include "executor/goal_graph.h"
#include "executor/sim/controller.h"
#include "executor/sim/stoplight_script.h"

namespace biimaps::executor::sim {

// REQUIRES: script scripts exactly `vehicles` vehicles and outlives the
// controller; `initial` is a goal state of the plan that has had no input
// yet (Blackboard's REQUIRES). The board starts from a copy of it and
// evaluates in its mode.
std::unique_ptr<Controller> MakeStoplightController(
    const GoalState& initial, uint32_t self, uint32_t vehicles,
    const StoplightScript& script);

}  // namespace biimaps::executor::sim

#endif  // BIIMAPS_EXECUTOR_SIM_STOPLIGHT_H_
