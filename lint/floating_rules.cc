// SPDX-License-Identifier: Apache-2.0
// Floating goals: BIM401 without a constraint, BIM403 unreachable (reads
// a variable no module publishes, or its parent can never be current),
// BIM404 shadowed by a goal of higher effective priority (priorities
// compared along the path from the root, compiler/effective_priority.h)
// that can be ready at the same time, BIM405 condition that is ignored.
#include <fmt/format.h>

#include <algorithm>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "compiler/effective_priority.h"
#include "lint/achievability.h"
#include "lint/checks.h"
#include "lint/constraint_domain.h"
#include "lint/expr_walk.h"
#include "lint/finding.h"

namespace biimaps::lint {
namespace {

// Distinct constraint chains compared for BIM404 (the best-ranked leaf of
// each, best first).
constexpr size_t kMaxShadowChains = 640;
constexpr int kMaxPriority = 10;

void CheckConstraintAndCondition(const Plan& plan, GoalIndex g,
                                 Reporter& reporter) {
  const Goal& goal = plan.goals[g];
  if (goal.constraints.empty()) {
    Diagnostic d = MakeDiagnostic<Code::kFloatingWithoutConstraint>(
        plan.file, goal.loc, goal.name);
    d.help = fmt::format(
        "add a constraint that says when '{}' is needed, or remove "
        "floating=\"true\"",
        goal.name);
    reporter.Report(g, std::move(d));
  }
  if (goal.condition < plan.exprs.size() &&
      !plan.exprs[goal.condition].implicit) {
    Diagnostic d = MakeDiagnostic<Code::kFloatingHasCondition>(
        plan.file, ExprLoc(plan, goal.condition), goal.name);
    d.help =
        "remove the condition: a floating goal runs while its constraint "
        "holds, and never completes";
    reporter.Report(g, std::move(d));
  }
}

void CheckPublished(const Plan& plan, GoalIndex g, Reporter& reporter) {
  std::set<uint32_t> seen;
  for (ExprIndex root : plan.goals[g].constraints) {
    ForEachExpr(plan, root, [&](ExprIndex e) {
      const Expr& expr = plan.exprs[e];
      if (expr.kind != ExprKind::kVar || expr.variable >= plan.variables.size())
        return;
      const WorldVariable& var = plan.variables[expr.variable];
      if (!var.source.empty() || !seen.insert(expr.variable).second) return;
      Diagnostic d = MakeDiagnostic<Code::kFloatingUnpublished>(
          plan.file, ExprLoc(plan, e),
          fmt::format("floating goal '{}' reads '{}', which no module "
                      "publishes",
                      plan.goals[g].name, var.name));
      d.notes.push_back(NoteAt(
          var.loc, fmt::format("'{}' is declared without a source, so it "
                               "never changes",
                               var.name)));
      d.help = fmt::format(
          "name the module that publishes '{}' with source=\"...\" on its "
          "declaration",
          var.name);
      reporter.Report(g, std::move(d));
    });
  }
}

// True when the condition of g holds before anything happens: no goal
// complete, no message received. Such a goal completes as soon as it is
// ready (an `and` over sub-goals that are all floating, atleast n="0").
bool HoldsFromTheStart(const Plan& plan, GoalIndex g) {
  const Goal& goal = plan.goals[g];
  if (HasDefaultCondition(goal)) {
    // An `and` of completions, none of which has happened yet.
    bool waits = false;
    ForEachDefaultConditionGoal(plan, g, [&](GoalIndex) { waits = true; });
    return !waits;
  }
  if (goal.floating || goal.condition >= plan.exprs.size()) return false;
  std::vector<ExprIndex> order;
  ForEachExpr(plan, goal.condition, [&](ExprIndex e) { order.push_back(e); });
  std::unordered_map<ExprIndex, bool> value;
  for (size_t i = order.size(); i-- > 0;) {
    ExprIndex e = order[i];
    const Expr& expr = plan.exprs[e];
    uint32_t count = 0;
    for (ExprIndex c : expr.children) count += value[c] ? 1 : 0;
    const auto k = static_cast<uint32_t>(expr.children.size());
    bool v = false;
    if (expr.kind == ExprKind::kAnd) v = count == k;
    if (expr.kind == ExprKind::kOr) v = count > 0;
    if (expr.kind == ExprKind::kAtLeast) v = count >= expr.n;
    value[e] = v;
  }
  return value[goal.condition];
}

class FloatingRules {
 public:
  FloatingRules(const LintContext& context, Reporter& reporter)
      : context_(context),
        plan_(context.plan()),
        reach_(context.achievability()),
        chains_(context.constraints()),
        reporter_(reporter),
        explainer_(context),
        ranks_(context.plan()) {}

