// SPDX-License-Identifier: Apache-2.0
// Structural facts about a plan that several checks need, computed once in
// linear time without recursion: the effective parent of every goal (a
// target template's root behaves as a child of the plan's root, which is
// where its instances go), pre-order subtree ranges for O(1) ancestor
// tests, and for every expression which part of a goal (dependency,
// constraint, condition) it belongs to.
#ifndef BIIMAPS_LINT_PLAN_FACTS_H_
#define BIIMAPS_LINT_PLAN_FACTS_H_

#include <cstdint>
#include <vector>

#include "compiler/plan.h"

namespace biimaps::lint {

enum class ExprRole : uint8_t { kNone, kDependency, kConstraint, kCondition };

struct PlanFacts {
  explicit PlanFacts(const Plan& plan);

  // The parent a goal has at run time: Goal::parent, except that the
  // target template's root hangs under goals[0]. kNone for the root.
  std::vector<GoalIndex> parent;
  // One past the last goal of g's subtree: the subtree of g is the index
  // range [g, subtree_end[g]) (goals are stored in pre-order).
  std::vector<GoalIndex> subtree_end;
  // The innermost floating goal that is g or an ancestor of g; kNone.
  std::vector<GoalIndex> floating_scope;
  std::vector<ExprRole> expr_role;

  // True when `goal` is `root` or inside its subtree.
  [[nodiscard]] bool InSubtree(GoalIndex root, GoalIndex goal) const {
    return goal >= root && goal < subtree_end[root];
  }
  // True when `ancestor` is a strict ancestor of `goal`.
  [[nodiscard]] bool IsAncestor(GoalIndex ancestor, GoalIndex goal) const {
    return goal != ancestor && InSubtree(ancestor, goal);
  }

 private:
  void ComputeGoalFacts(const Plan& plan);
  void ComputeExprFacts(const Plan& plan);
};

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_PLAN_FACTS_H_
