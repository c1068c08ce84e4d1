// SPDX-License-Identifier: Apache-2.0
// Effective priority (compiler/effective_priority.h): ranks agree with the
// definition (priority sequences from the root, padded with the goal's own
// priority, compared lexicographically) on hand-made and random trees, and
// deep or comb-shaped plans are ranked in near-linear time without
// recursion.
#include "compiler/effective_priority.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace biimaps {
namespace {

// Plans built in memory: only the tree shape and priorities matter here.
class TreeMaker {
 public:
  GoalIndex Add(int priority, GoalIndex parent = kNone) {
    const auto g = static_cast<GoalIndex>(plan_.goals.size());
    Goal goal;
    goal.name = "g" + std::to_string(g);
    goal.priority = priority;
    goal.parent = parent;
    if (parent != kNone) {
      goal.depth = plan_.goals[parent].depth + 1;
      plan_.goals[parent].children.push_back(g);
    }
    plan_.goals.push_back(std::move(goal));
    plan_.static_goal_count = static_cast<uint32_t>(plan_.goals.size());
    return g;
  }
  // A target template of `goals` goals in a chain, at `priority`.
  GoalIndex AddTemplate(int priority, int own_priority, int goals = 1) {
    const auto root = static_cast<GoalIndex>(plan_.goals.size());
    for (int i = 0; i < goals; ++i) {
      const auto g = static_cast<GoalIndex>(plan_.goals.size());
      Goal goal;
      goal.priority = own_priority;
      goal.in_template = true;
      goal.parent = i == 0 ? kNone : g - 1;
      if (i > 0) plan_.goals[g - 1].children.push_back(g);
      plan_.goals.push_back(std::move(goal));
    }
    plan_.targets = TargetTemplate{};
    plan_.targets->priority = priority;
    plan_.targets->root = root;
    plan_.targets->goal_count = static_cast<uint32_t>(goals);
    return root;
  }
  [[nodiscard]] const Plan& plan() const { return plan_; }

