// SPDX-License-Identifier: Apache-2.0
// The goals a blackboard tracks: the plan's static goals plus one copy of
// the target template per discovered target, instantiated under the root
// in the id block of docs/design.md, "Goal ids". Static goal i is node i; the
// nodes of an instance follow the template's pre-order, so every subtree is a
// contiguous range of nodes (the root's range grows with each instance).
//
// Expressions are evaluated per context: context 0 is the static plan,
// context t+1 is instance t. A slot is one expression in one context.
#ifndef BIIMAPS_EXECUTOR_GOAL_GRAPH_H_
#define BIIMAPS_EXECUTOR_GOAL_GRAPH_H_

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "compiler/effective_priority.h"
#include "compiler/plan.h"
#include "executor/cost_model.h"

namespace biimaps::executor {

using NodeIndex = uint32_t;
using SlotIndex = uint32_t;

struct Node {
  std::string name;        // static: the goal's; instance: "Target [x,y,z]"
  GoalIndex goal = kNone;  // the IR goal (the template goal for instances)
  uint32_t id = 0;
  NodeIndex parent = kNone;
  std::vector<NodeIndex> children;
  NodeIndex subtree_end = 0;  // one past the last descendant (not the root)
  uint32_t instance = kNone;  // kNone for static goals
  int priority = 5;
  // Effective priority (compiler/effective_priority.h): lower is preferred;
  // instances take the template's rank.
  uint32_t rank = 0;
  bool leaf = true;
  bool floating = false;               // the goal itself is floating
  bool in_floating = false;            // it or an ancestor is floating
  std::vector<uint32_t> capabilities;  // needed: sorted capability indices
};

struct Instance {
  uint32_t vehicle = 0;  // fleet index of the discoverer
  uint32_t k = 0;        // its k-th target
  Vec3 position;
  NodeIndex first = 0;  // the instance of the template root
};

// What an expression root decides for its goal.
enum class ExprRole : uint8_t { kNone, kDependency, kConstraint, kCondition };

class GoalGraph {
 public:
  // REQUIRES: plan satisfies compiler/plan.h's invariants (front end or
  // binary reader output without errors). The plan must outlive the graph.
  explicit GoalGraph(const Plan& plan);

  [[nodiscard]] const Plan& plan() const { return *plan_; }
  [[nodiscard]] uint32_t size() const {
    return static_cast<uint32_t>(nodes_.size());
  }
  [[nodiscard]] const Node& node(NodeIndex n) const { return nodes_[n]; }
  [[nodiscard]] const std::vector<Instance>& instances() const {
    return instances_;
  }
  // One past the last node of n's subtree.
  [[nodiscard]] NodeIndex SubtreeEnd(NodeIndex n) const {
    return n == 0 ? size() : nodes_[n].subtree_end;
  }
  [[nodiscard]] bool Contains(NodeIndex ancestor, NodeIndex n) const {
    return n >= ancestor && n < SubtreeEnd(ancestor);
  }
  // The node with goal id `id`, if it exists (static or instantiated).
  [[nodiscard]] std::optional<NodeIndex> FindId(uint32_t id) const;
  // The instance for (vehicle, k), if instantiated.
  [[nodiscard]] std::optional<uint32_t> FindInstance(uint32_t vehicle,
                                                     uint32_t k) const;
  // Whether (vehicle, k) names a valid id block for this plan.
  [[nodiscard]] bool ValidBlock(uint32_t vehicle, uint32_t k) const;
  // Adds the instance; returns its index. REQUIRES: ValidBlock and not
  // yet instantiated.
  uint32_t Instantiate(uint32_t vehicle, uint32_t k, const Vec3& position);

  // The operation of node n; nullptr when the goal has none.
  [[nodiscard]] const Operation* OperationOf(NodeIndex n) const;
  // The path of node n's operation from `here`, bound to the instance's
  // target for template goals; just `here` when it has none.
  [[nodiscard]] OpPath PathOfNode(NodeIndex n, const Vec3& here) const;

  // Capability names; vehicle v's sorted capability indices.
  [[nodiscard]] const std::vector<std::string>& capability_names() const {
    return capability_names_;
  }
  [[nodiscard]] const std::vector<uint32_t>& VehicleCapabilities(
      uint32_t v) const {
    return vehicle_caps_[v];
  }
  [[nodiscard]] bool CanDo(uint32_t vehicle, NodeIndex n) const;

