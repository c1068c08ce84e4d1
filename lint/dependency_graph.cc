// SPDX-License-Identifier: Apache-2.0
#include "lint/dependency_graph.h"

namespace biimaps::lint {

WaitGraph::WaitGraph(const Plan& plan, const PlanFacts& facts)
    : goals_(static_cast<uint32_t>(plan.goals.size())),
      exprs_(static_cast<uint32_t>(plan.exprs.size())) {
  const uint32_t nodes = 2 * goals_ + exprs_;
  needed_.reserve(nodes);
  input_start_.reserve(nodes + 1);
  input_start_.push_back(0);
  cycle_exempt_.assign(exprs_, 0);
  expr_owner_.assign(exprs_, kNone);
  // Nodes are added in id order, each appending its inputs: the input
  // lists come out in compressed-row form without a second pass.
  for (GoalIndex g = 0; g < goals_; ++g) AddReadyNode(plan, facts, g);
  for (GoalIndex g = 0; g < goals_; ++g) AddCompleteNode(plan, g);
  for (ExprIndex e = 0; e < exprs_; ++e) AddExprNode(plan, facts, e);
  BuildWatchers();
}

WaitGraph::NodeKind WaitGraph::KindOf(NodeId n) const {
  if (n < goals_) return NodeKind::kReady;
  if (n < 2 * goals_) return NodeKind::kComplete;
  return NodeKind::kExpr;
}

GoalIndex WaitGraph::GoalOf(NodeId n) const {
  if (n < goals_) return n;
  if (n < 2 * goals_) return n - goals_;
  return expr_owner_[n - 2 * goals_];
}

ExprIndex WaitGraph::ExprOf(NodeId n) const {
  return n < 2 * goals_ ? kNone : n - 2 * goals_;
}

void WaitGraph::Seal(uint32_t needed) {
  needed_.push_back(needed);
  input_start_.push_back(static_cast<uint32_t>(inputs_.size()));
}

void WaitGraph::AddReadyNode(const Plan& plan, const PlanFacts& facts,
                             GoalIndex g) {
  size_t first = inputs_.size();
  if (facts.parent[g] != kNone) inputs_.push_back(ReadyNode(facts.parent[g]));
  for (ExprIndex e : plan.goals[g].dependencies) {
    if (e < exprs_) inputs_.push_back(ExprNode(e));
  }
  Seal(static_cast<uint32_t>(inputs_.size() - first));
}

void WaitGraph::AddCompleteNode(const Plan& plan, GoalIndex g) {
  const Goal& goal = plan.goals[g];
  if (goal.floating) return Seal(kNever);
  size_t first = inputs_.size();
  inputs_.push_back(ReadyNode(g));
  if (goal.condition < exprs_) {
    inputs_.push_back(ExprNode(goal.condition));
  } else {
    // The default condition, as edges with no expression node between: a
    // leaf's own operation (it can finish once the leaf is ready, already
    // an input), a non-leaf's sub-goals' completions.
    ForEachDefaultConditionGoal(plan, g, [&](GoalIndex x) {
      if (x != g && x < goals_) inputs_.push_back(CompleteNode(x));
    });
  }
  Seal(static_cast<uint32_t>(inputs_.size() - first));
}

void WaitGraph::AddExprNode(const Plan& plan, const PlanFacts& facts,
                            ExprIndex e) {
  const Expr& expr = plan.exprs[e];
  expr_owner_[e] = expr.owner < goals_ ? expr.owner : kNone;
  ExprRole role = facts.expr_role[e];
  if (role != ExprRole::kDependency && role != ExprRole::kCondition) {
    return Seal(0);  // world logic: not part of the wait graph
  }
  size_t first = inputs_.size();
  switch (expr.kind) {
    case ExprKind::kCompleted: {
      GoalIndex owner = expr_owner_[e];
      if (expr.is_this) {
        if (owner == kNone) return Seal(kNever);
        inputs_.push_back(ReadyNode(owner));
        return Seal(1);
      }
      if (expr.goal >= goals_) return Seal(kNever);
      inputs_.push_back(CompleteNode(expr.goal));
      if (owner != kNone) {
        bool lineage = role == ExprRole::kDependency
                           ? facts.IsAncestor(expr.goal, owner) ||
                                 facts.IsAncestor(owner, expr.goal)
                           : facts.IsAncestor(expr.goal, owner);
        cycle_exempt_[e] = lineage ? 1 : 0;
      }
      return Seal(1);
    }
    case ExprKind::kAnd:
    case ExprKind::kOr:
    case ExprKind::kAtLeast:
      for (ExprIndex c : expr.children) {
        if (c > e && c < exprs_) inputs_.push_back(ExprNode(c));
      }
      break;
    default:
      return Seal(0);  // a message may always arrive
  }
  auto count = static_cast<uint32_t>(inputs_.size() - first);
  if (expr.kind == ExprKind::kAnd) return Seal(count);
  if (expr.kind == ExprKind::kOr) return Seal(count > 0 ? 1 : kNever);
  Seal(expr.n <= count ? expr.n : kNever);
}

void WaitGraph::BuildWatchers() {
  const uint32_t nodes = node_count();
  watcher_start_.assign(nodes + 1, 0);
  for (NodeId input : inputs_) ++watcher_start_[input + 1];
  for (uint32_t n = 0; n < nodes; ++n) {
    watcher_start_[n + 1] += watcher_start_[n];
  }
  watchers_.resize(inputs_.size());
  std::vector<uint32_t> fill(watcher_start_.begin(), watcher_start_.end() - 1);
  for (NodeId n = 0; n < nodes; ++n) {
    for (NodeId input : Inputs(n)) watchers_[fill[input]++] = n;
  }
}

std::vector<uint8_t> Solve(const WaitGraph& graph,
                           const std::vector<uint8_t>& blocked) {
  const uint32_t nodes = graph.node_count();
  std::vector<uint32_t> remaining(nodes);
  std::vector<uint8_t> holds(nodes, 0);
  std::vector<NodeId> work;
  for (NodeId n = 0; n < nodes; ++n) {
    bool is_blocked = graph.KindOf(n) == WaitGraph::NodeKind::kReady &&
                      n < blocked.size() && blocked[n] != 0;
    remaining[n] = is_blocked ? kNever : graph.Needed(n);
    if (remaining[n] == 0) {
      holds[n] = 1;
      work.push_back(n);
    }
  }
  while (!work.empty()) {
    NodeId n = work.back();
    work.pop_back();
    for (NodeId w : graph.Watchers(n)) {
      if (holds[w] || remaining[w] == kNever) continue;
      if (--remaining[w] == 0) {
        holds[w] = 1;
        work.push_back(w);
      }
    }
  }
  return holds;
}

}  // namespace biimaps::lint
