#include "compiler/plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <functional>

namespace biimaps {

std::string_view OpKindName(OpKind kind) {
  switch (kind) {
    case OpKind::kWaypoint:
      return "waypoint";
    case OpKind::kLawnmower:
      return "lawnmower";
    case OpKind::kLoiter:
      return "loiter";
    case OpKind::kInspect:
      return "inspect";
    case OpKind::kSidescan:
      return "sidescan";
    case OpKind::kCamera:
      return "camera";
    case OpKind::kVideo:
      return "video";
    case OpKind::kSurface:
      return "surface";
    case OpKind::kAbort:
      return "abort";
    case OpKind::kAction:
      return "action";
  }
  return "action";
}

bool IsPayload(OpKind kind) {
  return kind == OpKind::kSidescan || kind == OpKind::kCamera ||
         kind == OpKind::kVideo;
}

bool IsMotion(OpKind kind) {
  return kind == OpKind::kWaypoint || kind == OpKind::kLawnmower ||
         kind == OpKind::kLoiter || kind == OpKind::kInspect ||
         kind == OpKind::kSurface;
}

std::vector<std::string> RequiredCapabilities(const Operation& op) {
  switch (op.kind) {
    case OpKind::kSidescan:
      return {"sidescan"};
    case OpKind::kCamera:
    case OpKind::kVideo:
      return {"camera"};
    case OpKind::kInspect:
      return {"camera", "hover"};
    case OpKind::kAction:
      if (!op.capability.empty()) return {op.capability};
      return {};
    default:
      return {};
  }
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
