// BIM203: goals that can never complete, and for the root "the mission can
// never complete", with the reason chain in notes: from the goal, through
// the requirement that fails at each step, down to the cause (a floating
// goal, constraints that can never be true, an impossible atleast, a
// cycle).
#include "lint/achievability.h"

#include <fmt/format.h>

#include <unordered_set>

#include "lint/checks.h"
#include "lint/cycle_check.h"
#include "lint/finding.h"

namespace biimaps::lint {

Achievability ComputeAchievability(const Plan& plan, const WaitGraph& graph,
                                   const ConstraintChains& constraints) {
  Achievability result;
  result.goal_count = static_cast<uint32_t>(plan.goals.size());
  result.blocked.assign(plan.goals.size(), 0);
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    result.blocked[g] = constraints.Satisfiable(g) ? 0 : 1;
  }
  result.holds = Solve(graph, result.blocked);
  return result;
}

namespace {

using NodeKind = WaitGraph::NodeKind;

constexpr size_t kMaxChainNotes = 24;

class ReasonWalk {
 public:
  explicit ReasonWalk(const LintContext& context)
      : context_(context),
        plan_(context.plan()),
        graph_(context.wait_graph()),
        reach_(context.achievability()) {}

  // The notes explaining why node `start` never holds.
  std::vector<Note> Explain(NodeId start) {
    NodeId n = start;
    for (uint32_t budget = graph_.node_count(); budget > 0 && n != kNever;
         --budget) {
      switch (graph_.KindOf(n)) {
        case NodeKind::kComplete:
          n = FromComplete(graph_.GoalOf(n));
          break;
        case NodeKind::kReady:
          n = FromReady(graph_.GoalOf(n));
          break;
        case NodeKind::kExpr:
          n = FromExpr(graph_.ExprOf(n));
          break;
      }
    }
    return Trim(std::move(notes_));
  }

 private:
  bool Holds(NodeId n) const { return reach_.holds[n] != 0; }

  NodeId FirstFailing(NodeId n, NodeId skip) const {
    for (NodeId input : graph_.Inputs(n)) {
      if (input != skip && !Holds(input)) return input;
    }
    return kNever;
  }

  NodeId Stop(SourceLoc loc, std::string text) {
    notes_.push_back(NoteAt(loc, std::move(text)));
    return kNever;
  }

  NodeId FromComplete(GoalIndex x) {
    const Goal& goal = plan_.goals[x];
    if (!visited_.insert(x).second) {
      return Stop(goal.loc, fmt::format("'{}' waits on itself", goal.name));
    }
    if (goal.floating) {
      return Stop(goal.loc, fmt::format("'{}' is floating, and floating goals "
                                        "never complete",
                                        goal.name));
    }
    NodeId ready = graph_.ReadyNode(x);
    if (!Holds(ready)) return ready;
    return FirstFailing(graph_.CompleteNode(x), ready);
  }

  NodeId FromReady(GoalIndex x) {
    const Goal& goal = plan_.goals[x];
    GoalIndex parent = context_.facts().parent[x];
    if (parent != kNone && !Holds(graph_.ReadyNode(parent))) {
      notes_.push_back(NoteAt(
          goal.loc, fmt::format("'{}' can be ready only when its parent '{}' "
                                "is",
                                goal.name, plan_.goals[parent].name)));
      return graph_.ReadyNode(parent);
    }
    if (reach_.blocked[x]) {
      SourceLoc loc = goal.constraints.empty()
                          ? goal.loc
                          : ExprLoc(plan_, goal.constraints[0]);
      bool alone = context_.constraints().Own(x).Never();
      return Stop(loc, alone ? fmt::format("the constraints of '{}' can never "
                                           "all be true",
                                           goal.name)
                             : fmt::format("the constraints of '{}' contradict "
                                           "those of its ancestors",
                                           goal.name));
    }
    return FirstFailing(graph_.ReadyNode(x), kNever);
  }

  NodeId FromRef(ExprIndex e) {
    const Expr& expr = plan_.exprs[e];
    if (expr.goal >= plan_.goals.size()) {
      return Stop(ExprLoc(plan_, e),
                  fmt::format("there is no goal named '{}'", expr.ref));
    }
    const std::string& owner = plan_.goals[expr.owner].name;
    const Goal& target = plan_.goals[expr.goal];
    if (context_.facts().expr_role[e] == ExprRole::kDependency) {
      notes_.push_back(
          NoteAt(ExprLoc(plan_, e),
                 fmt::format("'{}' depends on '{}'", owner, target.name)));
    } else if (expr.implicit) {
      notes_.push_back(NoteAt(
          target.loc, fmt::format("'{}' completes only when its sub-goal '{}' "
                                  "does",
                                  owner, target.name)));
    } else {
      notes_.push_back(NoteAt(ExprLoc(plan_, e),
                              fmt::format("'{}' completes only when '{}' does",
                                          owner, target.name)));
    }
    return graph_.CompleteNode(expr.goal);
  }

