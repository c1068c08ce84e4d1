// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/stoplight_script.h"

#include <fmt/format.h>

#include <algorithm>
#include <unordered_map>

namespace biimaps::executor::sim {
namespace {

// The leaves a script may hold: static, not floating, in document order.
std::vector<NodeIndex> ScriptableLeaves(const GoalGraph& graph) {
  std::vector<NodeIndex> leaves;
  for (NodeIndex n = 0; n < graph.plan().static_goal_count; ++n) {
    if (graph.node(n).leaf && !graph.node(n).in_floating) leaves.push_back(n);
  }
  return leaves;
}

// The outermost goal at or above n with an execution or completion lock.
NodeIndex OutermostLock(const Plan& plan, NodeIndex n) {
  NodeIndex lock = kNone;
  for (GoalIndex g = n; g != kNone; g = plan.goals[g].parent) {
    if (plan.goals[g].execution_lock || plan.goals[g].completion_lock) lock = g;
  }
  return lock;
}

// Whether vehicle v can do every leaf of the target template (false
// without one).
bool CanInspect(const Plan& plan, uint32_t v) {
  GoalGraph graph(plan);
  if (!plan.targets || !graph.ValidBlock(0, 0)) return false;
  const Instance& inst = graph.instances()[graph.Instantiate(0, 0, {})];
  for (NodeIndex n = inst.first; n < graph.SubtreeEnd(inst.first); ++n) {
    if (graph.node(n).leaf && !graph.CanDo(v, n)) return false;
  }
  return true;
}

// The goals whose completion the dependencies of n or of its ancestors
// name (static goals only).
std::vector<GoalIndex> DependedOn(const Plan& plan, NodeIndex n) {
  std::vector<GoalIndex> out;
  std::vector<ExprIndex> stack;
  for (GoalIndex g = n; g != kNone; g = plan.goals[g].parent) {
    for (ExprIndex e : plan.goals[g].dependencies) stack.push_back(e);
  }
  while (!stack.empty()) {
    const Expr& e = plan.exprs[stack.back()];
    stack.pop_back();
    if (e.kind == ExprKind::kCompleted && !e.is_this && e.goal != kNone &&
        e.goal < plan.static_goal_count) {
      out.push_back(e.goal);
    }
    for (ExprIndex c : e.children) stack.push_back(c);
  }
  return out;
}

// A run of leaves that goes to one vehicle: a locked goal's (lock set),
// or a single leaf.
struct Unit {
  NodeIndex lock = kNone;
  std::vector<NodeIndex> leaves;
};

std::vector<Unit> Units(const Plan& plan, const std::vector<NodeIndex>& all) {
  std::vector<Unit> units;
  for (NodeIndex n : all) {
    const NodeIndex lock = OutermostLock(plan, n);
    if (lock != kNone && !units.empty() && units.back().lock == lock) {
      units.back().leaves.push_back(n);
    } else {
      units.push_back(Unit{lock, {n}});
    }
  }
  return units;
}

}  // namespace

std::vector<NodeIndex> StoplightScript::Goals(uint32_t v) const {
  std::vector<NodeIndex> goals;
  for (const StoplightStep& s : vehicles[v].steps) {
    if (!s.stoplight) goals.push_back(s.goal);
  }
  return goals;
}

namespace {

// The default roles (stoplight_script.h).
std::vector<ScriptRole> DefaultRoles(const Plan& plan, const GoalGraph& graph,
                                     uint32_t n,
                                     const std::vector<NodeIndex>& leaves) {
  std::vector<ScriptRole> roles(n, ScriptRole::kSurvey);
  std::vector<uint32_t> hybrids;
  uint32_t inspectors = 0;
  for (uint32_t v = 0; v < n; ++v) {
    if (!CanInspect(plan, v)) continue;
    const bool surveys = std::any_of(leaves.begin(), leaves.end(),
                                     [&](auto l) { return graph.CanDo(v, l); });
    if (surveys) {
      hybrids.push_back(v);
    } else {
      roles[v] = ScriptRole::kInspect;
      ++inspectors;
    }
  }
  if (n == 1 && !hybrids.empty()) {
    roles[0] = ScriptRole::kBoth;
    return roles;
  }
  // Slowest first; among equals the higher index inspects, the lower mows.
  std::stable_sort(hybrids.begin(), hybrids.end(), [&](uint32_t a, uint32_t b) {
    const double sa = plan.fleet[a].speed;
    const double sb = plan.fleet[b].speed;
    return sa != sb ? sa < sb : a > b;
  });
  for (uint32_t v : hybrids) {
    if (inspectors >= n / 2) break;
    roles[v] = ScriptRole::kInspect;
    ++inspectors;
  }
  return roles;
}

// Gives each unit of units[first, last) to one of `who` (the run's
// vehicles, by fleet index): vehicle i's share of the run's leaves is in
// proportion to its speed, and a unit goes to the share that holds its
// middle leaf.
void SplitRun(const Plan& plan, const std::vector<Unit>& units, size_t first,
              size_t last, const std::vector<uint32_t>& who,
              std::vector<uint32_t>& owner) {
  double leaves = 0;
  for (size_t u = first; u < last; ++u) {
    leaves += static_cast<double>(units[u].leaves.size());
  }
  double speeds = 0;
  for (uint32_t v : who) speeds += plan.fleet[v].speed;
  double start = 0;
  for (size_t u = first; u < last; ++u) {
    const auto size = static_cast<double>(units[u].leaves.size());
    const double middle = start + size / 2;
    start += size;
    double bound = 0;
    size_t i = 0;
    for (; i + 1 < who.size(); ++i) {
      bound += leaves * plan.fleet[who[i]].speed / speeds;
      if (middle < bound) break;
    }
    owner[u] = who[i];
  }
}

// Vehicles that can do every leaf of the unit: the surveyors, or when
// none can, anyone.
std::vector<uint32_t> UnitCrew(const GoalGraph& graph, const Unit& unit,
                               const std::vector<ScriptRole>& roles) {
  std::vector<uint32_t> surveyors, any;
  for (uint32_t v = 0; v < roles.size(); ++v) {
    const bool can =
        std::all_of(unit.leaves.begin(), unit.leaves.end(),
                    [&](NodeIndex n) { return graph.CanDo(v, n); });
    if (!can) continue;
    any.push_back(v);
    if (roles[v] == ScriptRole::kSurvey) surveyors.push_back(v);
  }
  return surveyors.empty() ? any : surveyors;
}

// Whether a goal of `unit` depends on a goal with a leaf another vehicle
// than v is scripted to do.
bool WaitsOnOthers(const Plan& plan, const GoalGraph& graph, const Unit& unit,
                   uint32_t v,
                   const std::unordered_map<NodeIndex, uint32_t>& by_leaf) {
  for (NodeIndex n : unit.leaves) {
    for (GoalIndex g : DependedOn(plan, n)) {
      for (NodeIndex m = g; m < graph.SubtreeEnd(g); ++m) {
        auto it = by_leaf.find(m);
        if (it != by_leaf.end() && it->second != v) return true;
      }
    }
  }
  return false;
}

}  // namespace

StoplightScript DefaultStoplightScript(const Plan& plan, uint32_t vehicles) {
  const uint32_t n =
      std::min<uint32_t>(vehicles, static_cast<uint32_t>(plan.fleet.size()));
  GoalGraph graph(plan);
  const std::vector<NodeIndex> leaves = ScriptableLeaves(graph);
  const std::vector<ScriptRole> roles = DefaultRoles(plan, graph, n, leaves);
  const std::vector<Unit> units = Units(plan, leaves);
  std::vector<uint32_t> owner(units.size(), kNone);
  size_t first = 0;
  std::vector<uint32_t> crew;
  for (size_t u = 0; u <= units.size(); ++u) {
    std::vector<uint32_t> next;
    if (u < units.size()) next = UnitCrew(graph, units[u], roles);
    if (u == units.size() || next != crew) {
      if (!crew.empty()) SplitRun(plan, units, first, u, crew, owner);
      first = u;
      crew = std::move(next);
    }
  }
  std::unordered_map<NodeIndex, uint32_t> by_leaf;
  for (size_t u = 0; u < units.size(); ++u) {
    if (owner[u] == kNone) continue;  // nobody can: it will be missed
    for (NodeIndex l : units[u].leaves) by_leaf[l] = owner[u];
  }
  StoplightScript script;
  script.vehicles.resize(n);
  for (uint32_t v = 0; v < n; ++v) script.vehicles[v].role = roles[v];
  for (size_t u = 0; u < units.size(); ++u) {
    if (owner[u] == kNone) continue;
    std::vector<StoplightStep>& steps = script.vehicles[owner[u]].steps;
    const bool light = units[u].lock != kNone ||
                       WaitsOnOthers(plan, graph, units[u], owner[u], by_leaf);
    if (light && (steps.empty() || !steps.back().stoplight)) {
      steps.push_back(StoplightStep{true, kNone});
    }
    for (NodeIndex l : units[u].leaves) steps.push_back({false, l});
  }
  return script;
}

}  // namespace biimaps::executor::sim
