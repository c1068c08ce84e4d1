// SPDX-License-Identifier: Apache-2.0
// Iterative walks over expression trees (no recursion: a 100,000-deep
// <and> must not overflow the stack).
#ifndef BIIMAPS_LINT_EXPR_WALK_H_
#define BIIMAPS_LINT_EXPR_WALK_H_

#include <vector>

#include "compiler/plan.h"

namespace biimaps::lint {

// Calls fn(e) for every expression of the tree rooted at `root`, parents
// before children, children in document order.
template <typename Fn>
void ForEachExpr(const Plan& plan, ExprIndex root, Fn&& fn) {
  if (root >= plan.exprs.size()) return;
  std::vector<ExprIndex> stack{root};
  while (!stack.empty()) {
    ExprIndex e = stack.back();
    stack.pop_back();
    fn(e);
    const CompactVector<ExprIndex>& children = plan.exprs[e].children;
    for (size_t i = children.size(); i-- > 0;) {
      // Children have larger indices; anything else would loop.
      ExprIndex c = children[i];
      if (c > e && c < plan.exprs.size()) stack.push_back(c);
    }
  }
}

// Calls fn(e) for every <completed ref="X"/> (not ref="this") of the tree
// at `root` that names a goal.
template <typename Fn>
void ForEachGoalRef(const Plan& plan, ExprIndex root, Fn&& fn) {
  ForEachExpr(plan, root, [&](ExprIndex e) {
    const Expr& expr = plan.exprs[e];
    if (expr.kind == ExprKind::kCompleted && !expr.is_this &&
        expr.goal < plan.goals.size()) {
      fn(e);
    }
  });
}

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_EXPR_WALK_H_
