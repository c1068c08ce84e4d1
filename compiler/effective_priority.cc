// SPDX-License-Identifier: Apache-2.0
#include "compiler/effective_priority.h"

#include <algorithm>
#include <unordered_map>

namespace biimaps {
namespace {

// Trie children keyed by (parent trie node, priority).
uint64_t ChildKey(uint32_t t, int priority) {
  return (uint64_t{t} << 32) | static_cast<uint32_t>(priority);
}

}  // namespace

void EffectivePriority::Jumps::Add(uint32_t parent_node) {
  const auto v = static_cast<uint32_t>(parent.size());
  if (parent_node == kNone) {
    parent.push_back(v);
    depth.push_back(0);
    jump.push_back(v);
    return;
  }
  const uint32_t p = parent_node;
  const uint32_t jp = jump[p];
  parent.push_back(p);
  depth.push_back(depth[p] + 1);
  // Myers' skew-binary rule: two equal jumps in a row merge into one.
  jump.push_back(depth[p] - depth[jp] == depth[jp] - depth[jump[jp]] ? jump[jp]
                                                                     : p);
}

uint32_t EffectivePriority::Jumps::AtDepth(uint32_t v, uint32_t d) const {
  while (depth[v] > d) v = depth[jump[v]] < d ? parent[v] : jump[v];
  return v;
}

uint32_t EffectivePriority::Jumps::Lca(uint32_t a, uint32_t b) const {
  if (depth[a] < depth[b]) std::swap(a, b);
  a = AtDepth(a, depth[b]);
  // At equal depths the jumps have equal lengths.
  while (a != b) {
    if (jump[a] != jump[b]) {
      a = jump[a];
      b = jump[b];
    } else {
      a = parent[a];
      b = parent[b];
    }
  }
  return a;
}

EffectivePriority::EffectivePriority(const Plan& plan) : plan_(&plan) {
  if (plan.goals.empty()) return;
  BuildTrie(plan);
  Slide();
  Number();
  if (plan.targets && plan.targets->root < plan.goals.size()) {
    template_rank_ = Rank(plan.targets->root);
  }
}

int EffectivePriority::PriorityOf(GoalIndex g) const {
  const Plan& plan = *plan_;
  if (plan.goals[g].in_template && plan.targets) return plan.targets->priority;
  return plan.goals[g].priority;
}

uint32_t EffectivePriority::Child(uint32_t t, int priority) {
  const auto made = static_cast<uint32_t>(trie_priority_.size());
  trie_.Add(t);
  trie_priority_.push_back(priority);
  same_child_.push_back(kNone);
  if (priority == trie_priority_[t]) same_child_[t] = made;
  return made;
}

// One trie node per distinct priority prefix: a goal's node is its
// parent's node's child with the goal's priority (siblings of equal
// priority share it). Goals come parents first (plan.h), so one pass.
// The template root hangs under the root; every template goal takes the
// template's priority, so all of them share the template root's prefix
// (their sequences are that prefix padded with the same priority).
void EffectivePriority::BuildTrie(const Plan& plan) {
  const auto count = static_cast<uint32_t>(plan.goals.size());
  at_.assign(count, 0);
  std::unordered_map<uint64_t, uint32_t> children;
  children.reserve(count);
  trie_.Add(kNone);
  trie_priority_.push_back(plan.goals[0].priority);
  same_child_.push_back(kNone);
  auto child_of = [&](uint32_t t, int priority) {
    auto [it, fresh] = children.try_emplace(ChildKey(t, priority), 0);
    if (fresh) it->second = Child(t, priority);
    return it->second;
  };
  const GoalIndex template_root =
      plan.targets ? plan.targets->root : GoalIndex{kNone};
  uint32_t template_node = kNone;
  goals_.Add(kNone);
  for (GoalIndex g = 1; g < count; ++g) {
    const Goal& goal = plan.goals[g];
    const bool in_template = goal.in_template && plan.targets;
    GoalIndex up = goal.parent;
    if (g == template_root || up == kNone || up >= g) up = 0;
    goals_.Add(up);
    if (!in_template) {
      at_[g] = child_of(at_[up], goal.priority);
      continue;
    }
    if (template_node == kNone) {
      template_node = child_of(0, plan.targets->priority);
    }
    at_[g] = template_node;
  }
}

// A goal whose node has a child of the goal's own priority continues down
// that chain (its padded sequence is the child's): it rests at the end of
// the chain. Children come after parents, so one backward pass.
void EffectivePriority::Slide() {
  const auto nodes = static_cast<uint32_t>(trie_priority_.size());
  slide_.resize(nodes);
  for (uint32_t t = nodes; t-- > 0;) {
    slide_[t] = same_child_[t] == kNone ? t : slide_[same_child_[t]];
  }
}

// Ranks in preference order: at a trie node of priority p, first the
// subtrees of children with priority above p (highest first), then the
// goals resting at the node, then the children below p. Iterative.
void EffectivePriority::Number() {
  const auto nodes = static_cast<uint32_t>(trie_priority_.size());
  // Children of every node, highest priority first, in one array: sorted
  // by (parent, priority descending); node t's are [first[t], first[t+1]).
  std::vector<uint32_t> kids(nodes > 0 ? nodes - 1 : 0);
  for (uint32_t c = 1; c < nodes; ++c) kids[c - 1] = c;
  std::sort(kids.begin(), kids.end(), [&](uint32_t x, uint32_t y) {
    if (trie_.parent[x] != trie_.parent[y]) {
      return trie_.parent[x] < trie_.parent[y];
    }
    return trie_priority_[x] > trie_priority_[y];
  });
  std::vector<uint32_t> first(nodes + 1, 0);
  for (uint32_t c : kids) ++first[trie_.parent[c] + 1];
  for (uint32_t t = 0; t < nodes; ++t) first[t + 1] += first[t];
  trie_rank_.assign(nodes, kNone);
  auto rest = [&](uint32_t t) {
    if (trie_rank_[t] == kNone && slide_[t] == t) trie_rank_[t] = rank_count_++;
  };
  struct Frame {
    uint32_t node;
    uint32_t next;  // index into kids
  };
  std::vector<Frame> stack{{0, first[0]}};
  while (!stack.empty()) {
    Frame& f = stack.back();
    if (f.next == first[f.node + 1]) {
      rest(f.node);
      stack.pop_back();
      continue;
    }
    const uint32_t c = kids[f.next++];
    if (trie_priority_[c] < trie_priority_[f.node]) rest(f.node);
    stack.push_back(Frame{c, first[c]});
  }
}

// The sequences agree down to the trie LCA of the resting nodes; the next
// position decides. There a goal deeper than the position shows its
// ancestor at that depth; a shallower one its own (padded) priority.
EffectivePriority::Decision EffectivePriority::Decide(GoalIndex a,
                                                      GoalIndex b) const {
  const uint32_t ta = slide_[at_[a]];
  const uint32_t tb = slide_[at_[b]];
  if (ta == tb) return {};
  const uint32_t position = trie_.depth[trie_.Lca(ta, tb)] + 1;
  auto at = [&](GoalIndex g) {
    return goals_.AtDepth(g, std::min(position, goals_.depth[g]));
  };
  Decision d;
  d.a = at(a);
  d.b = at(b);
  d.priority_a = PriorityOf(d.a);
  d.priority_b = PriorityOf(d.b);
  return d;
}

}  // namespace biimaps