  void Run() {
    FindVacuousAncestors();
    CollectShadowers();
    for (GoalIndex g = 0; g < plan_.goals.size(); ++g) {
      if (!plan_.goals[g].floating) continue;
      CheckConstraintAndCondition(plan_, g, reporter_);
      CheckPublished(plan_, g, reporter_);
      // Impossible constraints are BIM402/BIM209, reported elsewhere.
      if (!chains_.Satisfiable(g)) continue;
      if (CheckParent(g)) continue;
      CheckShadowed(g);
    }
  }

 private:
  void FindVacuousAncestors() {
    const PlanFacts& facts = context_.facts();
    vacuous_above_.assign(plan_.goals.size(), kNone);
    std::vector<uint8_t> vacuous(plan_.goals.size(), 0);
    for (GoalIndex g = 0; g < plan_.goals.size(); ++g) {
      vacuous[g] = !IsLeaf(plan_.goals[g]) && HoldsFromTheStart(plan_, g);
      GoalIndex p = facts.parent[g];
      if (p == kNone || p >= g) continue;
      vacuous_above_[g] = vacuous[p] ? p : vacuous_above_[p];
    }
  }

  // Returns true when it reported g (its parent can never be current).
  bool CheckParent(GoalIndex g) {
    const Goal& goal = plan_.goals[g];
    GoalIndex p = context_.facts().parent[g];
    if (p == kNone) return false;
    const Goal& parent = plan_.goals[p];
    if (!reach_.CanBeReady(p) && chains_.Satisfiable(p)) {
      Diagnostic d = MakeDiagnostic<Code::kFloatingUnpublished>(
          plan_.file, goal.loc,
          fmt::format("floating goal '{}' can never run: its parent '{}' can "
                      "never be ready",
                      goal.name, parent.name));
      d.notes = explainer_.Explain(context_.wait_graph().ReadyNode(p));
      d.help =
          fmt::format("move '{}' under a goal that can be ready", goal.name);
      reporter_.Report(g, std::move(d));
      return true;
    }
    GoalIndex done = vacuous_above_[g];
    if (done == kNone) return false;
    Diagnostic d = MakeDiagnostic<Code::kFloatingUnpublished>(
        plan_.file, goal.loc,
        fmt::format("floating goal '{}' can never run: '{}' completes as soon "
                    "as it is ready",
                    goal.name, plan_.goals[done].name));
    const Goal& above = plan_.goals[done];
    const bool by_default = HasDefaultCondition(above);
    d.notes.push_back(NoteAt(
        by_default ? above.loc : ExprLoc(plan_, above.condition),
        by_default
            ? fmt::format("no sub-goal of '{}' counts toward its completion: "
                          "floating goals do not",
                          plan_.goals[done].name)
            : fmt::format("the condition of '{}' holds before anything "
                          "completes",
                          plan_.goals[done].name)));
    d.help = fmt::format(
        "give '{}' work that keeps it current, or move '{}' under a goal "
        "that does",
        plan_.goals[done].name, goal.name);
    reporter_.Report(g, std::move(d));
    return true;
  }

