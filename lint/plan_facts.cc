// SPDX-License-Identifier: Apache-2.0
#include "lint/plan_facts.h"

#include <algorithm>
#include <span>

namespace biimaps::lint {
namespace {

void MarkRoots(std::span<const ExprIndex> roots, ExprRole role,
               std::vector<ExprRole>& roles) {
  for (ExprIndex e : roots) {
    if (e < roles.size()) roles[e] = role;
  }
}

}  // namespace

PlanFacts::PlanFacts(const Plan& plan) {
  ComputeGoalFacts(plan);
  ComputeExprFacts(plan);
}

void PlanFacts::ComputeGoalFacts(const Plan& plan) {
  const auto goal_count = static_cast<GoalIndex>(plan.goals.size());
  parent.resize(goal_count);
  subtree_end.resize(goal_count);
  floating_scope.assign(goal_count, kNone);
  for (GoalIndex g = 0; g < goal_count; ++g) {
    parent[g] = plan.goals[g].parent;
    subtree_end[g] = g + 1;
  }
  if (plan.targets && plan.targets->root < goal_count &&
      plan.targets->root != 0 && parent[plan.targets->root] == kNone) {
    parent[plan.targets->root] = 0;
  }
  // Children have larger indices: backwards, each subtree is complete
  // before it is folded into its parent's range.
  for (GoalIndex g = goal_count; g-- > 0;) {
    GoalIndex p = parent[g];
    if (p != kNone && p < g) {
      subtree_end[p] = std::max(subtree_end[p], subtree_end[g]);
    }
  }
  for (GoalIndex g = 0; g < goal_count; ++g) {
    GoalIndex p = parent[g];
    if (plan.goals[g].floating) {
      floating_scope[g] = g;
    } else if (p != kNone && p < g) {
      floating_scope[g] = floating_scope[p];
    }
  }
}

void PlanFacts::ComputeExprFacts(const Plan& plan) {
  const auto expr_count = static_cast<ExprIndex>(plan.exprs.size());
  expr_role.assign(expr_count, ExprRole::kNone);
  for (const Goal& goal : plan.goals) {
    MarkRoots(goal.dependencies, ExprRole::kDependency, expr_role);
    MarkRoots(goal.constraints, ExprRole::kConstraint, expr_role);
    if (goal.condition != kNone) {
      MarkRoots({&goal.condition, 1}, ExprRole::kCondition, expr_role);
    }
  }
  // An expression's children have larger indices, so its role is known
  // before its children are visited.
  for (ExprIndex e = 0; e < expr_count; ++e) {
    for (ExprIndex c : plan.exprs[e].children) {
      if (c <= e || c >= expr_count) continue;
      expr_role[c] = expr_role[e];
    }
  }
}

}  // namespace biimaps::lint
