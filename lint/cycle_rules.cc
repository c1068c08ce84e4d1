// SPDX-License-Identifier: Apache-2.0
// Reports the cycles of cycle_check.h (BIM201, BIM202) and dependencies on
// an ancestor or a descendant (BIM204). A cycle's notes walk it step by
// step, each at the element that makes the step: the dependency or the
// condition reference, or the sub-goal that waits on its parent.
#include <fmt/format.h>

#include <algorithm>
#include <string>

#include "lint/checks.h"
#include "lint/cycle_check.h"
#include "lint/expr_walk.h"
#include "lint/finding.h"

namespace biimaps::lint {
namespace {

using NodeKind = WaitGraph::NodeKind;

constexpr size_t kMaxNamesInMessage = 6;
constexpr size_t kMaxStepNotes = 24;

struct Step {
  GoalIndex from = kNone;
  GoalIndex to = kNone;
  SourceLoc loc;
  std::string note;
};

// The step of a default condition (plan.h, HasDefaultCondition): C(from)
// waits on C(to) with no expression between.
Step DefaultStep(const Plan& plan, GoalIndex from, GoalIndex to) {
  Step step;
  step.from = from;
  step.to = to;
  step.loc = plan.goals[to].loc;
  step.note = fmt::format("'{}' completes only when its sub-goal '{}' does",
                          plan.goals[from].name, plan.goals[to].name);
  return step;
}

bool MakeRefStep(const Plan& plan, const PlanFacts& facts, ExprIndex e,
                 Step& step) {
  const Expr& expr = plan.exprs[e];
  if (expr.kind != ExprKind::kCompleted || expr.is_this) return false;
  step.from = expr.owner;
  step.to = expr.goal;
  const std::string& from = plan.goals[step.from].name;
  const std::string& to = plan.goals[step.to].name;
  if (facts.expr_role[e] == ExprRole::kDependency) {
    step.loc = ExprLoc(plan, e);
    step.note = fmt::format("'{}' depends on '{}'", from, to);
  } else {
    step.loc = ExprLoc(plan, e);
    step.note = fmt::format("'{}' completes only when '{}' does", from, to);
  }
  return true;
}

// Turns a node cycle into goal-level steps, starting at the step that
// leaves the goal with the smallest index.
std::vector<Step> StepsOf(const LintContext& context,
                          const std::vector<NodeId>& path) {
  const Plan& plan = context.plan();
  const WaitGraph& graph = context.wait_graph();
  std::vector<Step> steps;
  for (size_t i = 0; i < path.size(); ++i) {
    NodeId a = path[i];
    NodeId b = path[(i + 1) % path.size()];
    Step step;
    if (graph.KindOf(a) == NodeKind::kReady &&
        graph.KindOf(b) == NodeKind::kReady) {
      step.from = graph.GoalOf(a);
      step.to = graph.GoalOf(b);
      step.loc = plan.goals[step.from].loc;
      step.note =
          fmt::format("'{}' can be ready only when its parent '{}' is",
                      plan.goals[step.from].name, plan.goals[step.to].name);
      steps.push_back(std::move(step));
    } else if (graph.KindOf(a) == NodeKind::kExpr &&
               graph.KindOf(b) == NodeKind::kComplete &&
               MakeRefStep(plan, context.facts(), graph.ExprOf(a), step)) {
      steps.push_back(std::move(step));
    } else if (graph.KindOf(a) == NodeKind::kComplete &&
               graph.KindOf(b) == NodeKind::kComplete) {
      steps.push_back(DefaultStep(plan, graph.GoalOf(a), graph.GoalOf(b)));
    }
  }
  auto first = std::min_element(
      steps.begin(), steps.end(),
      [](const Step& x, const Step& y) { return x.from < y.from; });
  std::rotate(steps.begin(), first, steps.end());
  return steps;
}

std::string CycleText(const Plan& plan, const std::vector<Step>& steps) {
  std::string text = fmt::format("'{}'", plan.goals[steps[0].from].name);
  if (steps.size() <= kMaxNamesInMessage) {
    for (const Step& step : steps) {
      text += fmt::format(" -> '{}'", plan.goals[step.to].name);
    }
    return text;
  }
  for (size_t i = 0; i < 2; ++i) {
    text += fmt::format(" -> '{}'", plan.goals[steps[i].to].name);
  }
  return text + fmt::format(" -> ... -> '{}' ({} steps)",
                            plan.goals[steps.back().to].name, steps.size());
}

void AddStepNotes(const std::vector<Step>& steps, Diagnostic& d) {
  if (steps.size() <= kMaxStepNotes) {
    for (const Step& step : steps)
      d.notes.push_back(NoteAt(step.loc, step.note));
    return;
  }
  const size_t head = kMaxStepNotes - 4;
  for (size_t i = 0; i < head; ++i) {
    d.notes.push_back(NoteAt(steps[i].loc, steps[i].note));
  }
  size_t tail = steps.size() - 3;
  d.notes.push_back(NoteAt(steps[head].loc,
                           fmt::format("... {} more steps ...", tail - head)));
  for (size_t i = tail; i < steps.size(); ++i) {
    d.notes.push_back(NoteAt(steps[i].loc, steps[i].note));
  }
}

std::string BreakerNote(const LintContext& context, const Cycle& cycle) {
  const Plan& plan = context.plan();
  const WaitGraph& graph = context.wait_graph();
  const Expr& expr = plan.exprs[graph.ExprOf(cycle.breaker)];
  const char* what = expr.kind == ExprKind::kOr ? "or" : "atleast";
  for (NodeId input : graph.Inputs(cycle.breaker)) {
    if (std::binary_search(cycle.members.begin(), cycle.members.end(), input))
      continue;
    const Expr& way_out = plan.exprs[graph.ExprOf(input)];
    if (way_out.kind == ExprKind::kCompleted &&
        way_out.goal < plan.goals.size()) {
      return fmt::format("this '{}' can hold through '{}', outside the cycle",
                         what, plan.goals[way_out.goal].name);
    }
    if (way_out.kind == ExprKind::kMessage) {
      return fmt::format("this '{}' can hold through message '{}'", what,
                         way_out.text);
    }
    break;
  }
  return fmt::format(
      "this '{}' can hold through an alternative outside the "
      "cycle",
      what);
}

void ReportCycle(const LintContext& context, const Cycle& cycle,
                 Reporter& reporter) {
  std::vector<Step> steps = StepsOf(context, cycle.path);
  if (steps.empty()) return;
  const Plan& plan = context.plan();
  std::string text = CycleText(plan, steps);
  Diagnostic d = cycle.deadlocks ? MakeDiagnostic<Code::kDeadlockCycle>(
                                       plan.file, steps[0].loc, text)
                                 : MakeDiagnostic<Code::kBreakableCycle>(
                                       plan.file, steps[0].loc, text);
  AddStepNotes(steps, d);
  if (cycle.deadlocks) {
    d.help = "remove or change one of the dependencies on the cycle";
  } else {
    if (cycle.breaker != kNever) {
      d.notes.push_back(
          NoteAt(ExprLoc(plan, context.wait_graph().ExprOf(cycle.breaker)),
                 BreakerNote(context, cycle)));
    }
    d.help =
        "the cycle holds until the alternative completes; remove the "
        "dependency that closes it unless that wait is intended";
  }
  reporter.Report(steps[0].from, std::move(d));
}

void ReportLineage(const LintContext& context, GoalIndex g, ExprIndex e,
                   Reporter& reporter) {
  const Plan& plan = context.plan();
  const Goal& goal = plan.goals[g];
  GoalIndex x = plan.exprs[e].goal;
  const Goal& target = plan.goals[x];
  bool ancestor = context.facts().IsAncestor(x, g);
  Diagnostic d = MakeDiagnostic<Code::kDependsOnLineage>(
      plan.file, ExprLoc(plan, e), goal.name,
      ancestor ? "ancestor" : "descendant", target.name);
  if (ancestor) {
    d.notes.push_back(NoteAt(
        target.loc, fmt::format("'{}' completes only after its sub-goals, and "
                                "'{}' is one of them",
                                target.name, goal.name)));
    d.help = fmt::format("remove the dependency, or move '{}' out of '{}'",
                         goal.name, target.name);
  } else {
    d.notes.push_back(
        NoteAt(target.loc, fmt::format("'{}' can be ready only when the "
                                       "dependencies of '{}' hold",
                                       target.name, goal.name)));
    d.help = fmt::format(
        "name '{}' in the condition of '{}' instead of its dependencies",
        target.name, goal.name);
  }
  reporter.Report(g, std::move(d));
}

}  // namespace

void RunCycleCheck(const LintContext& context, Reporter& reporter) {
  for (const Cycle& cycle : context.cycles().cycles) {
    ReportCycle(context, cycle, reporter);
  }
  const Plan& plan = context.plan();
  const PlanFacts& facts = context.facts();
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    for (ExprIndex root : plan.goals[g].dependencies) {
      ForEachGoalRef(plan, root, [&](ExprIndex e) {
        GoalIndex x = plan.exprs[e].goal;
        if (facts.IsAncestor(x, g) || facts.IsAncestor(g, x)) {
          ReportLineage(context, g, e, reporter);
        }
      });
    }
  }
}

}  // namespace biimaps::lint
