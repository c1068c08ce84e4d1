// SPDX-License-Identifier: Apache-2.0
// Goal selection (docs/executor.md, "Selection"): among ready leaves, the
// highest effective priority first (Node::rank: priorities compared along
// the path from the root, compiler/effective_priority.h), then the lowest
// travel time from the vehicle's position, then the lowest id. Also the
// rules for keeping the current goal, including giving up a lower
// alternative of an or/atleast for a higher one.
#include <algorithm>

#include "executor/blackboard.h"

namespace biimaps::executor {

bool Blackboard::CurrentForOther(uint32_t v, NodeIndex n) const {
  for (uint32_t u = 0; u < views_.size(); ++u) {
    if (u != v && views_[u].current == n) return true;
  }
  return false;
}

// An execution-locked ancestor of n is held by another vehicle; with
// only_confirmed_lower, only by a lower-indexed one whose report says so
// (the rule that settles a conflict both vehicles entered unaware).
bool Blackboard::LockedForBy(uint32_t v, NodeIndex n,
                             bool only_confirmed_lower) const {
  const Plan& plan = graph().plan();
  for (NodeIndex a = graph().node(n).parent; a != kNone;
       a = graph().node(a).parent) {
    if (!plan.goals[graph().node(a).goal].execution_lock) continue;
    for (uint32_t u : lock_holders_[a]) {
      if (u == v) continue;
      if (!only_confirmed_lower) return true;
      if (u < v && !posts_[views_[u].post].retractable) return true;
    }
  }
  return false;
}

bool Blackboard::Eligible(uint32_t v, NodeIndex n, bool floating) const {
  if (!graph().CanDo(v, n)) return false;
  if (v != options_.self && !Knows(v, n)) return false;
  if (LockedForBy(v, n, false)) return false;
  if (floating) return true;  // per-vehicle handlers, exempt from commits
  if (CurrentForOther(v, n)) return false;
  const auto& commits = views_[v].commits;
  return std::all_of(commits.begin(), commits.end(), [&](const Commit& c) {
    return graph().Contains(c.node, n);
  });
}

std::optional<NodeIndex> Blackboard::Best(uint32_t v, const Vec3& from,
                                          const CandidateSet& set,
                                          bool floating) const {
  const double speed = graph().plan().fleet[v].speed;
  NodeIndex best = kNone;
  uint64_t level = 0;
  double best_cost = 0;
  for (const auto& [key, n] : set) {
    if (best != kNone && (key >> 32) != level) break;
    if (!Eligible(v, n, floating)) continue;
    const double cost =
        speed > 0 ? TravelTime(graph().PathOfNode(n, from), from, speed) : 0;
    if (best == kNone || cost < best_cost) {
      best = n;
      best_cost = cost;
      level = key >> 32;
    }
  }
  if (best == kNone) return std::nullopt;
  return best;
}

std::optional<NodeIndex> Blackboard::SelectGoal(uint32_t v,
                                                const Vec3& from) const {
  if (v >= views_.size() || v >= graph().plan().fleet.size()) {
    return std::nullopt;
  }
  if (v == options_.self) {
    if (auto f = Best(v, from, state_.floating_candidates(), true)) return f;
  }
  if (options_.selection == SelectionPolicy::kMissionCost) {
    return BestForMission(v, from);
  }
  return Best(v, from, state_.candidates(), false);
}

bool Blackboard::Selectable(uint32_t v, NodeIndex n) const {
  if (v >= views_.size() || v >= graph().plan().fleet.size() ||
      n >= graph().size() || !state_.Available(n)) {
    return false;
  }
  return Eligible(v, n, graph().node(n).in_floating);
}

std::vector<NodeIndex> Blackboard::Commitments(uint32_t v) const {
  std::vector<NodeIndex> out;
  if (v >= views_.size()) return out;
  for (const Commit& c : views_[v].commits) out.push_back(c.node);
  return out;
}

bool Blackboard::KeepIgnoringAlternatives(NodeIndex n) const {
  const uint32_t self = options_.self;
  if (!state_.Available(n) || !graph().CanDo(self, n)) return false;
  if (LockedForBy(self, n, true)) return false;
  if (graph().node(n).in_floating) return true;
  for (uint32_t u = 0; u < self && u < views_.size(); ++u) {
    if (views_[u].current == n && !posts_[views_[u].post].retractable) {
      return false;
    }
  }
  return true;
}

bool Blackboard::ShouldKeep(NodeIndex n) const {
  return KeepIgnoringAlternatives(n) && FindPreferred(n) == kNone;
}

std::optional<NodeIndex> Blackboard::PreferredAlternative(NodeIndex n) const {
  if (n >= graph().size() || !KeepIgnoringAlternatives(n)) return std::nullopt;
  const NodeIndex m = FindPreferred(n);
  if (m == kNone) return std::nullopt;
  return m;
}

// Walks n's ancestors (n included); for each that is an alternative X,
// the better alternatives Y of its groups are searched for an available
// leaf self may select, better ranked than n. Among the first such leaf
// of each Y (in node order) the best (rank, id) is returned, so the
// search stops early in large alternatives.
NodeIndex Blackboard::FindPreferred(NodeIndex n) const {
  const GoalGraph& g = graph();
  if (g.node(n).in_floating) return kNone;
  const uint64_t rev = revision();
  if (preferred_revision_ == rev && preferred_for_ == n) return preferred_;
  NodeIndex best = kNone;
  const auto better = [&](NodeIndex a, NodeIndex b) {
    const Node& x = g.node(a);
    const Node& y = g.node(b);
    return x.rank != y.rank ? x.rank < y.rank : x.id < y.id;
  };
  const auto& available = state_.available();
  for (NodeIndex x = n; x != kNone; x = g.node(x).parent) {
    for (const auto& entry : g.AlternativeGroups(x)) {
      for (NodeIndex y : g.AlternativeGroup(entry.second)) {
        if (g.node(y).rank >= g.node(x).rank) continue;
        const NodeIndex end = g.SubtreeEnd(y);
        for (auto it = available.lower_bound(y);
             it != available.end() && *it < end; ++it) {
          const NodeIndex m = *it;
          if (g.node(m).in_floating || g.node(m).rank >= g.node(n).rank ||
              !Selectable(options_.self, m)) {
            continue;
          }
          if (best == kNone || better(m, best)) best = m;
          break;
        }
      }
    }
  }
  preferred_revision_ = rev;
  preferred_for_ = n;
  preferred_ = best;
  return best;
}

}  // namespace biimaps::executor
