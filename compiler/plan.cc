#include "compiler/plan.h"

#include <fmt/format.h>

#include <algorithm>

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

void IndexPlan(Plan& plan) {
  plan.goal_by_name.clear();
  plan.goal_by_id.clear();
  plan.goal_by_name.reserve(plan.goals.size());
  for (GoalIndex i = 0; i < plan.goals.size(); ++i) {
    const Goal& goal = plan.goals[i];
    plan.goal_by_name.emplace(goal.name, i);  // first one wins on duplicates
    if (i < plan.static_goal_count) plan.goal_by_id.emplace(goal.id, i);
  }
}

GoalIndex FindGoal(const Plan& plan, std::string_view name) {
  auto it = plan.goal_by_name.find(std::string(name));
  return it == plan.goal_by_name.end() ? kNone : it->second;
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
