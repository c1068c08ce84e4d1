// SPDX-License-Identifier: Apache-2.0
// BIM209 (goal) and BIM402 (floating goal): constraints that can never all
// be true, alone, within the declared ranges of their variables, or
// together with the constraints of the goal's ancestors. Reported where
// the chain of constraints first becomes impossible; the goals below it
// are not reported again.
#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "lint/checks.h"
#include "lint/constraint_domain.h"
#include "lint/expr_walk.h"
#include "lint/finding.h"

namespace biimaps::lint {
namespace {

// Ancestors with constraints looked at to explain a conflict.
constexpr uint32_t kMaxAncestorsExplained = 64;

std::set<uint32_t> VariablesOf(const Domain& domain) {
  std::set<uint32_t> variables;
  for (const Box& box : domain.boxes) {
    for (const Bound& bound : box) variables.insert(bound.variable);
  }
  return variables;
}

std::set<uint32_t> VariablesRead(const Plan& plan, GoalIndex g) {
  std::set<uint32_t> variables;
  for (ExprIndex root : plan.goals[g].constraints) {
    ForEachExpr(plan, root, [&](ExprIndex e) {
      const Expr& expr = plan.exprs[e];
      if (expr.kind == ExprKind::kVar && expr.variable < plan.variables.size())
        variables.insert(expr.variable);
    });
  }
  return variables;
}

// The constraint of g at which the conjunction of its constraints (in
// order) first becomes impossible.
ExprIndex FirstImpossible(const Plan& plan, GoalIndex g) {
  Domain running = AlwaysDomain();
  for (ExprIndex root : plan.goals[g].constraints) {
    running = Meet(running, EvaluateConstraint(plan, root, true));
    if (running.Never()) return root;
  }
  return plan.goals[g].constraints.front();
}

std::string RangeText(const WorldVariable& var) {
  if (var.min && var.max) {
    return fmt::format("'{}' is declared with min {} and max {}", var.name,
                       *var.min, *var.max);
  }
  if (var.min)
    return fmt::format("'{}' is declared with min {}", var.name, *var.min);
  return fmt::format("'{}' is declared with max {}", var.name, *var.max);
}

void AddRangeNotes(const Plan& plan, GoalIndex g, Diagnostic& d) {
  for (uint32_t v : VariablesRead(plan, g)) {
    const WorldVariable& var = plan.variables[v];
    if (var.type != VarType::kNumber || (!var.min && !var.max)) continue;
    d.notes.push_back(NoteAt(var.loc, RangeText(var)));
  }
}

class ChainExplainer {
 public:
  explicit ChainExplainer(const LintContext& context)
      : plan_(context.plan()),
        facts_(context.facts()),
        chains_(context.constraints()),
        nearest_(NearestConstrained(plan_, facts_)) {}

  // Notes at the ancestors' constraints that g's contradict; returns the
  // ancestor at which the conjunction became impossible (kNone if the
  // walk gave up).
  GoalIndex AddAncestorNotes(GoalIndex g, Diagnostic& d) const {
    Domain acc = chains_.Own(g);
    std::set<uint32_t> mine = VariablesOf(acc);
    uint32_t budget = kMaxAncestorsExplained;
    for (GoalIndex a = nearest_[g]; a != kNone && budget-- > 0;
         a = nearest_[a]) {
      std::set<uint32_t> theirs = VariablesOf(chains_.Own(a));
      bool shared = std::any_of(theirs.begin(), theirs.end(),
                                [&](uint32_t v) { return mine.count(v) != 0; });
      acc = Meet(acc, chains_.Own(a));
      if (!shared && !acc.Never()) continue;
      d.notes.push_back(
          NoteAt(ExprLoc(plan_, plan_.goals[a].constraints.front()),
                 fmt::format("conflicts with the constraints of '{}'",
                             plan_.goals[a].name)));
      if (acc.Never()) return a;
    }
    return kNone;
  }

 private:
  static std::vector<GoalIndex> NearestConstrained(const Plan& plan,
                                                   const PlanFacts& facts) {
    std::vector<GoalIndex> nearest(plan.goals.size(), kNone);
    for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
      GoalIndex p = facts.parent[g];
      if (p == kNone || p >= g) continue;
      nearest[g] = plan.goals[p].constraints.empty() ? nearest[p] : p;
    }
    return nearest;
  }

  const Plan& plan_;
  const PlanFacts& facts_;
  const ConstraintChains& chains_;
  std::vector<GoalIndex> nearest_;
};

Diagnostic MakeFinding(const Plan& plan, GoalIndex g, SourceLoc loc,
                       const std::string& why) {
  const Goal& goal = plan.goals[g];
  if (goal.floating) {
    return MakeDiagnostic<Code::kFloatingNeverTrue>(plan.file, loc, goal.name,
                                                    why);
  }
  return MakeDiagnostic<Code::kConstraintsNeverTrue>(plan.file, loc, goal.name,
                                                     why);
}

void ReportImpossible(const LintContext& context,
                      const ChainExplainer& explainer, GoalIndex g,
                      Reporter& reporter) {
  const Plan& plan = context.plan();
  const Goal& goal = plan.goals[g];
  const ConstraintChains& chains = context.constraints();
  Diagnostic d;
  if (chains.Own(g).Never()) {
    bool by_range = !OwnDomain(plan, g, false).Never();
    SourceLoc loc = ExprLoc(plan, FirstImpossible(plan, g));
    d = MakeFinding(plan, g, loc,
                    by_range ? "its constraints can never be true within the "
                               "declared ranges"
                             : "its constraints can never all be true");
    if (by_range) AddRangeNotes(plan, g, d);
    d.help = by_range ? "compare against values inside the declared range, "
                        "or correct the range"
                      : "correct the compared values so that they can hold "
                        "together, or drop one of them";
  } else {
    Diagnostic notes;
    GoalIndex culprit = explainer.AddAncestorNotes(g, notes);
    std::string why =
        culprit == kNone
            ? std::string("its constraints contradict those of its ancestors")
            : fmt::format(
                  "its constraints contradict those of its ancestor "
                  "'{}'",
                  plan.goals[culprit].name);
    d = MakeFinding(plan, g, ExprLoc(plan, goal.constraints.front()), why);
    d.notes = std::move(notes.notes);
    d.help = fmt::format(
        "a goal is ready only when its ancestors' constraints hold too: "
        "change the constraint, or move '{}' to where it can hold",
        goal.name);
  }
  reporter.Report(g, std::move(d));
}

}  // namespace

void RunConstraintCheck(const LintContext& context, Reporter& reporter) {
  const Plan& plan = context.plan();
  const PlanFacts& facts = context.facts();
  const ConstraintChains& chains = context.constraints();
  ChainExplainer explainer(context);
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    if (plan.goals[g].constraints.empty() || chains.Satisfiable(g)) continue;
    GoalIndex parent = facts.parent[g];
    if (parent != kNone && !chains.Satisfiable(parent)) continue;
    ReportImpossible(context, explainer, g, reporter);
  }
}

}  // namespace biimaps::lint
