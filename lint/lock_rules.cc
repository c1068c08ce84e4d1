// SPDX-License-Identifier: Apache-2.0
// Lock rules (docs/design.md, "Locks"): BIM301 lock on a leaf, BIM302
// completion-locked goal waiting outside itself, BIM303 floating goal under an
// execution lock, BIM304 execution lock repeated inside another.
//
// One pre-order pass with an explicit stack of the current path carries
// the innermost locks and the goals the path's dependencies name.
#include <fmt/format.h>

#include <unordered_map>
#include <vector>

#include "lint/checks.h"
#include "lint/expr_walk.h"
#include "lint/finding.h"

namespace biimaps::lint {
namespace {

void CheckLeafLocks(const Plan& plan, GoalIndex g, Reporter& reporter) {
  const Goal& goal = plan.goals[g];
  if (!IsLeaf(goal)) return;
  for (auto [locked, what] :
       {std::pair{goal.execution_lock, "execution-lock"},
        std::pair{goal.completion_lock, "completion-lock"}}) {
    if (!locked) continue;
    Diagnostic d =
        MakeDiagnostic<Code::kLockOnLeaf>(plan.file, goal.loc, what, goal.name);
    d.help = fmt::format(
        "remove {}, or put it on the goal whose sub-goals must be kept "
        "together",
        what);
    reporter.Report(g, std::move(d));
  }
}

// What the pre-order walk knows about the path from the root to a goal.
struct PathEntry {
  GoalIndex goal = kNone;
  GoalIndex execution_lock = kNone;   // innermost execution-locked, incl.
  GoalIndex completion_lock = kNone;  // innermost completion-locked, incl.
};

class LockWalk {
 public:
  LockWalk(const LintContext& context, Reporter& reporter)
      : plan_(context.plan()), facts_(context.facts()), reporter_(reporter) {}

  void Run() {
    for (GoalIndex g = 0; g < plan_.goals.size(); ++g) {
      while (!path_.empty() && path_.back().goal != facts_.parent[g]) Pop();
      PathEntry above = path_.empty() ? PathEntry{} : path_.back();
      Visit(g, above);
      PathEntry entry{g, above.execution_lock, above.completion_lock};
      if (plan_.goals[g].execution_lock) entry.execution_lock = g;
      if (plan_.goals[g].completion_lock) entry.completion_lock = g;
      path_.push_back(entry);
      ForEachDependencyRef(g, [&](ExprIndex e) { ++named_[Target(e)]; });
    }
  }

 private:
  GoalIndex Target(ExprIndex e) const { return plan_.exprs[e].goal; }

  template <typename Fn>
  void ForEachDependencyRef(GoalIndex g, Fn&& fn) const {
    for (ExprIndex root : plan_.goals[g].dependencies) {
      ForEachGoalRef(plan_, root, fn);
    }
  }

  void Pop() {
    ForEachDependencyRef(path_.back().goal,
                         [&](ExprIndex e) { --named_[Target(e)]; });
    path_.pop_back();
  }

  void Visit(GoalIndex g, const PathEntry& above) {
    const Goal& goal = plan_.goals[g];
    CheckLeafLocks(plan_, g, reporter_);
    if (goal.execution_lock && above.execution_lock != kNone) {
      ReportRepeatedLock(g, above.execution_lock);
    }
    if (goal.floating && above.execution_lock != kNone) {
      ReportFloatingInLock(g, above.execution_lock);
    }
    // Floating goals (and what runs inside them) are exempt from
    // completion locks: safety first.
    GoalIndex scope = facts_.floating_scope[g];
    bool exempt =
        scope != kNone && (above.completion_lock == kNone ||
                           facts_.InSubtree(above.completion_lock, scope));
    if (above.completion_lock != kNone && !exempt) {
      CheckWaitsOutside(g, above.completion_lock);
    }
  }

  void ReportRepeatedLock(GoalIndex g, GoalIndex outer) {
    const Goal& goal = plan_.goals[g];
    Diagnostic d = MakeDiagnostic<Code::kRepeatedLock>(
        plan_.file, goal.loc, goal.name, plan_.goals[outer].name);
    d.notes.push_back(
        NoteAt(plan_.goals[outer].loc,
               fmt::format("'{}' is execution-locked here, which already locks "
                           "everything inside it",
                           plan_.goals[outer].name)));
    d.help = fmt::format("remove execution-lock from '{}'", goal.name);
    reporter_.Report(g, std::move(d));
  }

  void ReportFloatingInLock(GoalIndex g, GoalIndex lock) {
    const Goal& goal = plan_.goals[g];
    const Goal& locked = plan_.goals[lock];
    Diagnostic d = MakeDiagnostic<Code::kFloatingInExecutionLock>(
        plan_.file, goal.loc, goal.name, locked.name);
    d.notes.push_back(NoteAt(
        locked.loc, fmt::format("while one vehicle works inside '{}', the "
                                "other vehicles cannot take '{}'",
                                locked.name, goal.name)));
    d.help = fmt::format(
        "move '{}' out of '{}', for example directly under the root goal",
        goal.name, locked.name);
    reporter_.Report(g, std::move(d));
  }

  void CheckWaitsOutside(GoalIndex g, GoalIndex lock) {
    const Goal& goal = plan_.goals[g];
    auto check = [&](ExprIndex e) {
      GoalIndex target = Target(e);
      if (facts_.InSubtree(lock, target)) return;
      auto it = named_.find(target);
      if (it != named_.end() && it->second > 0) return;
      ReportWaitsOutside(g, lock, e);
    };
    ForEachDependencyRef(g, check);
    if (IsLeaf(goal) && goal.condition < plan_.exprs.size() &&
        !plan_.exprs[goal.condition].implicit) {
      ForEachGoalRef(plan_, goal.condition, check);
    }
  }

  void ReportWaitsOutside(GoalIndex g, GoalIndex lock, ExprIndex e) {
    const Goal& goal = plan_.goals[g];
    const Goal& locked = plan_.goals[lock];
    const Goal& target = plan_.goals[Target(e)];
    Diagnostic d = MakeDiagnostic<Code::kLockedWaitsOutside>(
        plan_.file, ExprLoc(plan_, e), goal.name, locked.name, target.name);
    d.notes.push_back(NoteAt(
        locked.loc, fmt::format("'{}' is completion-locked: a vehicle that "
                                "starts a goal inside it takes only goals "
                                "inside it until it is complete",
                                locked.name)));
    d.notes.push_back(
        NoteAt(target.loc,
               fmt::format("'{}' is outside '{}'", target.name, locked.name)));
    d.help = fmt::format(
        "make '{}' depend on '{}' as well, or move '{}' "
        "inside '{}'",
        locked.name, target.name, target.name, locked.name);
    reporter_.Report(g, std::move(d));
  }

  const Plan& plan_;
  const PlanFacts& facts_;
  Reporter& reporter_;
  std::vector<PathEntry> path_;
  // How often each goal is named by a dependency of a goal on the path.
  std::unordered_map<GoalIndex, uint32_t> named_;
};

}  // namespace

void RunLockRules(const LintContext& context, Reporter& reporter) {
  LockWalk(context, reporter).Run();
}

}  // namespace biimaps::lint
