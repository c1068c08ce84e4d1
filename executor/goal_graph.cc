// SPDX-License-Identifier: Apache-2.0
#include "executor/goal_graph.h"

#include <algorithm>

namespace biimaps::executor {
namespace {

void AddSorted(std::vector<uint32_t>& set, uint32_t value) {
  auto it = std::lower_bound(set.begin(), set.end(), value);
  if (it == set.end() || *it != value) set.insert(it, value);
}

}  // namespace

GoalGraph::GoalGraph(const Plan& plan) : plan_(&plan) {
  BuildCapabilities();
  BuildStatic();
  BuildDefaultConditions();
  BuildExprTables();
  BuildAlternatives();
}

uint32_t GoalGraph::CapabilityIndex(const std::string& name) {
  auto it = std::find(capability_names_.begin(), capability_names_.end(), name);
  if (it != capability_names_.end()) {
    return static_cast<uint32_t>(it - capability_names_.begin());
  }
  capability_names_.push_back(name);
  return static_cast<uint32_t>(capability_names_.size() - 1);
}

// Capabilities a goal needs: its own operation's (payloads only on a
// non-leaf, which combine with sub-goals) plus every ancestor's payload.
// Instances hang under the root, so the template root inherits the root's.
void GoalGraph::BuildCapabilities() {
  const Plan& plan = *plan_;
  std::vector<std::vector<uint32_t>> payload(plan.goals.size());
  goal_caps_.assign(plan.goals.size(), {});
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    const Goal& goal = plan.goals[g];
    GoalIndex up = goal.parent;
    if (up == kNone && plan.targets && g == plan.targets->root) up = 0;
    if (up != kNone && up < g) payload[g] = payload[up];
    goal_caps_[g] = payload[g];
    if (!goal.operation) continue;
    const bool combines = IsPayload(goal.operation->kind);
    if (!IsLeaf(goal) && !combines) continue;
    for (const std::string& cap : RequiredCapabilities(*goal.operation)) {
      const uint32_t index = CapabilityIndex(cap);
      AddSorted(goal_caps_[g], index);
      if (combines) AddSorted(payload[g], index);
    }
  }
  vehicle_caps_.assign(plan.fleet.size(), {});
  for (size_t v = 0; v < plan.fleet.size(); ++v) {
    for (const std::string& cap : plan.fleet[v].capabilities) {
      AddSorted(vehicle_caps_[v], CapabilityIndex(cap));
    }
  }
}

void GoalGraph::BuildStatic() {
  const Plan& plan = *plan_;
  const uint32_t count = plan.static_goal_count;
  nodes_.resize(count);
  const EffectivePriority ranks(plan);
  template_rank_ = ranks.template_rank();
  for (GoalIndex g = 0; g < count; ++g) {
    const Goal& goal = plan.goals[g];
    Node& n = nodes_[g];
    n.name = goal.name;
    n.goal = g;
    n.id = goal.id;
    n.parent = goal.parent;
    for (GoalIndex c : goal.children) {
      if (c < count) n.children.push_back(c);
    }
    n.priority = goal.priority;
    n.rank = ranks.Rank(g);
    n.leaf = n.children.empty();
    n.floating = goal.floating;
    n.in_floating =
        goal.floating || (n.parent != kNone && nodes_[n.parent].in_floating);
    n.capabilities = goal_caps_[g];
  }
  for (GoalIndex g = count; g-- > 0;) {
    Node& n = nodes_[g];
    n.subtree_end =
        n.children.empty() ? g + 1 : nodes_[n.children.back()].subtree_end;
  }
  if (!plan.targets || plan.targets->goal_count == 0) return;
  const GoalIndex root = plan.targets->root;
  const uint32_t t = plan.targets->goal_count;
  template_subtree_size_.assign(t, 1);
  for (uint32_t o = t; o-- > 0;) {
    const Goal& goal = plan.goals[root + o];
    if (goal.children.empty()) continue;
    const uint32_t last = goal.children.back() - root;
    template_subtree_size_[o] = last + template_subtree_size_[last] - o;
  }
}

// The expressions a default condition means, as the plan would hold them
// written out: `completed this` for a leaf, else the `and` of `completed`
// for each goal ForEachDefaultConditionGoal names (its children follow it).
void GoalGraph::BuildDefaultConditions() {
  const Plan& plan = *plan_;
  condition_.resize(plan.goals.size());
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    const Goal& goal = plan.goals[g];
    condition_[g] = goal.condition;
    if (!HasDefaultCondition(goal)) continue;
    if (IsLeaf(goal)) {
      condition_[g] = AddDefaultExpr(ExprKind::kCompleted, g, g);
      continue;
    }
    const ExprIndex all = AddDefaultExpr(ExprKind::kAnd, g, kNone);
    condition_[g] = all;
    ForEachDefaultConditionGoal(plan, g, [&](GoalIndex x) {
      const ExprIndex c = AddDefaultExpr(ExprKind::kCompleted, g, x);
      default_exprs_[all - plan.exprs.size()].children.push_back(c);
    });
  }
}

