// SPDX-License-Identifier: Apache-2.0
// Which goals a diagram draws and how: the selection that --focus and
// --depth make, computed once so the DOT writer only has to print it.
#ifndef BIIMAPS_RENDER_PLAN_VIEW_H_
#define BIIMAPS_RENDER_PLAN_VIEW_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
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

// Goal nodes (goals drawn as themselves and folded groups) of a drawing
// of the whole plan folded at `depth` (RenderOptions::depth; nullopt:
// unfolded, every goal). The same count BuildView's view gives.
size_t GoalNodes(const Plan& plan, std::optional<uint32_t> depth);

// The deepest fold at which a drawing of the whole plan has at most
// `max_nodes` goal nodes: 0 when even the roots with one group each do
// not fit. nullopt when no fold is needed: max_nodes is 0 (no budget) or
// the plan has at most max_nodes goals. Iterative, linear in the goals.
std::optional<uint32_t> DepthWithin(const Plan& plan, uint32_t max_nodes);

// Folds a big plan so its drawing stays readable (docs/render.md, "Big
// plans"): when `options` draws the whole plan unfolded (no focus, no
// depth) and DepthWithin(plan, max_nodes) says it must fold, sets
// options.depth and options.auto_folded and reports a BIM901 note at the
// root goal, naming the fold and how to choose another. Returns whether
// it folded.
bool FoldToBudget(const Plan& plan, uint32_t max_nodes, RenderOptions& options,
                  DiagnosticSink& sink);

}  // namespace biimaps::render

#endif  // BIIMAPS_RENDER_PLAN_VIEW_H_
