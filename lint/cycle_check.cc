// SPDX-License-Identifier: Apache-2.0
// BIM201/BIM202 (cycles of the wait graph) and BIM204 (a dependency on an
// ancestor or a descendant, which the cycle search leaves to this rule).
#include "lint/cycle_check.h"

#include <fmt/format.h>

#include <algorithm>
#include <deque>
#include <span>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "lint/checks.h"
#include "lint/expr_walk.h"
#include "lint/finding.h"

namespace biimaps::lint {
namespace {

using NodeKind = WaitGraph::NodeKind;

// The edges cycle detection follows: a node's inputs, minus exempt ones.
std::span<const NodeId> CycleInputs(const WaitGraph& graph, NodeId n) {
  if (graph.CycleExempt(n)) return {};
  return graph.Inputs(n);
}

// Strongly connected components by Pearce's variant of Tarjan's algorithm
// ("A space-efficient algorithm for finding strongly connected
// components", 2016), with an explicit call stack instead of recursion:
// one rank per node serves as Tarjan's index and low link, and a finished
// node's rank is its component's number, counted down from the node count
// so that it is above every rank still in use. One array of 4 bytes per
// node and a bit, where Tarjan keeps two arrays and a byte.
class Tarjan {
 public:
  explicit Tarjan(const WaitGraph& graph)
      : graph_(graph),
        rank_(graph.node_count(), 0),
        root_(graph.node_count()),
        component_(graph.node_count()) {}

  // The components of more than one node, each sorted.
  std::vector<std::vector<NodeId>> Run() {
    for (NodeId start = 0; start < graph_.node_count(); ++start) {
      if (rank_[start] != 0) continue;
      Enter(start);
      while (!calls_.empty()) Step();
    }
    return std::move(components_);
  }

 private:
  struct Frame {
    NodeId node;
    uint32_t next;  // the next input to follow
  };

  void Enter(NodeId n) {
    rank_[n] = next_rank_++;
    root_.Set(n);
    calls_.push_back({n, 0});
  }

  // v waits on w, which is finished or on the stack.
  void Lower(NodeId v, NodeId w) {
    if (rank_[w] < rank_[v]) {
      rank_[v] = rank_[w];
      root_.Assign(v, false);
    }
  }

  void Step() {
    NodeId v = calls_.back().node;
    std::span<const NodeId> inputs = CycleInputs(graph_, v);
    if (calls_.back().next < inputs.size()) {
      NodeId w = inputs[calls_.back().next++];
      if (rank_[w] == 0) {
        Enter(w);
      } else {
        Lower(v, w);
      }
      return;
    }
    calls_.pop_back();
    Finish(v);
    if (!calls_.empty()) Lower(calls_.back().node, v);
  }

  void Finish(NodeId v) {
    if (!root_[v]) {
      stack_.push_back(v);
      return;
    }
    std::vector<NodeId> component{v};
    --next_rank_;
    while (!stack_.empty() && rank_[v] <= rank_[stack_.back()]) {
      NodeId w = stack_.back();
      stack_.pop_back();
      rank_[w] = component_;
      --next_rank_;
      component.push_back(w);
    }
    rank_[v] = component_--;
    if (component.size() > 1) {
      std::sort(component.begin(), component.end());
      components_.push_back(std::move(component));
    }
  }

  const WaitGraph& graph_;
  std::vector<uint32_t> rank_;  // 0: not visited yet
  BitVector root_;              // no input found of a lower rank yet
  std::vector<NodeId> stack_;
  std::vector<Frame> calls_;
  std::vector<std::vector<NodeId>> components_;
  uint32_t next_rank_ = 1;
  uint32_t component_;  // the next component's number (never 0)
};

// Evaluates one component alone: its inputs from outside (and exempt
// edges) are taken to hold. Sets holds[n] for the members that can hold.
// Made only when there is a component, after the search has freed its
// arrays, so the two never hold memory together.
class ComponentEvaluator {
 public:
  explicit ComponentEvaluator(const WaitGraph& graph)
      : graph_(graph),
        watchers_(graph),
        mark_(graph.node_count(), 0),
        remaining_(graph.node_count(), 0),
        holds_(graph.node_count(), 0) {}

  void Evaluate(const std::vector<NodeId>& members, uint32_t id) {
    id_ = id + 1;
    for (NodeId n : members) mark_[n] = id_;
    std::vector<NodeId> work;
    for (NodeId n : members) {
      uint32_t rem = graph_.Needed(n);
      for (NodeId input : graph_.Inputs(n)) {
        bool outside = graph_.CycleExempt(n) || !Inside(input);
        if (outside && rem != kNever && rem > 0) --rem;
      }
      remaining_[n] = rem;
      if (rem == 0) {
        holds_[n] = 1;
        work.push_back(n);
      }
    }
    while (!work.empty()) {
      NodeId n = work.back();
      work.pop_back();
      for (NodeId w : watchers_.Of(n)) {
        if (!Inside(w) || graph_.CycleExempt(w) || holds_[w]) continue;
        if (remaining_[w] == kNever) continue;
        if (--remaining_[w] == 0) {
          holds_[w] = 1;
          work.push_back(w);
        }
      }
    }
  }

  [[nodiscard]] bool Inside(NodeId n) const { return mark_[n] == id_; }
  [[nodiscard]] bool Holds(NodeId n) const { return holds_[n] != 0; }

