// SPDX-License-Identifier: Apache-2.0
// Phase 2 of the plan builder: once every element is read, the template
// goals join the IR, names and references are resolved, ids allocated and
// checked, and default conditions made explicit. Findings are held in
// phase2_ and reported by Finish only when phase 1 was clean.
#include <fmt/format.h>

#include <algorithm>
#include <unordered_set>

#include "compiler/plan_builder_impl.h"
#include "compiler/spelling.h"

namespace biimaps {

// -------------------------------------------------------------- phase 2

std::optional<Plan> PlanBuilder::Impl::Finish(bool phase1_clean) {
  if (!phase1_clean || plan_.goals.empty()) return std::nullopt;
  AppendTemplateGoals();
  IndexPlan(plan_);
  CheckGoalNames();
  ResolveGoalRefs();
  CheckThisRefs();
  AllocateIds();
  CheckIdSpace();
  CheckVehicles();
  CheckUnusedDefinitions();
  for (Diagnostic& d : phase2_.Take()) sink_.Report(std::move(d));
  return std::move(plan_);
}

// The template's goals follow the static tree (plan.h), keeping their
// document order.
void PlanBuilder::Impl::AppendTemplateGoals() {
  const auto base = static_cast<uint32_t>(plan_.goals.size());
  plan_.static_goal_count = base;
  auto remap = [base](uint32_t ref) {
    return (ref & kTemplateBit) != 0 ? base + (ref & ~kTemplateBit) : ref;
  };
  if (plan_.targets) {
    plan_.targets->root = template_goals_.empty() ? kNone : base;
    plan_.targets->goal_count = static_cast<uint32_t>(template_goals_.size());
  }
  if (template_goals_.empty()) return;
  for (Goal& g : template_goals_) {
    if (g.parent != kNone) g.parent = remap(g.parent);
    for (GoalIndex& c : g.children) c = remap(c);
    plan_.goals.push_back(std::move(g));
  }
  template_goals_.clear();
  for (Expr& e : plan_.exprs) {
    if (e.owner != kNone) e.owner = remap(e.owner);
  }
}

void PlanBuilder::Impl::CheckGoalNames() {
  // In document order: the target template precedes the root goal.
  const auto n = static_cast<GoalIndex>(plan_.goals.size());
  const GoalIndex s = plan_.static_goal_count;
  // goal_by_name (IndexPlan) holds the first goal of each name in index
  // order: a goal it does not hold shares its name. Only such names are
  // looked at again, so a plan without duplicates builds no second table.
  std::unordered_set<std::string_view> shared;
  for (GoalIndex i = 0; i < n; ++i) {
    if (FindGoal(plan_, plan_.goals[i].name) != i) {
      shared.insert(plan_.goals[i].name);
    }
  }
  if (shared.empty()) return;
  std::unordered_map<std::string_view, GoalIndex> seen;
  for (GoalIndex k = 0; k < n; ++k) {
    const GoalIndex i = k < n - s ? s + k : k - (n - s);
    const Goal& g = plan_.goals[i];
    if (shared.count(g.name) == 0) continue;
    auto [it, fresh] = seen.emplace(g.name, i);
    if (fresh) continue;
    const GoalIndex first = it->second;
    Diagnostic d =
        MakeDiagnostic<Code::kDuplicateGoalName>(plan_.file, g.loc, g.name);
    d.notes.push_back(
        Note{"", plan_.goals[first].loc,
             fmt::format("previous goal named '{}' is here", g.name)});
    d.help = "give every goal its own name: references use names";
    phase2_.Report(std::move(d));
  }
}

namespace {

// Suggestions are only looked for among this many goals, so a plan full of
// typos stays linear.
constexpr size_t kMaxSuggestionScan = 20'000;

std::string SuggestGoal(const Plan& plan, std::string_view name) {
  if (plan.goals.size() > kMaxSuggestionScan) return {};
  ClosestName closest(name);
  for (const Goal& g : plan.goals) closest.Consider(g.name);
  return closest.best();
}

}  // namespace

void PlanBuilder::Impl::ResolveGoalRefs() {
  for (Expr& e : plan_.exprs) {
    if (e.kind != ExprKind::kCompleted) continue;
    if (e.is_this) {
      e.goal = e.owner;
      continue;
    }
    e.goal = FindGoal(plan_, e.ref);
    if (e.goal != kNone) continue;
    Diagnostic d = MakeDiagnostic<Code::kUnknownGoal>(plan_.file, e.loc, e.ref);
    if (std::string similar = SuggestGoal(plan_, e.ref); !similar.empty()) {
      d.help = fmt::format("did you mean '{}'?", similar);
    }
    phase2_.Report(std::move(d));
  }
}

// ref="this" means "my own operation finished": only a leaf's condition
// can say that.
void PlanBuilder::Impl::CheckThisRefs() {
  std::vector<ExprIndex> stack;
  auto check = [&](ExprIndex root, bool allowed, std::string_view where) {
    stack.assign(1, root);
    while (!stack.empty()) {
      const Expr& e = plan_.exprs[stack.back()];
      stack.pop_back();
      if (e.kind == ExprKind::kCompleted && e.is_this && !allowed) {
        Diagnostic d = MakeDiagnostic<Code::kMisplacedThis>(
            plan_.file, e.loc,
            fmt::format("ref=\"this\" in {}; only a leaf goal's condition can "
                        "refer to its own operation",
                        where));
        d.help = "name the goal the expression waits for instead";
        phase2_.Report(std::move(d));
      }
      stack.insert(stack.end(), e.children.begin(), e.children.end());
    }
  };
  for (const Goal& g : plan_.goals) {
    for (ExprIndex dep : g.dependencies) check(dep, false, "a dependency");
    if (g.condition != kNone) {
      check(g.condition, IsLeaf(g), "the condition of a goal with sub-goals");
    }
  }
}

// How many ids a plan may use: 2^id-bits, but never 2^32, since status
// frames (compiler/status_frame.h) count the id space in 32 bits. One
// rule for explicit ids and the whole id space, so that what the front
// end accepts, `sim` and `inspect --frames` accept too.
namespace {
uint64_t IdLimit(uint32_t id_bits) {
  return std::min<uint64_t>(uint64_t{1} << id_bits, UINT32_MAX);
}
}  // namespace

void PlanBuilder::Impl::AllocateIds() {
  const uint64_t id_limit = IdLimit(plan_.id_bits);
  std::unordered_map<uint32_t, GoalIndex> explicit_ids;
  for (GoalIndex i = 0; i < plan_.static_goal_count; ++i) {
    const Goal& g = plan_.goals[i];
    if (!g.explicit_id) continue;
    if (g.id >= id_limit) {
      Diagnostic d = MakeDiagnostic<Code::kBadGoalId>(
          plan_.file, g.id_loc,
          fmt::format("goal id {} does not fit in id-bits={} (ids go up to {})",
                      g.id, plan_.id_bits, id_limit - 1));
      d.help = "raise id-bits on <plan> or choose a smaller id";
      phase2_.Report(std::move(d));
      continue;
    }
    auto [it, inserted] = explicit_ids.emplace(g.id, i);
    if (!inserted) {
      Diagnostic d = MakeDiagnostic<Code::kBadGoalId>(
          plan_.file, g.id_loc, fmt::format("duplicate goal id {}", g.id));
      const Goal& first = plan_.goals[it->second];
      d.notes.push_back(Note{
          "", first.id_loc,
          fmt::format("id {} is also given to '{}' here", g.id, first.name)});
      phase2_.Report(std::move(d));
    }
  }
  for (GoalIndex i = plan_.static_goal_count; i < plan_.goals.size(); ++i) {
    if (plan_.goals[i].explicit_id) {
      phase2_.Report(MakeDiagnostic<Code::kBadGoalId>(
          plan_.file, plan_.goals[i].id_loc,
          "a target template goal cannot have an explicit id: its id comes "
          "from the target's id block"));
    }
  }
  std::unordered_set<uint32_t> taken;
  taken.reserve(explicit_ids.size());
  for (const auto& [id, goal] : explicit_ids) taken.insert(id);
  // S may be 2^32 - 1, one past the largest id a plan may use.
  static_end_ = AllocateGoalIds(plan_, taken, id_limit);
  plan_.goal_by_id.clear();
  plan_.goal_by_id.reserve(plan_.static_goal_count);
  for (GoalIndex i = 0; i < plan_.static_goal_count; ++i) {
    plan_.goal_by_id.emplace(plan_.goals[i].id, i);
  }
}

void PlanBuilder::Impl::CheckIdSpace() {
  const uint64_t id_limit = IdLimit(plan_.id_bits);
  const uint64_t needed = static_end_ + TargetIdCount(plan_);
  if (needed <= id_limit) return;
  std::string detail;
  if (plan_.targets && !plan_.fleet.empty()) {
    detail = fmt::format(
        "{} static ids + {} vehicles x {} targets x {} goals = {} ids",
        static_end_, plan_.fleet.size(), plan_.targets->max_per_vehicle,
        plan_.targets->goal_count, needed);
  } else {
    detail = fmt::format("{} static ids", needed);
  }
  Diagnostic d = MakeDiagnostic<Code::kIdSpaceExhausted>(
      plan_.file, plan_.loc,
      fmt::format("the plan needs {}, but id-bits={} allows {}", detail,
                  plan_.id_bits, id_limit));
  d.help = plan_.targets ? "raise id-bits or lower max-per-vehicle"
                         : "raise id-bits";
  phase2_.Report(std::move(d));
}

void PlanBuilder::Impl::CheckVehicles() {
  std::unordered_map<std::string, size_t> by_name;
  std::unordered_map<uint32_t, size_t> by_id;
  for (size_t i = 0; i < plan_.fleet.size(); ++i) {
    const Vehicle& v = plan_.fleet[i];
    if (auto [it, fresh] = by_name.emplace(v.name, i); !fresh) {
      Diagnostic d = MakeDiagnostic<Code::kDuplicateVehicle>(plan_.file, v.loc,
                                                             "name", v.name);
      d.notes.push_back(
          Note{"", plan_.fleet[it->second].loc,
               fmt::format("previous vehicle named '{}' is here", v.name)});
      phase2_.Report(std::move(d));
    }
    if (auto [it, fresh] = by_id.emplace(v.id, i); !fresh) {
      Diagnostic d = MakeDiagnostic<Code::kDuplicateVehicle>(
          plan_.file, v.loc, "id", fmt::format("{}", v.id));
      d.notes.push_back(Note{"", plan_.fleet[it->second].loc,
                             fmt::format("vehicle '{}' already has id {}",
                                         plan_.fleet[it->second].name, v.id)});
      phase2_.Report(std::move(d));
    }
  }
}

void PlanBuilder::Impl::CheckUnusedDefinitions() {
  for (size_t i = 0; i < plan_.definitions.size(); ++i) {
    if (definition_used_[i]) continue;
    const Definition& def = plan_.definitions[i];
    Diagnostic d =
        MakeDiagnostic<Code::kUnusedDefinition>(plan_.file, def.loc, def.name);
    d.help = "remove it, or refer to it with ref=\"" + def.name + "\"";
    phase2_.Report(std::move(d));
  }
}

}  // namespace biimaps
