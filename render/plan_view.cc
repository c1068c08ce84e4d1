// SPDX-License-Identifier: Apache-2.0
#include "render/plan_view.h"

#include <fmt/format.h>

#include <optional>
#include <utility>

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
    const auto& children = plan.goals[item.goal].children;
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

// Goals per level below the drawn roots (the plan's root and the
// template's), and how many of them have sub-goals: a fold at a level
// turns each of those into one group node. Same walk as ShowSubtree.
struct Levels {
  std::vector<size_t> goals;
  std::vector<size_t> parents;
};

Levels CountLevels(const Plan& plan) {
  Levels levels;
  const size_t n = plan.goals.size();
  if (n == 0) return levels;
  std::vector<std::pair<GoalIndex, uint32_t>> stack{{0, 0}};
  if (plan.targets && plan.targets->root < n && plan.targets->root != 0) {
    stack.emplace_back(plan.targets->root, 0);
  }
  while (!stack.empty()) {
    const auto [goal, level] = stack.back();
    stack.pop_back();
    if (levels.goals.size() <= level) {
      levels.goals.resize(level + 1);
      levels.parents.resize(level + 1);
    }
    ++levels.goals[level];
    bool parent = false;
    for (GoalIndex child : plan.goals[goal].children) {
      if (child > goal && child < n) {
        stack.emplace_back(child, level + 1);
        parent = true;
      }
    }
    if (parent) ++levels.parents[level];
  }
  return levels;
}

size_t NodesAt(const Levels& levels, std::optional<uint32_t> depth) {
  size_t nodes = 0;
  for (size_t d = 0; d < levels.goals.size() && (!depth || d <= *depth); ++d) {
    nodes += levels.goals[d];
  }
  if (depth && *depth < levels.parents.size()) nodes += levels.parents[*depth];
  return nodes;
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

size_t GoalNodes(const Plan& plan, std::optional<uint32_t> depth) {
  return NodesAt(CountLevels(plan), depth);
}

std::optional<uint32_t> DepthWithin(const Plan& plan, uint32_t max_nodes) {
  if (max_nodes == 0) return std::nullopt;
  const Levels levels = CountLevels(plan);
  if (NodesAt(levels, std::nullopt) <= max_nodes) return std::nullopt;
  // Folding deeper never draws fewer nodes (each group becomes its goal's
  // sub-goals, at least one), so the first depth over budget ends it.
  uint32_t depth = 0;
  while (depth + 1 < levels.goals.size() &&
         NodesAt(levels, depth + 1) <= max_nodes) {
    ++depth;
  }
  return depth;
}

bool FoldToBudget(const Plan& plan, uint32_t max_nodes, RenderOptions& options,
                  DiagnosticSink& sink) {
  if (options.focus != kNone || options.depth || plan.goals.empty()) {
    return false;
  }
  const std::optional<uint32_t> depth = DepthWithin(plan, max_nodes);
  if (!depth) return false;
  options.depth = depth;
  options.auto_folded = true;
  Diagnostic note = MakeDiagnostic<Code::kDrawingFolded>(
      plan.file, plan.goals[0].loc, plan.goals.size(), max_nodes, *depth,
      GoalNodes(plan, depth));
  note.help =
      "--depth N or --focus GOAL choose what to draw; --max-nodes 0 draws "
      "every goal";
  sink.Report(std::move(note));
  return true;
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