 private:
  Plan plan_;
};

// The definition, written out: a goal's priority sequence, padded to
// `length` with its own priority.
std::vector<int> Sequence(const Plan& plan, GoalIndex g, size_t length) {
  std::vector<int> up;
  for (GoalIndex a = g;;) {
    const Goal& goal = plan.goals[a];
    up.push_back(goal.in_template ? plan.targets->priority : goal.priority);
    if (a == 0) break;
    a = goal.in_template && a == plan.targets->root ? 0 : goal.parent;
  }
  std::vector<int> seq(up.rbegin(), up.rend());
  const int own = seq.back();
  while (seq.size() < length) seq.push_back(own);
  return seq;
}

// -1: a preferred, 0: equal, 1: b preferred.
int Compare(const Plan& plan, GoalIndex a, GoalIndex b) {
  const size_t length = plan.goals.size() + 2;
  const std::vector<int> sa = Sequence(plan, a, length);
  const std::vector<int> sb = Sequence(plan, b, length);
  for (size_t i = 0; i < length; ++i) {
    if (sa[i] != sb[i]) return sa[i] > sb[i] ? -1 : 1;
  }
  return 0;
}

int RankCompare(const EffectivePriority& ep, GoalIndex a, GoalIndex b) {
  if (ep.Rank(a) == ep.Rank(b)) return 0;
  return ep.Rank(a) < ep.Rank(b) ? -1 : 1;
}

TEST(EffectivePriorityTest, UniformPrioritiesTieEverywhere) {
  TreeMaker t;
  const GoalIndex root = t.Add(5);
  const GoalIndex a = t.Add(5, root);
  t.Add(5, a);
  t.Add(5, t.Add(5, root));
  const EffectivePriority ep(t.plan());
  for (GoalIndex g = 0; g < t.plan().goals.size(); ++g) {
    EXPECT_EQ(ep.Rank(g), ep.Rank(0)) << g;
  }
  EXPECT_EQ(ep.rank_count(), 1u);
}

TEST(EffectivePriorityTest, ParentPrioritiesDecide) {
  // Mission {A(7) {a1(5)}, B(4) {b1(9)}}: a1 first, whatever b1's own.
  TreeMaker t;
  const GoalIndex root = t.Add(5);
  const GoalIndex a = t.Add(7, root);
  const GoalIndex a1 = t.Add(5, a);
  const GoalIndex b = t.Add(4, root);
  const GoalIndex b1 = t.Add(9, b);
  const EffectivePriority ep(t.plan());
  EXPECT_LT(ep.Rank(a1), ep.Rank(b1));
  const EffectivePriority::Decision d = ep.Decide(a1, b1);
  EXPECT_EQ(d.a, a);
  EXPECT_EQ(d.b, b);
  EXPECT_EQ(d.priority_a, 7);
  EXPECT_EQ(d.priority_b, 4);
}

TEST(EffectivePriorityTest, EqualAncestorsLetTheNextLevelDecide) {
  TreeMaker t;
  const GoalIndex root = t.Add(5);
  const GoalIndex a1 = t.Add(4, t.Add(5, root));
  const GoalIndex b1 = t.Add(6, t.Add(5, root));
  const EffectivePriority ep(t.plan());
  EXPECT_LT(ep.Rank(b1), ep.Rank(a1));
  const EffectivePriority::Decision d = ep.Decide(a1, b1);
  EXPECT_EQ(d.a, a1);
  EXPECT_EQ(d.b, b1);
}

TEST(EffectivePriorityTest, PaddingMakesTheOrderTransitive) {
  // a(5) vs B(5) {b1(9), b2(1)}: at the divergence a and B tie, yet b1
  // beats b2. With a padded as 5, 5, ... the order is b1, a, b2.
  TreeMaker t;
  const GoalIndex root = t.Add(5);
  const GoalIndex a = t.Add(5, root);
  const GoalIndex big_b = t.Add(5, root);
  const GoalIndex b1 = t.Add(9, big_b);
  const GoalIndex b2 = t.Add(1, big_b);
  const EffectivePriority ep(t.plan());
  EXPECT_LT(ep.Rank(b1), ep.Rank(a));
  EXPECT_LT(ep.Rank(a), ep.Rank(b2));
  EXPECT_EQ(ep.Rank(a), ep.Rank(big_b));  // B as a leaf would tie a
  const EffectivePriority::Decision d = ep.Decide(a, b1);
  EXPECT_EQ(d.a, a);  // padded: a stands for itself at B's children's level
  EXPECT_EQ(d.b, b1);
  EXPECT_EQ(d.priority_a, 5);
  EXPECT_EQ(d.priority_b, 9);
  EXPECT_EQ(ep.Decide(a, big_b).a, kNone);
}

TEST(EffectivePriorityTest, TargetsTakeTheTemplatePriorityUnderTheRoot) {
  TreeMaker t;
  const GoalIndex root = t.Add(5);
  const GoalIndex work = t.Add(9, root);
  const GoalIndex top = t.Add(10, root);
  const GoalIndex tmpl = t.AddTemplate(10, 1, 3);
  const EffectivePriority ep(t.plan());
  EXPECT_LT(ep.Rank(tmpl), ep.Rank(work));
  EXPECT_EQ(ep.Rank(tmpl), ep.Rank(top));  // both 5, 10, 10, ...
  EXPECT_EQ(ep.template_rank(), ep.Rank(tmpl));
  EXPECT_EQ(ep.Rank(tmpl + 2), ep.Rank(tmpl));  // own priority 1 ignored
  EXPECT_EQ(ep.PriorityOf(tmpl + 2), 10);
  const EffectivePriority::Decision d = ep.Decide(tmpl + 2, work);
  EXPECT_EQ(d.a, tmpl);
  EXPECT_EQ(d.b, work);
  EXPECT_EQ(d.priority_a, 10);
}

// Random trees with few priority values (many ties, many equal chains):
// the rank order is the definition's order on every pair.
TEST(EffectivePriorityTest, RanksAgreeWithTheDefinitionOnRandomTrees) {
  uint64_t state = 0x9e3779b97f4a7c15ull;
  auto next = [&](uint32_t bound) {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return static_cast<uint32_t>(state % bound);
  };
  for (int trial = 0; trial < 200; ++trial) {
    TreeMaker t;
    t.Add(static_cast<int>(1 + next(3)));
    const uint32_t goals = 2 + next(40);
    for (uint32_t i = 1; i < goals; ++i) {
      t.Add(static_cast<int>(1 + next(3)), next(i));
    }
    if (trial % 3 == 0) {
      t.AddTemplate(static_cast<int>(1 + next(3)), 5, 1 + next(3));
    }
    const Plan& plan = t.plan();
    const EffectivePriority ep(plan);
    for (GoalIndex a = 0; a < plan.goals.size(); ++a) {
      for (GoalIndex b = 0; b < plan.goals.size(); ++b) {
        ASSERT_EQ(RankCompare(ep, a, b), Compare(plan, a, b))
            << "trial " << trial << " goals " << a << ", " << b;
        const EffectivePriority::Decision d = ep.Decide(a, b);
        if (Compare(plan, a, b) == 0) {
          EXPECT_EQ(d.a, kNone);
        } else {
          ASSERT_NE(d.a, kNone);
          EXPECT_NE(d.priority_a, d.priority_b);
          EXPECT_EQ(d.priority_a > d.priority_b, Compare(plan, a, b) < 0);
        }
      }
    }
  }
}

// A 100,000-deep chain with a leaf hanging off every level (a comb), with
// priorities alternating: any comparator walking paths would be quadratic
// here (5e9 steps), and recursion would overflow the stack.
TEST(EffectivePriorityTest, DeepCombIsRankedWithoutRecursion) {
  constexpr int kDepth = 100'000;
  TreeMaker t;
  std::vector<GoalIndex> spines{t.Add(5)};
  std::vector<GoalIndex> teeth;
  for (int i = 0; i < kDepth; ++i) {
    teeth.push_back(t.Add(i % 2 == 0 ? 6 : 4, spines.back()));
    spines.push_back(t.Add(5, spines.back()));
  }
  const GoalIndex spine = spines.back();
  const EffectivePriority ep(t.plan());
  // Tooth i (6) beats everything below level i; tooth i (4) loses to it.
  EXPECT_LT(ep.Rank(teeth[0]), ep.Rank(teeth[2]));
  EXPECT_LT(ep.Rank(teeth[2]), ep.Rank(spine));
  EXPECT_LT(ep.Rank(spine), ep.Rank(teeth[kDepth - 1]));
  EXPECT_LT(ep.Rank(teeth[3]), ep.Rank(teeth[1]));
  const EffectivePriority::Decision d = ep.Decide(teeth[kDepth - 2], teeth[1]);
  EXPECT_EQ(d.a, spines[2]);  // the spine where they diverge
  EXPECT_EQ(d.b, teeth[1]);
  EXPECT_EQ(d.priority_a, 5);
  EXPECT_EQ(d.priority_b, 4);
}

TEST(EffectivePriorityTest, DeepEqualChainsDivergingAtTheBottom) {
  constexpr int kDepth = 100'000;
  TreeMaker t;
  const GoalIndex root = t.Add(5);
  GoalIndex left = root;
  GoalIndex right = root;
  for (int i = 0; i < kDepth; ++i) left = t.Add(5, left);
  const GoalIndex low = t.Add(3, left);
  for (int i = 0; i < kDepth; ++i) right = t.Add(5, right);
  const GoalIndex high = t.Add(8, right);
  const EffectivePriority ep(t.plan());
  EXPECT_LT(ep.Rank(high), ep.Rank(root));
  EXPECT_LT(ep.Rank(root), ep.Rank(low));
  EXPECT_EQ(ep.Rank(left), ep.Rank(right));
  const EffectivePriority::Decision d = ep.Decide(low, high);
  EXPECT_EQ(d.a, low);
  EXPECT_EQ(d.b, high);
}

}  // namespace
}  // namespace biimaps