ExprIndex GoalGraph::AddDefaultExpr(ExprKind kind, GoalIndex owner,
                                    GoalIndex goal) {
  Expr e;
  e.kind = kind;
  e.owner = owner;
  e.goal = goal;
  e.is_this = kind == ExprKind::kCompleted && goal == owner;
  default_exprs_.push_back(std::move(e));
  return static_cast<ExprIndex>(plan_->exprs.size() + default_exprs_.size() -
                                1);
}

void GoalGraph::BuildExprTables() {
  const Plan& plan = *plan_;
  const uint32_t count = expr_count();
  expr_parent_.assign(count, kNone);
  expr_role_.assign(count, ExprRole::kNone);
  template_expr_local_.assign(count, kNone);
  for (ExprIndex e = 0; e < count; ++e) {
    for (ExprIndex c : expr(e).children) {
      if (c < count) expr_parent_[c] = e;
    }
    const GoalIndex owner = expr(e).owner;
    if (owner != kNone && owner < plan.goals.size() &&
        plan.goals[owner].in_template) {
      template_expr_local_[e] = static_cast<uint32_t>(template_exprs_.size());
      template_exprs_.push_back(e);
    }
  }
  for (GoalIndex g = 0; g < plan.goals.size(); ++g) {
    const Goal& goal = plan.goals[g];
    for (ExprIndex e : goal.dependencies) expr_role_[e] = ExprRole::kDependency;
    for (ExprIndex e : goal.constraints) expr_role_[e] = ExprRole::kConstraint;
    if (condition_[g] != kNone)
      expr_role_[condition_[g]] = ExprRole::kCondition;
  }
}

// Every `or` and `atleast` in a static goal's condition, outside any
// `not`, found with an explicit stack (conditions may be deep).
void GoalGraph::BuildAlternatives() {
  const Plan& plan = *plan_;
  for (GoalIndex g = 0; g < plan.static_goal_count; ++g) {
    const ExprIndex root = condition_[g];
    if (root == kNone || root >= expr_count()) continue;
    std::vector<ExprIndex> stack{root};
    while (!stack.empty()) {
      const ExprIndex e = stack.back();
      stack.pop_back();
      const Expr& expr = this->expr(e);
      if (expr.kind == ExprKind::kNot) continue;
      if (expr.kind == ExprKind::kOr || expr.kind == ExprKind::kAtLeast) {
        AddAlternatives(g, e);
      }
      for (ExprIndex c : expr.children) {
        if (c < expr_count()) stack.push_back(c);
      }
    }
  }
  std::sort(alternative_of_.begin(), alternative_of_.end());
}

void GoalGraph::AddAlternatives(GoalIndex owner, ExprIndex e) {
  const Plan& plan = *plan_;
  std::vector<NodeIndex> group;
  for (ExprIndex c : expr(e).children) {
    if (c >= expr_count()) continue;
    const Expr& ref = expr(c);
    if (ref.kind != ExprKind::kCompleted || ref.is_this) continue;
    const GoalIndex x = ref.goal;
    if (x == owner || x >= plan.static_goal_count || !Contains(owner, x)) {
      continue;
    }
    if (std::find(group.begin(), group.end(), x) == group.end()) {
      group.push_back(x);
    }
  }
  if (group.size() < 2) return;
  const auto id = static_cast<uint32_t>(alternative_groups_.size());
  for (NodeIndex x : group) alternative_of_.emplace_back(x, id);
  alternative_groups_.push_back(std::move(group));
}

std::span<const std::pair<NodeIndex, uint32_t>> GoalGraph::AlternativeGroups(
    NodeIndex x) const {
  const auto range = std::equal_range(
      alternative_of_.begin(), alternative_of_.end(),
      std::pair<NodeIndex, uint32_t>{x, 0},
      [](const auto& a, const auto& b) { return a.first < b.first; });
  return {range.first, range.second};
}

std::optional<NodeIndex> GoalGraph::FindId(uint32_t id) const {
  const Plan& plan = *plan_;
  if (auto it = plan.goal_by_id.find(id); it != plan.goal_by_id.end()) {
    return it->second;
  }
  if (!plan.targets || plan.targets->goal_count == 0 ||
      id < plan.static_id_end) {
    return std::nullopt;
  }
  const uint64_t rel = id - plan.static_id_end;
  const uint64_t block = rel / plan.targets->goal_count;
  const auto offset = static_cast<uint32_t>(rel % plan.targets->goal_count);
  const uint64_t m = plan.targets->max_per_vehicle;
  if (m == 0) return std::nullopt;
  auto inst = FindInstance(static_cast<uint32_t>(block / m),
                           static_cast<uint32_t>(block % m));
  if (!inst) return std::nullopt;
  return instances_[*inst].first + offset;
}

