// SPDX-License-Identifier: Apache-2.0
// BIM203: goals that can never complete, and for the root "the mission can
// never complete", with the reason chain in notes: from the goal, through
// the requirement that fails at each step, down to the cause (a floating
// goal, constraints that can never be true, an impossible atleast, a
// cycle).
#include "lint/achievability.h"

#include <fmt/format.h>

#include <memory>
#include <utility>

#include "lint/checks.h"
#include "lint/cycle_check.h"
#include "lint/finding.h"

namespace biimaps::lint {

Achievability ComputeAchievability(const Plan& plan, const WaitGraph& graph,
                                   const ConstraintChains& constraints) {
  Achievability result;
  result.goal_count = static_cast<uint32_t>(plan.goals.size());
  result.blocked = BitVector(plan.goals.size());
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    if (!constraints.Satisfiable(g)) result.blocked.Set(g);
  }
  result.holds = Solve(graph, result.blocked);
  return result;
}

namespace {

using NodeKind = WaitGraph::NodeKind;

constexpr size_t kMaxChainNotes = 24;
constexpr size_t kHeadNotes = kMaxChainNotes - 4;  // then "...", then 3
constexpr size_t kTailNotes = 4;

}  // namespace

// Walks from a node that never holds to the cause, one failing
// requirement per step. Long chains keep their first kHeadNotes notes and
// their last ones; what a walk learns about a goal's completion (how many
// notes follow, and the last of them) is remembered, so explaining many
// goals that fail for the same reason costs linear time overall.
class ReasonWalk {
 public:
  explicit ReasonWalk(const LintContext& context)
      : context_(context),
        plan_(context.plan()),
        graph_(context.wait_graph()),
        reach_(context.achievability()) {}

  std::vector<Note> Explain(NodeId start) {
    if (visit_.empty()) {
      visit_.assign(plan_.goals.size(), 0);
      memo_length_.assign(plan_.goals.size(), kNever);
      memo_tail_.assign(plan_.goals.size(), 0);
    }
    Reset();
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
    Remember();
    return Assemble();
  }

 private:
  void Reset() {
    ++walk_;
    head_.clear();
    tail_.clear();
    count_ = 0;
    path_.clear();
  }

  void Emit(Note note) {
    ++count_;
    if (head_.size() < kHeadNotes) head_.push_back(note);
    tail_.push_back(std::move(note));
    if (tail_.size() > kTailNotes) tail_.erase(tail_.begin());
  }

  // Continues with what an earlier walk found after goal x's completion.
  NodeId Join(GoalIndex x) {
    count_ += memo_length_[x];
    for (const Note& note : tails_[memo_tail_[x]]) {
      tail_.push_back(note);
      if (tail_.size() > kTailNotes) tail_.erase(tail_.begin());
    }
    return kNever;
  }

  void Remember() {
    if (path_.empty()) return;
    auto full = static_cast<uint32_t>(tails_.size());
    tails_.push_back(tail_);
    for (auto [x, at] : path_) {
      uint32_t length = count_ - at;
      memo_length_[x] = length;
      memo_tail_[x] = full;
      if (length < tail_.size()) {
        memo_tail_[x] = static_cast<uint32_t>(tails_.size());
        tails_.emplace_back(tail_.end() - length, tail_.end());
      }
    }
  }

  [[nodiscard]] std::vector<Note> Assemble() const {
    std::vector<Note> notes = head_;
    if (count_ <= kMaxChainNotes) {
      size_t missing = count_ - head_.size();
      notes.insert(notes.end(), tail_.end() - missing, tail_.end());
      return notes;
    }
    notes.push_back(NoteAt(
        tail_[1].loc,
        fmt::format("... {} more steps ...", count_ - kMaxChainNotes + 1)));
    notes.insert(notes.end(), tail_.begin() + 1, tail_.end());
    return notes;
  }

  [[nodiscard]] bool Holds(NodeId n) const { return reach_.holds[n]; }

  [[nodiscard]] NodeId FirstFailing(NodeId n, NodeId skip) const {
    for (NodeId input : graph_.Inputs(n)) {
      if (input != skip && !Holds(input)) return input;
    }
    return kNever;
  }

  NodeId Stop(SourceLoc loc, std::string text) {
    Emit(NoteAt(loc, std::move(text)));
    return kNever;
  }

