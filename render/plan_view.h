// SPDX-License-Identifier: Apache-2.0
// Which goals a diagram draws and how: the selection that --focus and
// --depth make, computed once so the DOT writer only has to print it.
#ifndef BIIMAPS_RENDER_PLAN_VIEW_H_
#define BIIMAPS_RENDER_PLAN_VIEW_H_

#include <cstdint>
#include <string>
#include <vector>

#include "compiler/plan.h"
#include "render/render_options.h"

namespace biimaps::render {

enum class Role : uint8_t {
  kHidden,     // not drawn
  kGoal,       // drawn as itself
  kContext,    // drawn as itself, greyed: outside the focus subtree
  kCollapsed,  // folded into the group node of goal `group`
};

struct PlanView {
  std::vector<Role> role;        // per goal
  std::vector<GoalIndex> group;  // per kCollapsed goal: the group's owner
  std::vector<uint32_t> folded;  // per goal: descendants folded under it
  bool focused = false;          // options.focus was set
};

// REQUIRES: options.focus is kNone or a goal of `plan`. Iterative.
PlanView BuildView(const Plan& plan, const RenderOptions& options);

// The DOT node that stands for goal `g` ("g3", or "c1" for a goal folded
// into goal 1's group); "" when it is not drawn.
std::string NodeId(const PlanView& view, GoalIndex g);

// Goals that the dependencies of goal `g` name, in expression order;
// unresolved references are left out.
std::vector<GoalIndex> DependencyGoals(const Plan& plan, GoalIndex g);

}  // namespace biimaps::render

#endif  // BIIMAPS_RENDER_PLAN_VIEW_H_
