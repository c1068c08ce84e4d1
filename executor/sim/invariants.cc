// SPDX-License-Identifier: Apache-2.0
#include "executor/sim/invariants.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace biimaps::executor::sim {

InvariantChecker::InvariantChecker(const Plan& plan, const FrameLayout& layout,
                                   double broadcast_period_s, double step_s,
                                   double restore_s)
    : plan_(plan),
      per_frame_(std::max<uint32_t>(1, layout.min_items_per_frame())),
      period_s_(broadcast_period_s),
      step_s_(step_s),
      restore_s_(restore_s),
      max_instances_(plan.targets ? uint64_t{layout.vehicle_count()} *
                                        plan.targets->max_per_vehicle
                                  : 0) {}

double InvariantChecker::ConvergenceBound(size_t items) const {
  const size_t frames = (items + per_frame_ - 1) / per_frame_;  // rounded up
  return (static_cast<double>(frames) + 1) * period_s_ + 2 * step_s_;
}

std::string InvariantChecker::Goal(const Blackboard& board, NodeIndex n) const {
  const Node& node = board.graph().node(n);
  return fmt::format("goal '{}' (id {})", node.name, node.id);
}

// Invariant 1: what self runs is, by its own beliefs, ready to run.
std::optional<std::string> InvariantChecker::CheckRunning(
    const Blackboard& board) const {
  const uint32_t self = board.options().self;
  const std::optional<NodeIndex> current = board.CurrentOf(self);
  if (!current) return std::nullopt;
  const GoalState& state = board.state();
  const char* why = !state.DependenciesHold(*current)
                        ? "whose dependencies do not hold"
                    : !state.Enabled(*current) ? "whose constraints do not hold"
                    : state.Complete(*current) ? "which it believes complete"
                                               : nullptr;
  if (why == nullptr) return std::nullopt;
  return fmt::format("runs {}, {} in its own beliefs", Goal(board, *current),
                     why);
}

// Invariant 2: execution and completion locks, as self's board has them.
std::optional<std::string> InvariantChecker::CheckLocks(
    const Blackboard& board, std::span<const Blackboard* const> boards) const {
  const uint32_t self = board.options().self;
  const std::optional<NodeIndex> current = board.CurrentOf(self);
  if (!current) return std::nullopt;
  const GoalGraph& g = board.graph();
  for (NodeIndex a = g.node(*current).parent; a != kNone;
       a = g.node(a).parent) {
    if (!plan_.goals[g.node(a).goal].execution_lock) continue;
    for (uint32_t u = 0; u < self && u < boards.size(); ++u) {
      const std::optional<NodeIndex> other = board.CurrentOf(u);
      if (other && !board.CurrentPredicted(u) && g.Contains(a, *other)) {
        return fmt::format(
            "runs {} inside execution-locked '{}' while it has a report of "
            "vehicle {} running {} there",
            Goal(board, *current), g.node(a).name, u, Goal(board, *other));
      }
    }
  }
  if (g.node(*current).in_floating) return std::nullopt;
  for (NodeIndex c : board.Commitments(self)) {
    if (!g.Contains(c, *current)) {
      return fmt::format(
          "runs {} outside completion-locked '{}', to which it is committed",
          Goal(board, *current), g.node(c).name);
    }
  }
  return std::nullopt;
}

// Invariants 3 and 4: ids unique, target instances capped.
std::optional<std::string> InvariantChecker::CheckIds(const Blackboard& board) {
  const uint32_t self = board.options().self;
  if (seen_ids_.size() <= self) {
    seen_ids_.resize(self + 1);
    checked_nodes_.resize(self + 1, 0);
  }
  const GoalGraph& g = board.graph();
  for (auto n = static_cast<NodeIndex>(checked_nodes_[self]); n < g.size();
       ++n) {
    if (!seen_ids_[self].insert(g.node(n).id).second) {
      return fmt::format("allocated goal id {} twice ('{}')", g.node(n).id,
                         g.node(n).name);
    }
  }
  checked_nodes_[self] = g.size();
  if (g.instances().size() > max_instances_) {
    return fmt::format(
        "holds {} target instances, more than vehicles x max-per-vehicle = {}",
        g.instances().size(), max_instances_);
  }
  return std::nullopt;
}

// Invariant 5: after the restore, what a sender has reported for longer
// than the bound is confirmed on every other board.
std::optional<std::string> InvariantChecker::CheckConvergence(
    std::span<const Blackboard* const> boards, double t) {
  if (restore_s_ < 0 || t < restore_s_) return std::nullopt;
  largest_report_.resize(boards.size(), 0);
  for (uint32_t u = 0; u < boards.size(); ++u) {
    const StatusReport status = boards[u]->OwnStatus();
    std::set<std::tuple<uint32_t, int, uint32_t>> now;
    for (uint32_t id : status.completed_ids) now.insert({u, 0, id});
    for (const ReportedTarget& target : status.targets)
      now.insert({u, 1, target.k});
    largest_report_[u] = std::max(largest_report_[u], now.size());
    for (auto it = reported_since_.lower_bound({u, 0, 0});
         it != reported_since_.end() && std::get<0>(it->first) == u;) {
      it = now.count(it->first) ? std::next(it) : reported_since_.erase(it);
    }
    for (const auto& key : now) reported_since_.emplace(key, t);
  }
  for (const auto& [key, since] : reported_since_) {
    const auto [u, kind, value] = key;
    if (t - since <= ConvergenceBound(largest_report_[u])) continue;
    for (uint32_t b = 0; b < boards.size(); ++b) {
      if (b == u) continue;
      const GoalGraph& g = boards[b]->graph();
      const bool known =
          kind == 1 ? g.FindInstance(u, value).has_value()
                    : g.FindId(value) && boards[b]->state().Complete(
                                             *g.FindId(value), kConfirmed);
      if (known) continue;
      return fmt::format(
          "vehicle {} has not learned, {:.0f} s after comms returned to 100 %, "
          "that vehicle {} {} {} (reported for {:.0f} s; bound {:.0f} s)",
          b, t - restore_s_, u, kind == 1 ? "found its target" : "completed",
          kind == 1 ? fmt::format("k={}", value)
                    : fmt::format("goal id {}", value),
          t - since, ConvergenceBound(largest_report_[u]));
    }
  }
  return std::nullopt;
}

std::optional<std::string> InvariantChecker::Check(
    std::span<const Blackboard* const> boards, uint64_t step, double t) {
  for (const Blackboard* board : boards) {
    std::optional<std::string> problem = CheckRunning(*board);
    if (!problem) problem = CheckLocks(*board, boards);
    if (!problem) problem = CheckIds(*board);
    if (problem) {
      const uint32_t v = board->options().self;
      return fmt::format(
          "invariant violated at step {} (t={} s): vehicle {} "
          "'{}' {}",
          step, t, v, plan_.fleet[v].name, *problem);
    }
  }
  if (std::optional<std::string> problem = CheckConvergence(boards, t)) {
    return fmt::format("invariant violated at step {} (t={} s): {}", step, t,
                       *problem);
  }
  return std::nullopt;
}

}  // namespace biimaps::executor::sim
