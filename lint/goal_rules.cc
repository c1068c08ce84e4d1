// SPDX-License-Identifier: Apache-2.0
// Goal structure rules: BIM205 leaf with nothing to do, BIM206 condition
// naming a goal that is not a sub-goal, BIM207 sub-goal nothing needs,
// BIM208 empty and/or, atleast n out of range.
#include <fmt/format.h>

#include <vector>

#include "lint/checks.h"
#include "lint/expr_walk.h"
#include "lint/finding.h"

namespace biimaps::lint {
namespace {

bool WaitsForMessage(const Plan& plan, ExprIndex condition) {
  bool found = false;
  ForEachExpr(plan, condition, [&](ExprIndex e) {
    if (plan.exprs[e].kind == ExprKind::kMessage) found = true;
  });
  return found;
}

void CheckNothingToDo(const Plan& plan, GoalIndex g, Reporter& reporter) {
  const Goal& goal = plan.goals[g];
  if (!IsLeaf(goal) || goal.operation) return;
  if (goal.condition < plan.exprs.size() &&
      WaitsForMessage(plan, goal.condition)) {
    return;
  }
  Diagnostic d =
      MakeDiagnostic<Code::kNothingToDo>(plan.file, goal.loc, goal.name);
  d.help =
      "give it an operation, or a condition that waits for a message; a "
      "goal that only groups others needs sub-goals";
  reporter.Report(g, std::move(d));
}

std::string WhereGoalIs(const Plan& plan, GoalIndex x) {
  const Goal& goal = plan.goals[x];
  if (goal.in_template) {
    return fmt::format("'{}' is in the target template", goal.name);
  }
  if (goal.parent == kNone)
    return fmt::format("'{}' is the root goal", goal.name);
  return fmt::format("'{}' is a sub-goal of '{}'", goal.name,
                     plan.goals[goal.parent].name);
}

void CheckConditionRefs(const Plan& plan, GoalIndex g, Reporter& reporter) {
  const Goal& goal = plan.goals[g];
  if (IsLeaf(goal) || goal.condition >= plan.exprs.size() ||
      plan.exprs[goal.condition].implicit) {
    return;
  }
  ForEachGoalRef(plan, goal.condition, [&](ExprIndex e) {
    GoalIndex x = plan.exprs[e].goal;
    if (plan.goals[x].parent == g) return;
    Diagnostic d = MakeDiagnostic<Code::kConditionNotSubgoal>(
        plan.file, ExprLoc(plan, e), goal.name, plan.goals[x].name);
    d.notes.push_back(NoteAt(plan.goals[x].loc, WhereGoalIs(plan, x)));
    d.help = fmt::format(
        "a goal completes through its own sub-goals: move '{}' under '{}', "
        "or wait for it with a dependency",
        plan.goals[x].name, goal.name);
    reporter.Report(g, std::move(d));
  });
}

void CheckUnneededChildren(const Plan& plan, GoalIndex g,
                           const std::vector<uint32_t>& referenced,
                           Reporter& reporter) {
  const Goal& goal = plan.goals[g];
  if (IsLeaf(goal) || goal.condition >= plan.exprs.size() ||
      plan.exprs[goal.condition].implicit) {
    return;
  }
  for (GoalIndex c : goal.children) {
    const Goal& child = plan.goals[c];
    if (child.floating || referenced[c] != 0) continue;
    Diagnostic d = MakeDiagnostic<Code::kUnneededSubgoal>(
        plan.file, child.loc, goal.name, child.name);
    d.notes.push_back(
        NoteAt(ExprLoc(plan, goal.condition),
               fmt::format("the condition of '{}' is here", goal.name)));
    d.help = fmt::format(
        "name '{}' in the condition, mark it floating=\"true\", or remove it",
        child.name);
    reporter.Report(c, std::move(d));
  }
}

void ReportArity(const Plan& plan, ExprIndex e, std::string message,
                 std::string help, Reporter& reporter) {
  Diagnostic d = MakeDiagnostic<Code::kBadLogicArity>(
      plan.file, ExprLoc(plan, e), std::move(message));
  d.help = std::move(help);
  reporter.Report(plan.exprs[e].owner, std::move(d));
}

void CheckArity(const Plan& plan, ExprIndex e, Reporter& reporter) {
  const Expr& expr = plan.exprs[e];
  if (expr.implicit) return;
  const size_t k = expr.children.size();
  if (expr.kind == ExprKind::kAnd && k == 0) {
    ReportArity(plan, e, "empty 'and' is always true",
                "add the expressions it should combine, or remove it",
                reporter);
  } else if (expr.kind == ExprKind::kOr && k == 0) {
    ReportArity(plan, e, "empty 'or' is never true",
                "add the alternatives, or remove it", reporter);
  } else if (expr.kind == ExprKind::kAtLeast && (expr.n == 0 || expr.n > k)) {
    std::string help =
        k == 0   ? std::string("add the alternatives, or remove it")
        : k == 1 ? std::string("set n to 1, or use the expression alone")
                 : fmt::format("set n between 1 and {}", k);
    ReportArity(plan, e,
                expr.n == 0
                    ? std::string("'atleast' with n=\"0\" is always true")
                    : fmt::format("'atleast' needs {} but has only {}", expr.n,
                                  Counted(k, "alternative")),
                std::move(help), reporter);
  }
}

// How often each goal is named by a completed expression anywhere.
std::vector<uint32_t> CountReferences(const Plan& plan) {
  std::vector<uint32_t> referenced(plan.goals.size(), 0);
  for (const Expr& expr : plan.exprs) {
    if (expr.kind == ExprKind::kCompleted && !expr.is_this &&
        expr.goal < plan.goals.size()) {
      ++referenced[expr.goal];
    }
  }
  return referenced;
}

}  // namespace

void RunGoalRules(const LintContext& context, Reporter& reporter) {
  const Plan& plan = context.plan();
  std::vector<uint32_t> referenced = CountReferences(plan);
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    CheckNothingToDo(plan, g, reporter);
    CheckConditionRefs(plan, g, reporter);
    CheckUnneededChildren(plan, g, referenced, reporter);
  }
  for (ExprIndex e = 0; e < plan.exprs.size(); ++e) {
    CheckArity(plan, e, reporter);
  }
}

}  // namespace biimaps::lint