  NodeId FromComplete(GoalIndex x) {
    const Goal& goal = plan_.goals[x];
    // Only past the head: the head must be written out in full.
    if (memo_length_[x] != kNever && count_ >= kHeadNotes) return Join(x);
    if (visit_[x] == walk_) {
      return Stop(goal.loc, fmt::format("'{}' waits on itself", goal.name));
    }
    visit_[x] = walk_;
    path_.emplace_back(x, count_);
    if (goal.floating) {
      return Stop(goal.loc, fmt::format("'{}' is floating, and floating goals "
                                        "never complete",
                                        goal.name));
    }
    NodeId ready = graph_.ReadyNode(x);
    if (!Holds(ready)) return ready;
    NodeId failing = FirstFailing(graph_.CompleteNode(x), ready);
    // A C -> C edge is the default condition's (plan.h,
    // HasDefaultCondition): the step a written `completed` would note.
    if (failing != kNever && graph_.KindOf(failing) == NodeKind::kComplete) {
      const Goal& sub = plan_.goals[graph_.GoalOf(failing)];
      Emit(NoteAt(sub.loc,
                  fmt::format("'{}' completes only when its sub-goal '{}' "
                              "does",
                              goal.name, sub.name)));
    }
    return failing;
  }

  NodeId FromReady(GoalIndex x) {
    const Goal& goal = plan_.goals[x];
    GoalIndex parent = context_.facts().parent[x];
    if (parent != kNone && !Holds(graph_.ReadyNode(parent))) {
      Emit(NoteAt(goal.loc,
                  fmt::format("'{}' can be ready only when its parent '{}' "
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
      Emit(NoteAt(ExprLoc(plan_, e),
                  fmt::format("'{}' depends on '{}'", owner, target.name)));
    } else {
      Emit(NoteAt(ExprLoc(plan_, e),
                  fmt::format("'{}' completes only when '{}' does", owner,
                              target.name)));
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
        Emit(NoteAt(ExprLoc(plan_, e),
                    "none of the alternatives of this 'or' can "
                    "hold"));
        break;
      case ExprKind::kAtLeast:
        if (graph_.Needed(self) == kNever) {
          return Stop(
              ExprLoc(plan_, e),
              fmt::format("this 'atleast' needs {} but has only {}", expr.n,
                          Counted(expr.children.size(), "alternative")));
        }
        Emit(NoteAt(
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

  const LintContext& context_;
  const Plan& plan_;
  const WaitGraph& graph_;
  const Achievability& reach_;
  uint32_t walk_ = 0;
  std::vector<uint32_t> visit_;  // walk_ when visited by this walk
  std::vector<Note> head_;
  std::vector<Note> tail_;  // the last kTailNotes notes
  uint32_t count_ = 0;      // notes so far
  // Goals whose completion this walk explained, with count_ at the time.
  std::vector<std::pair<GoalIndex, uint32_t>> path_;
  std::vector<uint32_t> memo_length_;  // notes from C(x) on; kNever
  std::vector<uint32_t> memo_tail_;    // index in tails_
  std::vector<std::vector<Note>> tails_;
};

namespace {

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

ReasonExplainer::ReasonExplainer(const LintContext& context)
    : walk_(std::make_unique<ReasonWalk>(context)) {}
ReasonExplainer::~ReasonExplainer() = default;

std::vector<Note> ReasonExplainer::Explain(NodeId node) {
  return walk_->Explain(node);
}

void RunAchievabilityCheck(const LintContext& context, Reporter& reporter) {
  const Plan& plan = context.plan();
  const WaitGraph& graph = context.wait_graph();
  ReasonExplainer explainer(context);
  if (!context.achievability().CanComplete(0) && !plan.goals[0].floating) {
    Diagnostic d = MakeDiagnostic<Code::kNeverCompletes>(
        plan.file, plan.goals[0].loc, "the mission");
    d.notes = explainer.Explain(graph.CompleteNode(0));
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
    d.notes = explainer.Explain(graph.CompleteNode(g));
    d.help = fmt::format(
        "give '{}' a way to complete, or remove it if it is not needed",
        goal.name);
    reporter.Report(g, std::move(d));
  }
}

}  // namespace biimaps::lint