 private:
  const WaitGraph& graph_;
  const WaitWatchers watchers_;
  std::vector<uint32_t> mark_;
  std::vector<uint32_t> remaining_;
  std::vector<uint8_t> holds_;
  uint32_t id_ = 0;
};

// The shortest cycle through `start` among nodes `allowed` accepts, as
// start -> ... -> last (last waits on start). Empty if there is none.
// A default condition's C(g) -> C(X) edges count as the three steps they
// stand for (C(g) -> its `and` -> `completed X` -> C(X), how the condition
// would read written out), taken in the same order, so the cycle chosen
// does not depend on whether the condition is written.
template <typename Allowed>
std::vector<NodeId> ShortestCycle(const WaitGraph& graph, NodeId start,
                                  Allowed&& allowed) {
  // stage 0: a node to expand; 1: n's default `and`; 2: its `completed`
  // operand for `to`.
  struct Item {
    NodeId n;
    uint8_t stage;
    NodeId to;
  };
  std::unordered_map<NodeId, NodeId> previous;
  std::deque<Item> queue{{start, 0, kNever}};
  previous.emplace(start, kNever);
  auto path_to = [&](NodeId n) {
    std::vector<NodeId> path;
    for (NodeId at = n; at != kNever; at = previous[at]) path.push_back(at);
    std::reverse(path.begin(), path.end());
    return path;
  };
  auto default_edge = [&](NodeId n, NodeId w) {
    return graph.KindOf(n) == NodeKind::kComplete &&
           graph.KindOf(w) == NodeKind::kComplete;
  };
  while (!queue.empty()) {
    const Item item = queue.front();
    queue.pop_front();
    const NodeId n = item.n;
    if (item.stage == 2) {
      const NodeId w = item.to;
      if (w == start) return path_to(n);
      if (!allowed(w) || previous.count(w) != 0) continue;
      previous.emplace(w, n);
      queue.push_back({w, 0, kNever});
      continue;
    }
    bool and_queued = false;
    for (NodeId w : CycleInputs(graph, n)) {
      if (default_edge(n, w)) {
        if (item.stage == 1) queue.push_back({n, 2, w});
        and_queued = and_queued || (item.stage == 0 && allowed(w));
        continue;
      }
      if (item.stage == 1) continue;
      if (w == start) return path_to(n);
      if (!allowed(w) || previous.count(w) != 0) continue;
      previous.emplace(w, n);
      queue.push_back({w, 0, kNever});
    }
    if (and_queued) queue.push_back({n, 1, kNever});
  }
  return {};
}

// A member of a deadlocked component that lies on a cycle of members that
// never hold: from any such member, some input never holds either.
template <typename Allowed>
NodeId NodeOnCycle(const WaitGraph& graph, NodeId start, Allowed&& allowed) {
  std::unordered_set<NodeId> seen;
  NodeId n = start;
  while (seen.insert(n).second) {
    NodeId next = kNever;
    for (NodeId w : CycleInputs(graph, n)) {
      if (allowed(w)) {
        next = w;
        break;
      }
    }
    if (next == kNever) return kNever;
    n = next;
  }
  return n;
}

NodeId FindBreaker(const Plan& plan, const WaitGraph& graph,
                   const ComponentEvaluator& evaluator,
                   const std::vector<NodeId>& members) {
  for (NodeId n : members) {
    ExprIndex e = graph.ExprOf(n);
    if (e == kNone) continue;
    ExprKind kind = plan.exprs[e].kind;
    if (kind != ExprKind::kOr && kind != ExprKind::kAtLeast) continue;
    for (NodeId input : graph.Inputs(n)) {
      if (!evaluator.Inside(input)) return n;
    }
  }
  return kNever;
}

void ClassifyCycle(const Plan& plan, const WaitGraph& graph,
                   const ComponentEvaluator& evaluator, Cycle& cycle) {
  auto inside = [&](NodeId n) { return evaluator.Inside(n); };
  auto stuck = [&](NodeId n) {
    return evaluator.Inside(n) && !evaluator.Holds(n);
  };
  NodeId first_stuck = kNever;
  for (NodeId n : cycle.members) {
    if (!evaluator.Holds(n)) {
      first_stuck = n;
      break;
    }
  }
  cycle.deadlocks = first_stuck != kNever;
  if (cycle.deadlocks) {
    NodeId on_cycle = NodeOnCycle(graph, first_stuck, stuck);
    if (on_cycle != kNever) cycle.path = ShortestCycle(graph, on_cycle, stuck);
    if (cycle.path.empty()) {
      cycle.path = ShortestCycle(graph, first_stuck, inside);
    }
    return;
  }
  cycle.breaker = FindBreaker(plan, graph, evaluator, cycle.members);
  NodeId start = cycle.breaker != kNever ? cycle.breaker : cycle.members[0];
  cycle.path = ShortestCycle(graph, start, inside);
}

}  // namespace

CycleAnalysis AnalyzeCycles(const Plan& plan, const WaitGraph& graph) {
  CycleAnalysis analysis;
  analysis.in_deadlock.assign(plan.goals.size(), 0);
  std::vector<std::vector<NodeId>> components = Tarjan(graph).Run();
  if (components.empty()) return analysis;
  ComponentEvaluator evaluator(graph);
  // Deterministic order: by smallest member.
  std::sort(components.begin(), components.end());
  for (uint32_t id = 0; id < components.size(); ++id) {
    evaluator.Evaluate(components[id], id);
    Cycle cycle;
    cycle.members = std::move(components[id]);
    ClassifyCycle(plan, graph, evaluator, cycle);
    if (cycle.deadlocks) {
      for (NodeId n : cycle.members) {
        if (graph.KindOf(n) != NodeKind::kExpr && !evaluator.Holds(n)) {
          analysis.in_deadlock[graph.GoalOf(n)] = 1;
        }
      }
    }
    analysis.cycles.push_back(std::move(cycle));
  }
  return analysis;
}

}  // namespace biimaps::lint