  // The best-ranked non-floating leaf that can be ready of each distinct
  // constraint chain (compatibility depends on the chain alone), best
  // first, at most kMaxShadowChains of them.
  // `best` is indexed by chain id (a hash map of the same entries held
  // ten times the memory at 100k goals); the order is restored by the sort.
  void CollectShadowers() {
    std::vector<GoalIndex> best(chains_.chain_id_count(), kNone);
    for (GoalIndex g = 0; g < plan_.goals.size(); ++g) {
      const Goal& goal = plan_.goals[g];
      if (!IsLeaf(goal) || context_.facts().floating_scope[g] != kNone)
        continue;
      if (!reach_.CanBeReady(g)) continue;
      GoalIndex& slot = best[chains_.ChainId(g)];
      if (slot == kNone || Before(g, slot)) slot = g;
    }
    for (GoalIndex g : best) {
      if (g != kNone) shadowers_.push_back(g);
    }
    std::sort(shadowers_.begin(), shadowers_.end(),
              [&](GoalIndex a, GoalIndex b) { return Before(a, b); });
    if (shadowers_.size() > kMaxShadowChains) {
      shadowers_.resize(kMaxShadowChains);
    }
  }

  [[nodiscard]] bool Before(GoalIndex a, GoalIndex b) const {
    const uint32_t ra = ranks_.Rank(a);
    const uint32_t rb = ranks_.Rank(b);
    return ra != rb ? ra < rb : a < b;
  }

  void CheckShadowed(GoalIndex g) {
    const Goal& goal = plan_.goals[g];
    if (!IsLeaf(goal) || !reach_.CanBeReady(g)) return;
    for (GoalIndex other : shadowers_) {
      if (ranks_.Rank(other) >= ranks_.Rank(g)) return;
      if (!chains_.Compatible(g, other)) continue;
      ReportShadowed(g, other);
      return;
    }
  }

  // The message names the two leaves; when ancestors decide (their paths
  // diverge above the leaves), a note names the goals whose priorities
  // decide and the help says which to raise.
  void ReportShadowed(GoalIndex g, GoalIndex other) {
    const Goal& goal = plan_.goals[g];
    const EffectivePriority::Decision d = ranks_.Decide(g, other);
    Diagnostic d404 = MakeDiagnostic<Code::kFloatingShadowed>(
        plan_.file, goal.loc, goal.name, ranks_.PriorityOf(g),
        plan_.goals[other].name, ranks_.PriorityOf(other));
    d404.notes.push_back(NoteAt(
        plan_.goals[other].loc,
        fmt::format("'{}' can be ready at the same time and is selected first",
                    plan_.goals[other].name)));
    if (d.a != g || d.b != other) {
      d404.notes.push_back(NoteAt(
          plan_.goals[d.b].loc,
          fmt::format("priorities compare along the path from the root: "
                      "'{}' (priority {}{}) outranks '{}' (priority {}{})",
                      plan_.goals[d.b].name, d.priority_b, Above(d.b, other),
                      plan_.goals[d.a].name, d.priority_a, Above(d.a, g))));
    }
    const std::string& raise = plan_.goals[d.a].name;
    d404.help = d.priority_b < kMaxPriority
                    ? fmt::format("raise the priority of '{}' to {} or more",
                                  raise, d.priority_b + 1)
                    : fmt::format(
                          "give '{}' priority 10 and lower that of "
                          "'{}'",
                          raise, plan_.goals[d.b].name);
    reporter_.Report(g, std::move(d404));
  }

  [[nodiscard]] std::string Above(GoalIndex ancestor, GoalIndex g) const {
    if (ancestor == g) return "";
    return fmt::format(", above '{}'", plan_.goals[g].name);
  }

  const LintContext& context_;
  const Plan& plan_;
  const Achievability& reach_;
  const ConstraintChains& chains_;
  Reporter& reporter_;
  ReasonExplainer explainer_;
  std::vector<GoalIndex> vacuous_above_;
  EffectivePriority ranks_;
  std::vector<GoalIndex> shadowers_;  // best first
};

}  // namespace

void RunFloatingRules(const LintContext& context, Reporter& reporter) {
  FloatingRules(context, reporter).Run();
}

}  // namespace biimaps::lint
