// SPDX-License-Identifier: Apache-2.0
#include "lint/dependency_graph.h"

#include <algorithm>

namespace biimaps::lint {

WaitGraph::WaitGraph(const Plan& plan, const PlanFacts& facts)
    : plan_(&plan),
      goals_(static_cast<uint32_t>(plan.goals.size())),
      exprs_(static_cast<uint32_t>(plan.exprs.size())),
      cycle_exempt_(exprs_) {
  const uint32_t nodes = 2 * goals_ + exprs_;
  need_.reserve(nodes);
  input_start_.reserve(nodes + 1);
  input_start_.push_back(0);
  inputs_.reserve(CountInputs(plan, facts));
  // Nodes are added in id order, each appending its inputs: the input
  // lists come out in compressed-row form without a second pass.
  for (GoalIndex g = 0; g < goals_; ++g) AddReadyNode(plan, facts, g);
  for (GoalIndex g = 0; g < goals_; ++g) AddCompleteNode(plan, g);
  for (ExprIndex e = 0; e < exprs_; ++e) AddExprNode(plan, facts, e);
}

// At least as many inputs as the Add* functions append (each list at most
// what it is built from), so the one array is reserved once instead of
// doubling: a grown vector holds up to twice what it uses.
uint32_t WaitGraph::CountInputs(const Plan& plan,
                                const PlanFacts& facts) const {
  size_t count = 0;
  for (const Goal& goal : plan.goals) {
    count += 1 + goal.dependencies.size();                   // R
    count += 1 + std::max<size_t>(1, goal.children.size());  // C
  }
  for (ExprIndex e = 0; e < exprs_; ++e) {
    ExprRole role = facts.expr_role[e];
    if (role == ExprRole::kDependency || role == ExprRole::kCondition) {
      count += std::max<size_t>(1, plan.exprs[e].children.size());
    }
  }
  return static_cast<uint32_t>(count);
}

WaitGraph::NodeKind WaitGraph::KindOf(NodeId n) const {
  if (n < goals_) return NodeKind::kReady;
  if (n < 2 * goals_) return NodeKind::kComplete;
  return NodeKind::kExpr;
}

GoalIndex WaitGraph::GoalOf(NodeId n) const {
  if (n < goals_) return n;
  if (n < 2 * goals_) return n - goals_;
  GoalIndex owner = plan_->exprs[n - 2 * goals_].owner;
  return owner < goals_ ? owner : kNone;
}

ExprIndex WaitGraph::ExprOf(NodeId n) const {
  return n < 2 * goals_ ? kNone : n - 2 * goals_;
}

uint32_t WaitGraph::Needed(NodeId n) const {
  switch (need_[n]) {
    case Need::kAll:
      return input_start_[n + 1] - input_start_[n];
    case Need::kOne:
      return 1;
    case Need::kImpossible:
      return kNever;
    case Need::kAtLeastN:
      return plan_->exprs[ExprOf(n)].n;
  }
  return kNever;
}

void WaitGraph::Seal(Need need) {
  need_.push_back(need);
  input_start_.push_back(static_cast<uint32_t>(inputs_.size()));
}

void WaitGraph::AddReadyNode(const Plan& plan, const PlanFacts& facts,
                             GoalIndex g) {
  if (facts.parent[g] != kNone) inputs_.push_back(ReadyNode(facts.parent[g]));
  for (ExprIndex e : plan.goals[g].dependencies) {
    if (e < exprs_) inputs_.push_back(ExprNode(e));
  }
  Seal(Need::kAll);
}

void WaitGraph::AddCompleteNode(const Plan& plan, GoalIndex g) {
  const Goal& goal = plan.goals[g];
  if (goal.floating) return Seal(Need::kImpossible);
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
  Seal(Need::kAll);
}

void WaitGraph::AddExprNode(const Plan& plan, const PlanFacts& facts,
                            ExprIndex e) {
  const Expr& expr = plan.exprs[e];
  ExprRole role = facts.expr_role[e];
  if (role != ExprRole::kDependency && role != ExprRole::kCondition) {
    return Seal(Need::kAll);  // world logic: no inputs, always holds
  }
  size_t first = inputs_.size();
  switch (expr.kind) {
    case ExprKind::kCompleted: {
      GoalIndex owner = expr.owner < goals_ ? expr.owner : kNone;
      if (expr.is_this) {
        if (owner == kNone) return Seal(Need::kImpossible);
        inputs_.push_back(ReadyNode(owner));
        return Seal(Need::kAll);
      }
      if (expr.goal >= goals_) return Seal(Need::kImpossible);
      inputs_.push_back(CompleteNode(expr.goal));
      if (owner != kNone) {
        bool lineage = role == ExprRole::kDependency
                           ? facts.IsAncestor(expr.goal, owner) ||
                                 facts.IsAncestor(owner, expr.goal)
                           : facts.IsAncestor(expr.goal, owner);
        if (lineage) cycle_exempt_.Set(e);
      }
      return Seal(Need::kAll);
    }
    case ExprKind::kAnd:
    case ExprKind::kOr:
    case ExprKind::kAtLeast:
      for (ExprIndex c : expr.children) {
        if (c > e && c < exprs_) inputs_.push_back(ExprNode(c));
      }
      break;
    default:
      return Seal(Need::kAll);  // a message may always arrive: no inputs
  }
  auto count = static_cast<uint32_t>(inputs_.size() - first);
  if (expr.kind == ExprKind::kAnd) return Seal(Need::kAll);
  if (expr.kind == ExprKind::kOr) {
    return Seal(count > 0 ? Need::kOne : Need::kImpossible);
  }
  Seal(expr.n <= count ? Need::kAtLeastN : Need::kImpossible);
}

// Counting sort of the edges by input: visiting the nodes in id order
// fills each list in ascending order, whatever order the edges came in.
WaitWatchers::WaitWatchers(const WaitGraph& graph) {
  const uint32_t nodes = graph.node_count();
  // start_[n + 2] counts n's watchers first; after the prefix sum,
  // start_[n + 1] is where n's list begins and advances as it is filled,
  // ending where it ends, which is start_[n + 1]'s final meaning.
  start_.assign(static_cast<size_t>(nodes) + 2, 0);
  size_t edges = 0;
  for (NodeId n = 0; n < nodes; ++n) {
    for (NodeId input : graph.Inputs(n)) ++start_[input + 2];
    edges += graph.Inputs(n).size();
  }
  for (size_t i = 2; i < start_.size(); ++i) start_[i] += start_[i - 1];
  watchers_.resize(edges);
  for (NodeId n = 0; n < nodes; ++n) {
    for (NodeId input : graph.Inputs(n)) watchers_[start_[input + 1]++] = n;
  }
  start_.pop_back();
}

BitVector Solve(const WaitGraph& graph, const BitVector& blocked) {
  const uint32_t nodes = graph.node_count();
  const WaitWatchers watchers(graph);
  std::vector<uint32_t> remaining(nodes);
  BitVector holds(nodes);
  std::vector<NodeId> work;
  for (NodeId n = 0; n < nodes; ++n) {
    bool is_blocked = graph.KindOf(n) == WaitGraph::NodeKind::kReady &&
                      n < blocked.size() && blocked[n];
    remaining[n] = is_blocked ? kNever : graph.Needed(n);
    if (remaining[n] == 0) {
      holds.Set(n);
      work.push_back(n);
    }
  }
  while (!work.empty()) {
    NodeId n = work.back();
    work.pop_back();
    for (NodeId w : watchers.Of(n)) {
      if (holds[w] || remaining[w] == kNever) continue;
      if (--remaining[w] == 0) {
        holds.Set(w);
        work.push_back(w);
      }
    }
  }
  return holds;
}

}  // namespace biimaps::lint