std::optional<uint32_t> GoalGraph::FindInstance(uint32_t vehicle,
                                                uint32_t k) const {
  if (!plan_->targets) return std::nullopt;
  const uint64_t key = uint64_t{vehicle} * plan_->targets->max_per_vehicle + k;
  auto it = instance_by_block_.find(key);
  if (it == instance_by_block_.end()) return std::nullopt;
  return it->second;
}

bool GoalGraph::ValidBlock(uint32_t vehicle, uint32_t k) const {
  const Plan& plan = *plan_;
  return plan.targets && plan.targets->goal_count > 0 &&
         vehicle < plan.fleet.size() && k < plan.targets->max_per_vehicle;
}

uint32_t GoalGraph::Instantiate(uint32_t vehicle, uint32_t k,
                                const Vec3& position) {
  const Plan& plan = *plan_;
  const TargetTemplate& tt = *plan.targets;
  const auto index = static_cast<uint32_t>(instances_.size());
  const NodeIndex first = size();
  const uint64_t block = TargetBlockStart(plan, vehicle, k);
  instances_.push_back(Instance{vehicle, k, position, first});
  instance_by_block_.emplace(uint64_t{vehicle} * tt.max_per_vehicle + k, index);
  for (uint32_t o = 0; o < tt.goal_count; ++o) {
    const GoalIndex g = tt.root + o;
    const Goal& goal = plan.goals[g];
    Node n;
    n.name = TargetGoalName(goal.name, position);
    n.goal = g;
    n.id = static_cast<uint32_t>(block + goal.id);
    n.parent = o == 0 ? 0 : first + (goal.parent - tt.root);
    for (GoalIndex c : goal.children)
      n.children.push_back(first + (c - tt.root));
    n.subtree_end = first + o + template_subtree_size_[o];
    n.instance = index;
    n.priority = tt.priority;
    n.rank = template_rank_;
    n.leaf = n.children.empty();
    n.floating = goal.floating;
    n.in_floating = goal.floating || (o > 0 && nodes_[n.parent].in_floating);
    n.capabilities = goal_caps_[g];
    nodes_.push_back(std::move(n));
  }
  nodes_[0].children.push_back(first);
  nodes_[0].leaf = false;
  return index;
}

const Operation* GoalGraph::OperationOf(NodeIndex n) const {
  const Goal& goal = plan_->goals[nodes_[n].goal];
  return goal.operation ? &*goal.operation : nullptr;
}

const Vec3* GoalGraph::TargetOf(NodeIndex n) const {
  const uint32_t inst = nodes_[n].instance;
  return inst == kNone ? nullptr : &instances_[inst].position;
}

OpPath GoalGraph::PathOfNode(NodeIndex n, const Vec3& here) const {
  const Operation* op = OperationOf(n);
  if (op == nullptr) return OpPath{{here}, 0, 0};
  return PathOf(*op, TargetOf(n), here);
}

bool GoalGraph::CanDo(uint32_t vehicle, NodeIndex n) const {
  if (vehicle >= vehicle_caps_.size()) return false;
  const auto& have = vehicle_caps_[vehicle];
  const auto& need = nodes_[n].capabilities;
  return std::includes(have.begin(), have.end(), need.begin(), need.end());
}

SlotIndex GoalGraph::slot_count() const {
  return static_cast<SlotIndex>(expr_count() +
                                instances_.size() * template_exprs_.size());
}

ExprIndex GoalGraph::ExprOf(SlotIndex s) const {
  const size_t base = expr_count();
  if (s < base) return s;
  return template_exprs_[(s - base) % template_exprs_.size()];
}

uint32_t GoalGraph::ContextOf(SlotIndex s) const {
  const size_t base = expr_count();
  if (s < base) return 0;
  return static_cast<uint32_t>((s - base) / template_exprs_.size()) + 1;
}

SlotIndex GoalGraph::SlotOf(ExprIndex e, uint32_t context) const {
  if (context == 0 || template_expr_local_[e] == kNone) return e;
  return static_cast<SlotIndex>(expr_count() +
                                (context - 1) * template_exprs_.size() +
                                template_expr_local_[e]);
}

NodeIndex GoalGraph::NodeOf(GoalIndex g, uint32_t context) const {
  if (g == kNone || g >= plan_->goals.size()) return kNone;
  if (!plan_->goals[g].in_template) {
    return g < plan_->static_goal_count ? g : kNone;
  }
  if (context == 0) return kNone;
  return instances_[context - 1].first + (g - plan_->targets->root);
}

}  // namespace biimaps::executor
