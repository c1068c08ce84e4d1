// SPDX-License-Identifier: Apache-2.0
// The wait graph: what must hold before a goal can be ready, and before
// it can complete. One node per goal for "can be ready" (R), one per goal
// for "can complete" (C), and one per goal-logic expression (E); each node
// lists the nodes it waits on (its inputs) and how many of them it needs:
//
//   R(g) waits on R(parent) and on every dependency of g (all of them);
//        a goal is ready only if its ancestors' dependencies hold too.
//   C(g) waits on R(g) and on g's condition (both); a floating goal never
//        completes (it has no condition and does not count). The default
//        condition (plan.h, HasDefaultCondition) is no expression: C(g)
//        waits on C(X) directly for each non-floating sub-goal X, and a
//        leaf's on R(g) alone. So a C -> C edge is always a default's.
//   E(completed X) waits on C(X); E(completed this) on R(owner);
//   E(and) on all children; E(or) on one; E(atleast n) on n;
//   E(message) on nothing: a message may always arrive.
//
// Readiness also needs the goal's constraints (with its ancestors') to be
// satisfiable; that is not an edge but a `blocked` input to Solve, so the
// graph does not depend on the constraint analysis.
#ifndef BIIMAPS_LINT_DEPENDENCY_GRAPH_H_
#define BIIMAPS_LINT_DEPENDENCY_GRAPH_H_

#include <cstdint>
#include <span>
#include <vector>

#include "compiler/plan.h"
#include "lint/bit_vector.h"
#include "lint/plan_facts.h"

namespace biimaps::lint {

using NodeId = uint32_t;

// Needed() of a node that can never hold (a floating goal's completion, a
// reference to an unknown goal, an atleast asking for more than it has).
inline constexpr uint32_t kNever = UINT32_MAX;

// Memory (docs/performance.md, "Memory"): the inputs are one compressed-row
// table (an offset per node, one array of inputs, reserved from an exact
// count), Needed() is a one-byte code per node decoded against the plan,
// and the cycle exemptions one bit per expression. The reverse edges
// (WaitWatchers) are not kept: the two passes that need them build them
// and drop them.
class WaitGraph {
 public:
  enum class NodeKind : uint8_t { kReady, kComplete, kExpr };

  // `plan` must outlive the graph.
  WaitGraph(const Plan& plan, const PlanFacts& facts);

  [[nodiscard]] uint32_t node_count() const {
    return static_cast<uint32_t>(need_.size());
  }
  [[nodiscard]] NodeId ReadyNode(GoalIndex g) const { return g; }
  [[nodiscard]] NodeId CompleteNode(GoalIndex g) const { return goals_ + g; }
  [[nodiscard]] NodeId ExprNode(ExprIndex e) const { return 2 * goals_ + e; }
  [[nodiscard]] NodeKind KindOf(NodeId n) const;
  // The goal of an R or C node, or the owner goal of an E node.
  [[nodiscard]] GoalIndex GoalOf(NodeId n) const;
  // The expression of an E node; kNone otherwise.
  [[nodiscard]] ExprIndex ExprOf(NodeId n) const;

  [[nodiscard]] std::span<const NodeId> Inputs(NodeId n) const {
    return {inputs_.data() + input_start_[n],
            inputs_.data() + input_start_[n + 1]};
  }
  // How many inputs must hold for n to hold; kNever.
  [[nodiscard]] uint32_t Needed(NodeId n) const;

  // True for an E(completed X) node whose edge to C(X) is left out of
  // cycle detection because another rule already reports it: a
  // dependency on an ancestor or descendant (BIM204), a condition naming
  // an ancestor (BIM206).
  [[nodiscard]] bool CycleExempt(NodeId n) const {
    return KindOf(n) == NodeKind::kExpr && cycle_exempt_[ExprOf(n)];
  }

 private:
  // What Needed() is, per node: all of its inputs, one, never, or the n of
  // its atleast expression.
  enum class Need : uint8_t { kAll, kOne, kImpossible, kAtLeastN };

  [[nodiscard]] uint32_t CountInputs(const Plan& plan,
                                     const PlanFacts& facts) const;
  void AddReadyNode(const Plan& plan, const PlanFacts& facts, GoalIndex g);
  void AddCompleteNode(const Plan& plan, GoalIndex g);
  void AddExprNode(const Plan& plan, const PlanFacts& facts, ExprIndex e);
  void Seal(Need need);

  const Plan* plan_;
  uint32_t goals_ = 0;
  uint32_t exprs_ = 0;
  std::vector<Need> need_;
  std::vector<uint32_t> input_start_;
  std::vector<NodeId> inputs_;
  BitVector cycle_exempt_;
};

// The wait graph's edges reversed: the nodes that list n as an input (once
// per listing), in compressed-row form. Built from the graph's input lists
// in one counting pass; each list comes out in ascending node order.
class WaitWatchers {
 public:
  explicit WaitWatchers(const WaitGraph& graph);

  [[nodiscard]] std::span<const NodeId> Of(NodeId n) const {
    return {watchers_.data() + start_[n], watchers_.data() + start_[n + 1]};
  }

 private:
  std::vector<uint32_t> start_;
  std::vector<NodeId> watchers_;
};

// The least fixed point: which nodes can ever hold, given that R(g) for
// every g with blocked[g] set never holds (g < blocked.size()). Linear in
// the graph size (counter-based, as in Horn satisfiability).
BitVector Solve(const WaitGraph& graph, const BitVector& blocked);

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_DEPENDENCY_GRAPH_H_
