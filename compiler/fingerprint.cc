// SPDX-License-Identifier: Apache-2.0
#include "compiler/fingerprint.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <vector>

namespace biimaps {

namespace {

// Serialises the meaning of a plan into the hash, section by section, in
// the order docs/binary-format.md lists.
class FingerprintWriter {
 public:
  explicit FingerprintWriter(const Plan& plan) : plan_(plan) {}

  uint64_t Run() {
    h_.Str("biimaps-fingerprint-1");
    h_.U32(plan_.format);
    h_.U32(plan_.id_bits);
    World();
    Fleet();
    Targets();
    Goals();
    return h_.value();
  }

 private:
  void OptionalF64(const std::optional<double>& v) {
    h_.U8(v.has_value());
    if (v) h_.F64(*v);
  }

  void World() {
    h_.U8(plan_.has_world);
    h_.U32(static_cast<uint32_t>(plan_.variables.size()));
    for (const WorldVariable& v : plan_.variables) {
      h_.Str(v.name);
      h_.U8(static_cast<uint8_t>(v.type));
      OptionalF64(v.min);
      OptionalF64(v.max);
      OptionalF64(v.initial);
      h_.Str(v.source);
    }
  }

  void Fleet() {
    h_.U8(plan_.has_fleet);
    h_.U32(static_cast<uint32_t>(plan_.fleet.size()));
    for (const Vehicle& v : plan_.fleet) {
      h_.U32(v.id);
      h_.F64(v.speed);
      Vec(v.start);
      std::vector<std::string> caps = v.capabilities;
      std::sort(caps.begin(), caps.end());
      h_.U32(static_cast<uint32_t>(caps.size()));
      for (const std::string& c : caps) h_.Str(c);
    }
  }

  void Targets() {
    h_.U8(plan_.targets.has_value());
    if (!plan_.targets) return;
    h_.U32(plan_.targets->max_per_vehicle);
    h_.U32(static_cast<uint32_t>(plan_.targets->priority));
    h_.U32(plan_.targets->goal_count);
  }

  void Goals() {
    h_.U32(plan_.static_goal_count);
    h_.U32(static_cast<uint32_t>(plan_.goals.size()));
    for (GoalIndex i = 0; i < plan_.goals.size(); ++i) {
      const Goal& g = plan_.goals[i];
      h_.U32(g.id);
      h_.U32(static_cast<uint32_t>(g.priority));
      h_.U8(static_cast<uint8_t>(g.floating | (g.execution_lock << 1) |
                                 (g.completion_lock << 2)));
      h_.U32(g.parent);
      h_.U32(static_cast<uint32_t>(g.children.size()));
      h_.U32(static_cast<uint32_t>(g.dependencies.size()));
      for (ExprIndex e : g.dependencies) Tree(e);
      h_.U32(static_cast<uint32_t>(g.constraints.size()));
      for (ExprIndex e : g.constraints) Tree(e);
      Condition(i);
      h_.U8(g.operation.has_value());
      if (g.operation) Op(*g.operation);
    }
  }

  // A default condition hashes as the expression it means (written out,
  // it is the same plan): `completed this`, or the `and` of `completed`
  // for each goal it waits for.
  void Condition(GoalIndex i) {
    const Goal& g = plan_.goals[i];
    const bool has = g.condition != kNone || HasDefaultCondition(g);
    h_.U8(has);
    if (g.condition != kNone) return Tree(g.condition);
    if (!has) return;
    if (IsLeaf(g)) return Completed(true, i);
    uint32_t count = 0;
    ForEachDefaultConditionGoal(plan_, i, [&](GoalIndex) { ++count; });
    h_.U8(static_cast<uint8_t>(ExprKind::kAnd));
    h_.U32(count);
    ForEachDefaultConditionGoal(plan_, i,
                                [&](GoalIndex c) { Completed(false, c); });
  }

  void Completed(bool is_this, GoalIndex goal) {
    h_.U8(static_cast<uint8_t>(ExprKind::kCompleted));
    h_.U8(is_this);
    h_.U32(goal);
  }

  // Pre-order, iteratively. An index that breaks the plan.h invariant
  // (out of range, or not after its parent) hashes as a marker instead of
  // being followed, so a malformed IR cannot loop here.
  void Tree(ExprIndex root) {
    std::vector<std::pair<ExprIndex, ExprIndex>>& stack = stack_;
    stack.assign(1, {root, kNone});
    while (!stack.empty()) {
      auto [i, parent] = stack.back();
      stack.pop_back();
      if (i >= plan_.exprs.size() || (parent != kNone && i <= parent)) {
        h_.U8(0xFF);
        continue;
      }
      const Expr& e = plan_.exprs[i];
      Node(e);
      for (size_t k = e.children.size(); k > 0; --k) {
        stack.emplace_back(e.children[k - 1], i);
      }
    }
  }

  void Node(const Expr& e) {
    h_.U8(static_cast<uint8_t>(e.kind));
    switch (e.kind) {
      case ExprKind::kCompleted:
        h_.U8(e.is_this);
        h_.U32(e.goal);
        return;
      case ExprKind::kMessage:
        h_.Str(e.text);
        h_.Str(e.source);
        return;
      case ExprKind::kVar:
        h_.U32(e.variable);
        h_.U8(static_cast<uint8_t>(e.op));
        h_.F64(e.value);
        return;
      case ExprKind::kAtLeast:
        h_.U32(e.n);
        [[fallthrough]];
      default:
        h_.U32(static_cast<uint32_t>(e.children.size()));
        return;
    }
  }

  void Vec(const Vec3& v) {
    h_.F64(v.x);
    h_.F64(v.y);
    h_.F64(v.z);
  }
  // Optional: std::optional or Box (compiler/compact.h) of a Coordinate.
  template <class Optional>
  void Coord(const Optional& c) {
    h_.U8(!c ? 0 : c->target ? 2 : 1);
    if (c && !c->target) Vec(c->value);
  }
  template <class Optional>
  void Num(const Optional& n) {
    h_.U8(n.has_value());
    if (n) h_.F64(n->value);
  }

  void Op(const Operation& op) {
    const OperationExtra& x = op.extra();
    h_.U8(static_cast<uint8_t>(op.kind));
    Coord(op.position);
    Num(op.heading);
    Num(op.speed);
    Coord(op.position_tolerance);
    Num(x.heading_tolerance);
    h_.Str(x.enable);
    h_.U8(x.absolute ? 1 + *x.absolute : 0);
    h_.U8(x.local ? 1 + *x.local : 0);
    h_.U8(x.mode.has_value());
    h_.U32(x.mode.value_or(0));
    h_.U32(op.legs);
    h_.F64(op.leg_length);
    h_.F64(op.spacing);
    OptionalF64(op.duration);
    OptionalF64(op.radius);
    OptionalF64(x.range);
    h_.Str(x.action_type);
    h_.Str(x.capability);
    h_.U32(static_cast<uint32_t>(x.params.size()));
    for (const ActionParam& p : x.params) {
      h_.Str(p.name);
      h_.Str(p.value);
    }
  }

  const Plan& plan_;
  Fnv1a64 h_;
  // Tree's stack, kept between calls: one allocation, not one per tree.
  std::vector<std::pair<ExprIndex, ExprIndex>> stack_;
};

}  // namespace

uint64_t PlanFingerprint(const Plan& plan) {
  return FingerprintWriter(plan).Run();
}

std::string FingerprintHex(uint64_t fingerprint) {
  return fmt::format("0x{:016x}", fingerprint);
}

}  // namespace biimaps
