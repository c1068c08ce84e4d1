// SPDX-License-Identifier: Apache-2.0
// Effective priority (docs/design.md, "Priorities"): the order in which
// selection prefers goals, taking the priorities of their ancestors into
// account, computed once per plan as an integer rank per goal.
//
// A goal's priority sequence is the priorities along the path from the root
// to it (root first), followed by its own priority repeated for ever (a
// goal counts as a chain of goals at its own priority). Sequences compare
// lexicographically, higher priority first: two goals are decided where
// their paths diverge, by the priorities of the diverging ancestors; if
// those are equal, the next level decides, and so on. Padding with the
// goal's own priority makes this a strict weak ordering (comparing only at
// the divergence and calling everything else a tie is not transitive: a(5)
// ties B(5) {b1(9), b2(1)} at the divergence, yet b1 beats b2).
//
// Target-template goals sit under the root, and every one of them takes the
// template's priority (<targets priority>), so they all share one rank.
// With uniform priorities every goal has the same rank.
//
// Cost: O(n log n) time and O(n) memory for n goals, no recursion (a trie
// of priority prefixes, one level per goal depth, numbered by an iterative
// depth-first walk); Decide is O(log n) (skew-binary jump pointers).
#ifndef BIIMAPS_COMPILER_EFFECTIVE_PRIORITY_H_
#define BIIMAPS_COMPILER_EFFECTIVE_PRIORITY_H_

#include <cstdint>
#include <vector>

#include "compiler/plan.h"

namespace biimaps {

class EffectivePriority {
 public:
  // REQUIRES: plan satisfies compiler/plan.h's ordering invariants.
  explicit EffectivePriority(const Plan& plan);

  // The rank of goal g (any index in plan.goals): lower is preferred; equal
  // ranks are equal effective priorities. Ranks are below rank_count().
  [[nodiscard]] uint32_t Rank(GoalIndex g) const {
    return trie_rank_[slide_[at_[g]]];
  }
  // The rank every target-template goal (every target instance) takes;
  // kNone when the plan has no template.
  [[nodiscard]] uint32_t template_rank() const { return template_rank_; }
  [[nodiscard]] uint32_t rank_count() const { return rank_count_; }
  // The priority goal g counts with: its own, or the template's for a
  // template goal.
  [[nodiscard]] int PriorityOf(GoalIndex g) const;

  // Why a and b rank as they do: the goals at the first position where
  // their priority sequences differ (an ancestor, or the goal itself when
  // its sequence is padded there) and their priorities. a and b are kNone
  // when the ranks are equal.
  struct Decision {
    GoalIndex a = kNone;
    GoalIndex b = kNone;
    int priority_a = 0;
    int priority_b = 0;
  };
  [[nodiscard]] Decision Decide(GoalIndex a, GoalIndex b) const;

 private:
  // A rooted tree with skew-binary jump pointers: ancestor-at-depth and
  // lowest common ancestor in O(log n), O(1) memory per node.
  struct Jumps {
    std::vector<uint32_t> parent;
    std::vector<uint32_t> depth;
    std::vector<uint32_t> jump;
    void Add(uint32_t parent_node);  // the next node; kNone: a root
    [[nodiscard]] uint32_t AtDepth(uint32_t v, uint32_t d) const;
    [[nodiscard]] uint32_t Lca(uint32_t a, uint32_t b) const;
  };

  void BuildTrie(const Plan& plan);
  void Slide();
  void Number();
  uint32_t Child(uint32_t t, int priority);

  const Plan* plan_;
  std::vector<uint32_t> at_;  // by goal: the trie node of its own prefix
  Jumps goals_;               // the goal tree (template root under goal 0)
  Jumps trie_;                // trie of priority prefixes
  std::vector<int> trie_priority_;
  std::vector<uint32_t> same_child_;  // child with the node's priority
  std::vector<uint32_t> slide_;       // where a goal at the node rests
  std::vector<uint32_t> trie_rank_;   // by resting node
  uint32_t template_rank_ = kNone;
  uint32_t rank_count_ = 0;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_EFFECTIVE_PRIORITY_H_
