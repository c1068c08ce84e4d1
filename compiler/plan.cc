// SPDX-License-Identifier: Apache-2.0
#include "compiler/plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <iterator>

#include "compiler/binary_format.h"

namespace biimaps {

namespace {

enum class OpClass : uint8_t { kMotion, kPayload, kOther };

struct OpKindRow {
  std::string_view element;
  OpClass op_class;
  bool has_capability_field;
};

#define BIIMAPS_UNPAREN(...) __VA_ARGS__
// Indexed by OpKind (plan.h checks that rows are in number order).
constexpr OpKindRow kOpKindRows[] = {
#define BIIMAPS_OPERATION(kind, element, number, op_class, caps, fields) \
  {element, OpClass::op_class,                                           \
   (bpl::kOpFieldsByKind[number] & bpl::Bit(bpl::OpField::kCapability)) != 0},
#include "compiler/operations.def"
#undef BIIMAPS_OPERATION
};
static_assert(std::size(kOpKindRows) == kOpKindCount);
static_assert(bpl::kOpFieldsByKind.size() == kOpKindCount);

// Kinds out of range are never built (the binary reader refuses them);
// they read as the last row, as the old hand-written switch did.
const OpKindRow& RowOf(OpKind kind) {
  const auto i = static_cast<size_t>(kind);
  return kOpKindRows[i < kOpKindCount ? i : kOpKindCount - 1];
}

std::vector<std::string> KindCapabilities(OpKind kind) {
  switch (kind) {
#define BIIMAPS_OPERATION(kind, element, number, op_class, caps, fields) \
  case OpKind::kind:                                                     \
    return std::vector<std::string>{BIIMAPS_UNPAREN caps};
#include "compiler/operations.def"
#undef BIIMAPS_OPERATION
  }
  return {};
}

}  // namespace

std::string_view OpKindName(OpKind kind) { return RowOf(kind).element; }

std::optional<OpKind> OpKindFromName(std::string_view element) {
  for (OpKind kind : kOpKinds) {
    if (RowOf(kind).element == element) return kind;
  }
  return std::nullopt;
}

bool IsPayload(OpKind kind) {
  return RowOf(kind).op_class == OpClass::kPayload;
}

bool IsMotion(OpKind kind) { return RowOf(kind).op_class == OpClass::kMotion; }

const OperationExtra& Operation::extra() const {
  // Shared by every operation without a side record; never written.
  static const OperationExtra kNoExtra;
  return extra_ ? *extra_ : kNoExtra;
}

OperationExtra& Operation::mutable_extra() {
  if (!extra_) extra_.emplace();
  return *extra_;
}

std::vector<std::string> RequiredCapabilities(const Operation& op) {
  std::vector<std::string> caps = KindCapabilities(op.kind);
  const HeapString& capability = op.extra().capability;
  if (RowOf(op.kind).has_capability_field && !capability.empty()) {
    caps.push_back(capability.str());
  }
  return caps;
}

namespace {

uint32_t NameHash(std::string_view name) {
  const size_t h = std::hash<std::string_view>{}(name);
  return static_cast<uint32_t>(h ^ (h >> 32));
}

}  // namespace

void GoalNameIndex::Build(const std::vector<Goal>& goals) {
  size_t size = 16;
  while (size < goals.size() * 2) size *= 2;
  slots_.assign(size, Slot{});
  const size_t mask = size - 1;
  for (GoalIndex i = 0; i < goals.size(); ++i) {
    const uint32_t hash = NameHash(goals[i].name);
    for (size_t at = hash & mask;; at = (at + 1) & mask) {
      Slot& slot = slots_[at];
      if (slot.goal == kNone) {
        slot = Slot{hash, i};
        break;
      }
      // The first goal of a name wins; later ones share it.
      if (slot.hash == hash && goals[slot.goal].name == goals[i].name) break;
    }
  }
}

GoalIndex GoalNameIndex::Find(const std::vector<Goal>& goals,
                              std::string_view name) const {
  if (slots_.empty()) return kNone;
  const uint32_t hash = NameHash(name);
  const size_t mask = slots_.size() - 1;
  for (size_t at = hash & mask;; at = (at + 1) & mask) {
    const Slot& slot = slots_[at];
    if (slot.goal == kNone) return kNone;
    if (slot.hash == hash && slot.goal < goals.size() &&
        goals[slot.goal].name == name) {
      return slot.goal;
    }
  }
}

void IndexPlan(Plan& plan) {
  plan.goal_by_name.Build(plan.goals);
  plan.goal_by_id.clear();
  plan.goal_by_id.reserve(plan.static_goal_count);
  for (GoalIndex i = 0; i < plan.static_goal_count && i < plan.goals.size();
       ++i) {
    plan.goal_by_id.emplace(plan.goals[i].id, i);
  }
}

GoalIndex FindGoal(const Plan& plan, std::string_view name) {
  return plan.goal_by_name.Find(plan.goals, name);
}

uint32_t FindDefinition(const Plan& plan, std::string_view name) {
  for (uint32_t i = 0; i < plan.definitions.size(); ++i) {
    if (plan.definitions[i].name == name) return i;
  }
  return kNone;
}

uint32_t FindVariable(const Plan& plan, std::string_view name) {
  for (uint32_t i = 0; i < plan.variables.size(); ++i) {
    if (plan.variables[i].name == name) return i;
  }
  return kNone;
}

bool IsAncestor(const Plan& plan, GoalIndex ancestor, GoalIndex goal) {
  for (GoalIndex g = plan.goals[goal].parent; g != kNone;
       g = plan.goals[g].parent) {
    if (g == ancestor) return true;
  }
  return false;
}

uint64_t AllocateGoalIds(Plan& plan,
                         const std::unordered_set<uint32_t>& explicit_ids,
                         uint64_t counted_below) {
  uint64_t next = 0;
  uint64_t end = 0;
  for (GoalIndex i = 0; i < plan.static_goal_count; ++i) {
    Goal& g = plan.goals[i];
    if (!g.explicit_id) {
      while (explicit_ids.count(static_cast<uint32_t>(next)) != 0) ++next;
      g.id = static_cast<uint32_t>(std::min<uint64_t>(next, UINT32_MAX));
      ++next;
    }
    if (!g.explicit_id || g.id < counted_below) {
      end = std::max<uint64_t>(end, uint64_t{g.id} + 1);
    }
  }
  for (GoalIndex i = plan.static_goal_count; i < plan.goals.size(); ++i) {
    plan.goals[i].id = i - plan.static_goal_count;
  }
  plan.static_id_end =
      static_cast<uint32_t>(std::min<uint64_t>(end, UINT32_MAX));
  return end;
}

uint64_t TargetIdCount(const Plan& plan) {
  if (!plan.targets) return 0;
  return static_cast<uint64_t>(plan.fleet.size()) *
         plan.targets->max_per_vehicle * plan.targets->goal_count;
}

uint64_t TargetBlockStart(const Plan& plan, uint32_t vehicle_index,
                          uint32_t k) {
  const TargetTemplate& t = *plan.targets;
  return plan.static_id_end +
         (static_cast<uint64_t>(vehicle_index) * t.max_per_vehicle + k) *
             t.goal_count;
}

std::string TargetGoalName(std::string_view template_name, const Vec3& at) {
  return fmt::format("{} [{},{},{}]", template_name, at.x, at.y, at.z);
}

}  // namespace biimaps
