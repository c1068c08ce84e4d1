// SPDX-License-Identifier: Apache-2.0
#include "render/plan_view.h"

#include <fmt/format.h>

#include <optional>

namespace biimaps::render {
namespace {

// Marks the subtree of `root` (pre-order, explicit stack): goals up to
// `limit` levels below the root are drawn, deeper ones are folded into
// their ancestor at the limit. Children that break the index order of
// plan.h are skipped, so a malformed plan cannot loop.
void ShowSubtree(const Plan& plan, GoalIndex root,
                 std::optional<uint32_t> limit, PlanView& view) {
  struct Item {
    GoalIndex goal;
    uint32_t level;
    GoalIndex owner;  // the group it folds into, kNone: drawn
  };
  std::vector<Item> stack{{root, 0, kNone}};
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    GoalIndex owner = item.owner;
    if (owner != kNone) {
      view.role[item.goal] = Role::kCollapsed;
      view.group[item.goal] = owner;
      ++view.folded[owner];
    } else {
      view.role[item.goal] = Role::kGoal;
      if (limit && item.level >= *limit) owner = item.goal;
    }
    const std::vector<GoalIndex>& children = plan.goals[item.goal].children;
    for (size_t k = children.size(); k-- > 0;) {
      const GoalIndex child = children[k];
      if (child > item.goal && child < plan.goals.size()) {
        stack.push_back({child, item.level + 1, owner});
      }
    }
  }
}

void AddContext(const Plan& plan, GoalIndex focus, PlanView& view) {
  const size_t n = plan.goals.size();
  std::vector<bool> inside(n);
  for (GoalIndex g = 0; g < n; ++g) inside[g] = view.role[g] != Role::kHidden;
  const auto show = [&](GoalIndex g) {
    if (view.role[g] == Role::kHidden) view.role[g] = Role::kContext;
  };
  // Ancestors, for orientation. Parents have smaller indices (plan.h).
  for (GoalIndex child = focus, g = plan.goals[focus].parent; g < child;
       child = g, g = plan.goals[g].parent) {
    show(g);
  }
  for (GoalIndex u = 0; u < n; ++u) {
    for (GoalIndex t : DependencyGoals(plan, u)) {
      if (inside[u] == inside[t]) continue;
      show(inside[u] ? t : u);
    }
  }
}

}  // namespace

PlanView BuildView(const Plan& plan, const RenderOptions& options) {
  const size_t n = plan.goals.size();
  PlanView view;
  view.role.assign(n, Role::kHidden);
  view.group.assign(n, kNone);
  view.folded.assign(n, 0);
  if (n == 0) return view;
  if (options.focus < n) {
    view.focused = true;
    ShowSubtree(plan, options.focus, options.depth, view);
    AddContext(plan, options.focus, view);
    return view;
  }
  ShowSubtree(plan, 0, options.depth, view);
  if (plan.targets && plan.targets->root < n && plan.targets->root != 0) {
    ShowSubtree(plan, plan.targets->root, options.depth, view);
  }
  return view;
}

std::string NodeId(const PlanView& view, GoalIndex g) {
  if (g >= view.role.size()) return "";
  switch (view.role[g]) {
    case Role::kHidden:
      return "";
    case Role::kGoal:
    case Role::kContext:
      return fmt::format("g{}", g);
    case Role::kCollapsed:
      return fmt::format("c{}", view.group[g]);
  }
  return "";
}

std::vector<GoalIndex> DependencyGoals(const Plan& plan, GoalIndex g) {
  std::vector<GoalIndex> goals;
  const Goal& goal = plan.goals[g];
  std::vector<ExprIndex> stack(goal.dependencies.rbegin(),
                               goal.dependencies.rend());
  while (!stack.empty()) {
    const ExprIndex index = stack.back();
    stack.pop_back();
    if (index >= plan.exprs.size()) continue;
    const Expr& e = plan.exprs[index];
    if (e.kind == ExprKind::kCompleted && !e.is_this &&
        e.goal < plan.goals.size()) {
      goals.push_back(e.goal);
    }
    for (size_t k = e.children.size(); k-- > 0;) {
      const ExprIndex child = e.children[k];
      if (child > index) stack.push_back(child);
    }
  }
  return goals;
}

}  // namespace biimaps::render