  // ---- alternatives of `or` / `atleast` conditions (static goals only)
  // A group is the goals named by `completed` references that are direct
  // children of one `or` or `atleast` (not under a `not`) in the condition
  // of a goal C, restricted to strict descendants of C: the ways C can be
  // met. AlternativeGroups(x): (x, group) for each group x is one of,
  // groups ascending; empty for most goals.
  [[nodiscard]] std::span<const std::pair<NodeIndex, uint32_t>>
  AlternativeGroups(NodeIndex x) const;
  [[nodiscard]] const std::vector<NodeIndex>& AlternativeGroup(
      uint32_t group) const {
    return alternative_groups_[group];
  }

  // ---- expressions: the plan's, then one tree made here for each default
  // condition (plan.h, HasDefaultCondition; the plan holds none), in goal
  // order, so the evaluator treats every condition alike. Indices below
  // plan().exprs.size() are the plan's.
  [[nodiscard]] const Expr& expr(ExprIndex e) const {
    const size_t base = plan_->exprs.size();
    return e < base ? plan_->exprs[e] : default_exprs_[e - base];
  }
  [[nodiscard]] uint32_t expr_count() const {
    return static_cast<uint32_t>(plan_->exprs.size() + default_exprs_.size());
  }
  // Goal g's condition, written or default; kNone for a floating goal.
  [[nodiscard]] ExprIndex ConditionOf(GoalIndex g) const {
    return condition_[g];
  }

  // ---- expression slots
  [[nodiscard]] SlotIndex slot_count() const;
  [[nodiscard]] ExprIndex ExprOf(SlotIndex s) const;
  [[nodiscard]] uint32_t ContextOf(SlotIndex s) const;  // 0 static, t+1
  [[nodiscard]] SlotIndex SlotOf(ExprIndex e, uint32_t context) const;
  // The node that goal g is in `context` (template goals map into the
  // instance; static goals are themselves everywhere).
  [[nodiscard]] NodeIndex NodeOf(GoalIndex g, uint32_t context) const;
  [[nodiscard]] ExprIndex ExprParent(ExprIndex e) const {
    return expr_parent_[e];
  }
  [[nodiscard]] ExprRole RoleOf(ExprIndex e) const { return expr_role_[e]; }
  // Template expressions, in index order (instances evaluate these).
  [[nodiscard]] const std::vector<ExprIndex>& template_exprs() const {
    return template_exprs_;
  }

 private:
  void BuildStatic();
  void BuildDefaultConditions();
  ExprIndex AddDefaultExpr(ExprKind kind, GoalIndex owner, GoalIndex goal);
  void BuildExprTables();
  void BuildCapabilities();
  void BuildAlternatives();
  void AddAlternatives(GoalIndex owner, ExprIndex e);
  // The target node n binds: nullptr for static goals.
  [[nodiscard]] const Vec3* TargetOf(NodeIndex n) const;
  uint32_t CapabilityIndex(const std::string& name);

  const Plan* plan_;
  std::vector<Expr> default_exprs_;   // index plan_->exprs.size() + i
  std::vector<ExprIndex> condition_;  // per goal: ConditionOf
  std::vector<Node> nodes_;
  std::vector<Instance> instances_;
  std::unordered_map<uint64_t, uint32_t> instance_by_block_;  // v*M + k
  std::vector<ExprIndex> expr_parent_;
  std::vector<ExprRole> expr_role_;
  std::vector<ExprIndex> template_exprs_;
  std::vector<uint32_t> template_expr_local_;  // by expr; kNone if static
  std::vector<std::string> capability_names_;
  std::vector<std::vector<uint32_t>> vehicle_caps_;
  std::vector<std::vector<uint32_t>> goal_caps_;  // by IR goal
  std::vector<NodeIndex> template_subtree_size_;  // by template offset
  uint32_t template_rank_ = 0;
  std::vector<std::vector<NodeIndex>> alternative_groups_;
  std::vector<std::pair<NodeIndex, uint32_t>> alternative_of_;  // sorted
};

}  // namespace biimaps::executor

#endif  // BIIMAPS_EXECUTOR_GOAL_GRAPH_H_
