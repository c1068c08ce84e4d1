// Goal selection (DESIGN §3): among ready leaves, highest priority first,
// then lowest travel time from the vehicle's position, then lowest id.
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

bool Blackboard::ShouldKeep(NodeIndex n) const {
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

}  // namespace biimaps::executor
