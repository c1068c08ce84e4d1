// SPDX-License-Identifier: Apache-2.0
#include "executor/goal_state.h"

#include <algorithm>
#include <cmath>

namespace biimaps::executor {
namespace {

bool Compare(double lhs, CompareOp op, double rhs) {
  switch (op) {
    case CompareOp::kEq:
      return lhs == rhs;
    case CompareOp::kNe:
      return lhs != rhs;
    case CompareOp::kLt:
      return lhs < rhs;
    case CompareOp::kLe:
      return lhs <= rhs;
    case CompareOp::kGt:
      return lhs > rhs;
    case CompareOp::kGe:
      return lhs >= rhs;
  }
  return false;
}

double InitialValue(const WorldVariable& v) {
  double value = v.initial.value_or(0.0);
  if (v.min && value < *v.min) value = *v.min;
  if (v.max && value > *v.max) value = *v.max;
  return value;
}

// Effective priority first (the rank, lower preferred), then the id.
uint64_t KeyOf(const Node& n) {
  return (static_cast<uint64_t>(n.rank) << 32) | n.id;
}

}  // namespace

GoalState::GoalState(const Plan& plan, EvaluationMode mode)
    : shape_(std::make_shared<Shape>(plan)), mode_(mode) {
  world_.reserve(plan.variables.size());
  for (const WorldVariable& v : plan.variables)
    world_.push_back(InitialValue(v));
  shape_->var_watchers.assign(plan.variables.size(), {});
  var_index_.assign(plan.variables.size(), {});
  slots_.assign(graph().expr_count(), Slot{});
  InitNodes(0, graph().size());
  std::vector<ExprIndex> statics;
  for (ExprIndex e = 0; e < graph().expr_count(); ++e) {
    const GoalIndex owner = graph().expr(e).owner;
    if (owner == kNone || owner >= plan.goals.size() ||
        !plan.goals[owner].in_template) {
      statics.push_back(e);
    }
  }
  InitContext(0, statics);
  for (NodeIndex n = 0; n < graph().size(); ++n) Refresh(n);
}

GoalState::Shape& GoalState::MutableShape() {
  // A state shared with nobody else may write its shape in place; use_count
  // is exact here, as the copies sharing a shape live in one thread (each
  // simulated run builds its own).
  if (shape_.use_count() > 1) shape_ = std::make_shared<Shape>(*shape_);
  return *shape_;
}

// Sizes the per-node tables for [first, end).
void GoalState::InitNodes(NodeIndex first, NodeIndex end) {
  const Plan& plan = graph().plan();
  Shape& shape = MutableShape();
  op_done_.resize(end, false);
  asserted_.resize(end, Assertion::kNone);
  for (auto& v : cond_) v.resize(end, false);
  for (auto& v : complete_) v.resize(end, false);
  unmet_.resize(end, 0);
  in_set_.resize(end, 0);
  shape.completion_watchers.resize(end);
  shape.this_watchers.resize(end);
  for (NodeIndex n = first; n < end; ++n) {
    const Goal& goal = plan.goals[graph().node(n).goal];
    unmet_[n] = static_cast<uint32_t>(goal.dependencies.size() +
                                      goal.constraints.size());
  }
}

void GoalState::Watch(SlotIndex s) {
  Shape& shape = MutableShape();
  const Expr& e = shape.graph.expr(shape.graph.ExprOf(s));
  const uint32_t context = shape.graph.ContextOf(s);
  if (e.kind == ExprKind::kCompleted) {
    const NodeIndex n = e.is_this ? shape.graph.NodeOf(e.owner, context)
                                  : shape.graph.NodeOf(e.goal, context);
    if (n == kNone) return;
    (e.is_this ? shape.this_watchers : shape.completion_watchers)[n].push_back(
        s);
  } else if (e.kind == ExprKind::kVar &&
             e.variable < shape.var_watchers.size()) {
    shape.var_watchers[e.variable].push_back(s);
  } else if (e.kind == ExprKind::kMessage) {
    shape.message_slots.push_back(s);
    shape.message_by_type[e.text.str()].push_back(s);
  }
}

// Every slot starts false with zero counts, which is consistent; then each
// slot is evaluated once, children first, and changes propagate.
void GoalState::InitContext(uint32_t context,
                            const std::vector<ExprIndex>& exprs) {
  for (size_t k = exprs.size(); k > 0; --k) {
    const ExprIndex expr = exprs[k - 1];
    const SlotIndex s = graph().SlotOf(expr, context);
    Watch(s);
    for (uint8_t layer = 0; layer < 2; ++layer) {
      queue_.push_back(Work{false, layer, s});
    }
  }
  Run();
}

void GoalState::Run() {
  while (!queue_.empty()) {
    const Work w = queue_.front();
    queue_.pop_front();
    if (w.goal) {
      UpdateCompletion(w.index, w.layer);
    } else {
      UpdateSlot(w.index, w.layer);
    }
  }
}

// A message condition without a source accepts the type from any module.
bool GoalState::Received(const std::string& type,
                         const std::string& source) const {
  if (!source.empty()) return messages_.count({type, source}) > 0;
  auto it = messages_.lower_bound({type, std::string()});
  return it != messages_.end() && it->first == type;
}

bool GoalState::Evaluate(SlotIndex s, uint8_t layer) const {
  const Expr& e = graph().expr(graph().ExprOf(s));
  const uint32_t context = graph().ContextOf(s);
  const uint32_t count = slots_[s].count[layer];
  switch (e.kind) {
    case ExprKind::kCompleted: {
      if (e.is_this) {
        const NodeIndex n = graph().NodeOf(e.owner, context);
        return n != kNone && op_done_[n];
      }
      const NodeIndex n = graph().NodeOf(e.goal, context);
      return n != kNone && complete_[layer][n];
    }
    case ExprKind::kMessage:
      return Received(e.text.str(), e.source.str());
    case ExprKind::kVar:
      return e.variable < world_.size() &&
             Compare(world_[e.variable], e.op, e.value);
    case ExprKind::kAnd:
      return count == e.children.size();
    case ExprKind::kOr:
      return count >= 1;
    case ExprKind::kAtLeast:
      return count >= e.n;
    case ExprKind::kNot:
      return count == 0;
  }
  return false;
}

void GoalState::UpdateSlot(SlotIndex s, uint8_t layer) {
  const bool value = Evaluate(s, layer);
  Slot& slot = slots_[s];
  if (slot.value[layer] == value) return;
  slot.value[layer] = value;
  const ExprIndex e = graph().ExprOf(s);
  const ExprIndex parent = graph().ExprParent(e);
  if (parent == kNone) {
    RootChanged(s, layer, value);
    return;
  }
  const SlotIndex ps = graph().SlotOf(parent, graph().ContextOf(s));
  if (value) {
    ++slots_[ps].count[layer];
  } else {
    --slots_[ps].count[layer];
  }
  queue_.push_back(Work{false, layer, ps});
}

void GoalState::RootChanged(SlotIndex s, uint8_t layer, bool value) {
  const ExprIndex e = graph().ExprOf(s);
  const NodeIndex n =
      graph().NodeOf(graph().expr(e).owner, graph().ContextOf(s));
  if (n == kNone) return;
  switch (graph().RoleOf(e)) {
    case ExprRole::kDependency:
    case ExprRole::kConstraint:
      if (layer != kBelieved) return;  // readiness uses what is believed
      if (value) {
        if (--unmet_[n] == 0) Reconsider(n, graph().SubtreeEnd(n));
      } else {
        if (unmet_[n]++ == 0) Withdraw(n, graph().SubtreeEnd(n));
      }
      ++version_;
      return;
    case ExprRole::kCondition:
      cond_[layer][n] = value;
      queue_.push_back(Work{true, layer, n});
      return;
    case ExprRole::kNone:
      return;
  }
}

bool GoalState::ComputeComplete(NodeIndex n, uint8_t layer) const {
  const Node& node = graph().node(n);
  if (node.floating) return false;  // floating goals run, never complete
  const Assertion a = asserted_[n];
  bool complete = a == Assertion::kConfirmed ||
                  (layer == kBelieved && a == Assertion::kPredicted) ||
                  cond_[layer][n];
  // Discovered targets join the mission: the root needs them all.
  if (n == 0 && incomplete_targets_[layer] > 0) complete = false;
  return complete;
}

void GoalState::UpdateCompletion(NodeIndex n, uint8_t layer) {
  const bool value = ComputeComplete(n, layer);
  if (complete_[layer][n] == value) return;
  complete_[layer][n] = value;
  PushAll(shape_->completion_watchers[n], layer);
  const Node& node = graph().node(n);
  if (node.instance != kNone && node.parent == 0 &&
      !duplicate_[node.instance]) {
    if (value) {
      --incomplete_targets_[layer];
    } else {
      ++incomplete_targets_[layer];
    }
    queue_.push_back(Work{true, layer, 0});
  }
  if (layer != kBelieved) return;
  ++version_;
  flips_.emplace_back(n, value);
  if (!node.leaf) {
    if (value) {
      Withdraw(n + 1, graph().SubtreeEnd(n));
    } else {
      Reconsider(n + 1, graph().SubtreeEnd(n));
    }
  }
  Refresh(n);
}

void GoalState::PushAll(const std::vector<SlotIndex>& slots, uint8_t layer) {
  for (SlotIndex s : slots) queue_.push_back(Work{false, layer, s});
}

void GoalState::Withdraw(NodeIndex first, NodeIndex end) {
  std::vector<NodeIndex> hit(available_.lower_bound(first),
                             available_.lower_bound(end));
  for (NodeIndex m : hit) Refresh(m);
}

void GoalState::Reconsider(NodeIndex first, NodeIndex end) {
  for (NodeIndex m = first; m < end; ++m) {
    if (graph().node(m).leaf) Refresh(m);
  }
}

bool GoalState::Enabled(NodeIndex n) const {
  for (NodeIndex a = n; a != kNone; a = graph().node(a).parent) {
    if (unmet_[a] > 0) return false;
  }
  return true;
}

bool GoalState::Needed(NodeIndex n) const {
  for (NodeIndex a = graph().node(n).parent; a != kNone;
       a = graph().node(a).parent) {
    if (complete_[kBelieved][a]) return false;
  }
  return true;
}

bool GoalState::Available(NodeIndex n) const {
  const Node& node = graph().node(n);
  return node.leaf && !complete_[kBelieved][n] &&
         (node.instance == kNone || !duplicate_[node.instance]) && Needed(n) &&
         Enabled(n);
}

void GoalState::Refresh(NodeIndex n) {
  const Node& node = graph().node(n);
  const uint8_t want = Available(n) ? (node.in_floating ? 2 : 1) : 0;
  if (want == in_set_[n]) return;
  const CandidateKey key{KeyOf(node), n};
  if (in_set_[n] == 1) candidates_.erase(key);
  if (in_set_[n] == 2) floating_.erase(key);
  if (want == 1) candidates_.insert(key);
  if (want == 2) floating_.insert(key);
  if (want == 0) {
    available_.erase(n);
  } else {
    available_.insert(n);
  }
  in_set_[n] = want;
  ++version_;
}

// A comparison's value at the old and at the new value of its variable is
// the same unless its constant lies between the two (inclusive), or one of
// them is NaN; and every watched slot holds the value of its comparison at
// the old value (each was evaluated when watched and at every change that
// could flip it since). So the comparisons outside [min, max] would be
// re-evaluated to what they hold, without effect: leaving them out of the
// queue changes nothing else, and the rest keep their relative order.
std::vector<SlotIndex> GoalState::VarDirty(uint32_t variable, double from,
                                           double to) {
  const std::vector<SlotIndex>& watchers = shape_->var_watchers[variable];
  if (std::isnan(from) || std::isnan(to)) return watchers;
  ThresholdIndex& index = var_index_[variable];
  if (index.indexed != watchers.size()) {
    index.entries.clear();
    for (uint32_t i = 0; i < watchers.size(); ++i) {
      const double c = graph().expr(graph().ExprOf(watchers[i])).value;
      if (!std::isnan(c)) index.entries.emplace_back(c, i);
    }
    std::sort(index.entries.begin(), index.entries.end());
    index.indexed = watchers.size();
  }
  const auto& entries = index.entries;
  const auto first =
      std::lower_bound(entries.begin(), entries.end(),
                       std::pair<double, uint32_t>{std::min(from, to), 0});
  const auto last = std::upper_bound(
      first, entries.end(),
      std::pair<double, uint32_t>{std::max(from, to), UINT32_MAX});
  std::vector<uint32_t> positions;
  positions.reserve(static_cast<size_t>(last - first));
  for (auto it = first; it != last; ++it) positions.push_back(it->second);
  std::sort(positions.begin(), positions.end());
  std::vector<SlotIndex> dirty;
  dirty.reserve(positions.size());
  for (uint32_t i : positions) dirty.push_back(watchers[i]);
  return dirty;
}

void GoalState::SetWorld(uint32_t variable, double value) {
  if (variable >= world_.size() || world_[variable] == value) return;
  if (std::isnan(value) && std::isnan(world_[variable])) return;
  const double before = world_[variable];
  world_[variable] = value;
  if (mode_ == EvaluationMode::kFull) {
    for (uint8_t layer = 0; layer < 2; ++layer) {
      PushAll(shape_->var_watchers[variable], layer);
    }
  } else {
    const std::vector<SlotIndex> dirty = VarDirty(variable, before, value);
    for (uint8_t layer = 0; layer < 2; ++layer) PushAll(dirty, layer);
  }
  Run();
}

// Only a condition on this type can change: Received(text, source) of any
// other type reads none of the pairs added.
void GoalState::PostMessage(std::string_view type, std::string_view source) {
  if (!messages_.emplace(std::string(type), std::string(source)).second) return;
  const std::vector<SlotIndex>* readers = &shape_->message_slots;
  if (mode_ == EvaluationMode::kDirty) {
    const auto it = shape_->message_by_type.find(type);
    if (it == shape_->message_by_type.end()) return;
    readers = &it->second;
  }
  for (uint8_t layer = 0; layer < 2; ++layer) PushAll(*readers, layer);
  Run();
}

void GoalState::SetOpDone(NodeIndex n) {
  if (op_done_[n]) return;
  op_done_[n] = true;
  for (uint8_t layer = 0; layer < 2; ++layer) {
    PushAll(shape_->this_watchers[n], layer);
  }
  Run();
}

void GoalState::ClearOpDone(NodeIndex n) {
  if (!op_done_[n]) return;
  op_done_[n] = false;
  for (uint8_t layer = 0; layer < 2; ++layer) {
    PushAll(shape_->this_watchers[n], layer);
  }
  Run();
}

bool GoalState::DependenciesHold(NodeIndex n) const {
  const Plan& plan = graph().plan();
  for (NodeIndex a = n; a != kNone; a = graph().node(a).parent) {
    const Node& node = graph().node(a);
    const uint32_t context = node.instance == kNone ? 0 : node.instance + 1;
    for (ExprIndex e : plan.goals[node.goal].dependencies) {
      if (!slots_[graph().SlotOf(e, context)].value[kBelieved]) return false;
    }
  }
  return true;
}

void GoalState::SetAssertion(NodeIndex n, Assertion a) {
  if (asserted_[n] == a) return;
  asserted_[n] = a;
  for (uint8_t layer = 0; layer < 2; ++layer) {
    queue_.push_back(Work{true, layer, n});
  }
  Run();
}

uint32_t GoalState::Instantiate(uint32_t vehicle, uint32_t k,
                                const Vec3& position) {
  const NodeIndex first = graph().size();
  const uint32_t index = MutableShape().graph.Instantiate(vehicle, k, position);
  duplicate_.push_back(false);
  InitNodes(first, graph().size());
  slots_.resize(graph().slot_count(), Slot{});
  for (uint32_t& count : incomplete_targets_) ++count;
  for (NodeIndex n = first; n < graph().size(); ++n) Refresh(n);
  Refresh(0);  // the root may have been a leaf
  for (uint8_t layer = 0; layer < 2; ++layer) {
    queue_.push_back(Work{true, layer, 0});
  }
  InitContext(index + 1, graph().template_exprs());
  return index;
}

void GoalState::SetDuplicate(uint32_t instance) {
  if (duplicate_[instance]) return;
  duplicate_[instance] = true;
  const NodeIndex first = graph().instances()[instance].first;
  for (uint8_t layer = 0; layer < 2; ++layer) {
    if (!complete_[layer][first]) --incomplete_targets_[layer];
    queue_.push_back(Work{true, layer, 0});
  }
  for (NodeIndex n = first; n < graph().SubtreeEnd(first); ++n) Refresh(n);
  ++version_;
  Run();
}

std::vector<std::pair<NodeIndex, bool>> GoalState::TakeFlips() {
  std::vector<std::pair<NodeIndex, bool>> out;
  out.swap(flips_);
  return out;
}

}  // namespace biimaps::executor