  NodeId FromExpr(ExprIndex e) {
    const Expr& expr = plan_.exprs[e];
    NodeId self = graph_.ExprNode(e);
    switch (expr.kind) {
      case ExprKind::kCompleted:
        if (expr.is_this) return graph_.ReadyNode(expr.owner);
        return FromRef(e);
      case ExprKind::kOr:
        if (graph_.Needed(self) == kNever) {
          return Stop(ExprLoc(plan_, e), "an empty 'or' is never true");
        }
        notes_.push_back(NoteAt(ExprLoc(plan_, e),
                                "none of the alternatives of this 'or' can "
                                "hold"));
        break;
      case ExprKind::kAtLeast:
        if (graph_.Needed(self) == kNever) {
          return Stop(ExprLoc(plan_, e),
                      fmt::format("this 'atleast' needs {} of its {} "
                                  "alternatives",
                                  expr.n, expr.children.size()));
        }
        notes_.push_back(NoteAt(
            ExprLoc(plan_, e),
            fmt::format("fewer than {} of the alternatives of this 'atleast' "
                        "can hold",
                        expr.n)));
        break;
      default:
        break;
    }
    return FirstFailing(self, kNever);
  }

  static std::vector<Note> Trim(std::vector<Note> notes) {
    if (notes.size() <= kMaxChainNotes) return notes;
    const size_t head = kMaxChainNotes - 4;
    const size_t tail = notes.size() - 3;
    std::vector<Note> trimmed(notes.begin(), notes.begin() + head);
    trimmed.push_back(NoteAt(
        notes[head].loc, fmt::format("... {} more steps ...", tail - head)));
    trimmed.insert(trimmed.end(), notes.begin() + tail, notes.end());
    return trimmed;
  }

  const LintContext& context_;
  const Plan& plan_;
  const WaitGraph& graph_;
  const Achievability& reach_;
  std::vector<Note> notes_;
  std::unordered_set<GoalIndex> visited_;
};

// A goal worth its own BIM203: not needed by a parent that can complete
// without it, and not already explained by a deadlock cycle (BIM201) or
// by its own constraints (BIM209/BIM402).
bool ReportsOnItsOwn(const LintContext& context, GoalIndex g) {
  const Goal& goal = context.plan().goals[g];
  const Achievability& reach = context.achievability();
  GoalIndex parent = context.facts().parent[g];
  if (goal.floating || reach.CanComplete(g) || parent == kNone) return false;
  if (!reach.CanComplete(parent)) return false;
  if (context.cycles().in_deadlock[g]) return false;
  return context.constraints().Satisfiable(g);
}

}  // namespace

std::vector<Note> ExplainNeverHolds(const LintContext& context, NodeId node) {
  return ReasonWalk(context).Explain(node);
}

void RunAchievabilityCheck(const LintContext& context, Reporter& reporter) {
  const Plan& plan = context.plan();
  const WaitGraph& graph = context.wait_graph();
  if (!context.achievability().CanComplete(0) && !plan.goals[0].floating) {
    Diagnostic d = MakeDiagnostic<Code::kNeverCompletes>(
        plan.file, plan.goals[0].loc, "the mission");
    d.notes = ExplainNeverHolds(context, graph.CompleteNode(0));
    d.help =
        "give the last goal in the notes a way to complete, or make it one "
        "alternative of an 'or'";
    reporter.Report(0, std::move(d));
  }
  for (GoalIndex g = 1; g < plan.goals.size(); ++g) {
    if (!ReportsOnItsOwn(context, g)) continue;
    const Goal& goal = plan.goals[g];
    Diagnostic d = MakeDiagnostic<Code::kNeverCompletes>(
        plan.file, goal.loc, fmt::format("goal '{}'", goal.name));
    d.notes = ExplainNeverHolds(context, graph.CompleteNode(g));
    d.help = fmt::format(
        "give '{}' a way to complete, or remove it if it is not needed",
        goal.name);
    reporter.Report(g, std::move(d));
  }
}

}  // namespace biimaps::lint
