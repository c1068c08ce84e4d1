// SPDX-License-Identifier: Apache-2.0
// Plans of 100,000 goals, 100,000 levels deep or wide, and 100,000-deep
// expressions: every analysis must finish without recursion overflowing
// the stack (the front end caps XML nesting at 256, so these plans are
// built in memory).
#include <gtest/gtest.h>

#include "tests/lint/lint_test_util.h"

namespace biimaps::lint {
namespace {

using testing::PlanMaker;
using testing::RunLint;

constexpr int kGoals = 100'000;

TEST(ScaleTest, DeepChainLintsClean) {
  PlanMaker maker(kGoals);
  GoalIndex g = maker.Goal("G0");
  for (int i = 1; i < kGoals; ++i) g = maker.Goal(fmt::format("G{}", i), g);
  Plan plan = maker.Finish();
  EXPECT_EQ(RunLint(plan).Text(), "");
}

TEST(ScaleTest, DeepChainWithAFloatingLeafAtTheBottom) {
  PlanMaker maker(kGoals);
  GoalIndex g = maker.Goal("G0");
  for (int i = 1; i < kGoals; ++i) g = maker.Goal(fmt::format("G{}", i), g);
  maker[g].floating = true;  // no constraint; its parent completes at once
  maker[g].execution_lock = true;
  Plan plan = maker.Finish();
  testing::LintRun run = RunLint(plan);
  ASSERT_EQ(run.diagnostics.size(), 3u) << run.Text();
  EXPECT_EQ(run.diagnostics[0].code, Code::kFloatingWithoutConstraint);
  EXPECT_EQ(run.diagnostics[1].code, Code::kFloatingUnpublished);
  EXPECT_EQ(run.diagnostics[2].code, Code::kLockOnLeaf);
}

TEST(ScaleTest, WidePlanWithALongDependencyCycle) {
  PlanMaker maker(kGoals);
  GoalIndex root = maker.Goal("Mission");
  for (int i = 1; i < kGoals; ++i) maker.Goal(fmt::format("G{}", i), root);
  for (GoalIndex i = 1; i < kGoals; ++i) {
    maker.Depend(i, i + 1 < kGoals ? i + 1 : 1);
  }
  Plan plan = maker.Finish();
  testing::LintRun run = RunLint(plan);
  ASSERT_EQ(run.diagnostics.size(), 2u);
  EXPECT_EQ(run.diagnostics[0].message,
            "dependency cycle: 'G1' -> 'G2' -> 'G3' -> ... -> 'G1' (99999 "
            "steps)");
  EXPECT_EQ(run.diagnostics[1].message, "the mission can never complete");
  EXPECT_EQ(run.diagnostics[1].notes.size(), 24u);
}

TEST(ScaleTest, DeepDependencyChainAcrossADeepTree) {
  // Every goal of a 100,000-deep chain depends on a goal of a wide list.
  PlanMaker maker(kGoals);
  GoalIndex root = maker.Goal("Mission");
  GoalIndex deep = maker.Goal("D0", root);
  std::vector<GoalIndex> chain{deep};
  for (int i = 1; i < kGoals / 2; ++i) {
    deep = maker.Goal(fmt::format("D{}", i), deep);
    chain.push_back(deep);
  }
  for (int i = 0; i < kGoals / 2; ++i) {
    GoalIndex w = maker.Goal(fmt::format("W{}", i), root);
    maker.Depend(chain[i], w);
    if (i > 0) maker.Depend(w, w - 1);
  }
  Plan plan = maker.Finish();
  EXPECT_EQ(RunLint(plan).Text(), "");
}

// A 100,000-deep <and> in a dependency and one in a constraint.
TEST(ScaleTest, DeepExpressions) {
  PlanMaker maker(kGoals);
  GoalIndex root = maker.Goal("Mission");
  GoalIndex first = maker.Goal("First", root);
  GoalIndex second = maker.Goal("Second", root);
  Plan plan = maker.Finish();
  plan.variables.push_back(WorldVariable{
      "x", VarType::kNumber, 0.0, 10.0, std::nullopt, "sensor", {1, 1}});
  plan.has_world = true;
  auto chain = [&](ExprKind leaf_kind, GoalIndex owner) {
    auto top = static_cast<ExprIndex>(plan.exprs.size());
    for (int i = 0; i < kGoals; ++i) {
      Expr e;
      e.kind = ExprKind::kAnd;
      e.owner = owner;
      e.loc = {1, 1};
      if (i + 1 < kGoals) e.children.push_back(top + i + 1);
      plan.exprs.push_back(std::move(e));
    }
    Expr& leaf = plan.exprs.back();
    leaf.kind = leaf_kind;
    return top;
  };
  ExprIndex dep = chain(ExprKind::kCompleted, second);
  plan.exprs.back().goal = first;
  plan.exprs.back().ref = "First";
  plan.goals[second].dependencies.push_back(dep);
  ExprIndex constraint = chain(ExprKind::kVar, first);
  plan.exprs.back().variable = 0;
  plan.exprs.back().op = CompareOp::kGt;
  plan.exprs.back().value = 20;  // above the declared max of 10
  plan.goals[first].constraints.push_back(constraint);
  testing::LintRun run = RunLint(plan);
  ASSERT_EQ(run.diagnostics.size(), 2u) << run.Text();
  EXPECT_EQ(run.diagnostics[0].code, Code::kNeverCompletes);
  EXPECT_EQ(run.diagnostics[1].message,
            "goal 'First' can never be ready: its constraints can never be "
            "true within the declared ranges");
}

}  // namespace
}  // namespace biimaps::lint

namespace biimaps::lint {
namespace {

// 50,000 dead alternatives that all fail through the same 50,000-long
// chain: explaining each must not walk the whole chain again.
TEST(ScaleTest, ManyGoalsFailingThroughOneLongChain) {
  constexpr int kHalf = kGoals / 2;
  PlanMaker maker(kGoals + 3);
  GoalIndex root = maker.Goal("Mission");
  GoalIndex good = maker.Goal("Good", root);
  std::vector<GoalIndex> chain;
  for (int i = 0; i < kHalf; ++i) {
    chain.push_back(maker.Goal(fmt::format("S{}", i), root));
  }
  GoalIndex f = maker.Goal("F", root);
  maker[f].floating = true;
  maker[f].suppressed = {Code::kFloatingWithoutConstraint};
  for (int i = 0; i + 1 < kHalf; ++i) maker.Depend(chain[i], chain[i + 1]);
  maker.Depend(chain.back(), f);
  std::vector<GoalIndex> dead;
  for (int i = 0; i < kHalf; ++i) {
    dead.push_back(maker.Goal(fmt::format("W{}", i), root));
    maker.Depend(dead.back(), chain[0]);
  }
  maker[root].condition = maker.Completed(root, good, false);
  Plan plan = maker.Finish();
  testing::LintRun run = RunLint(plan, {{Code::kUnneededSubgoal}});
  // Every S and every W can never complete; each is its own finding.
  ASSERT_EQ(run.diagnostics.size(), 2u * kHalf);
  for (const Diagnostic& d : run.diagnostics) {
    ASSERT_EQ(d.code, Code::kNeverCompletes);
    ASSERT_EQ(d.notes.back().message,
              "'F' is floating, and floating goals never complete");
  }
  const Diagnostic& s0 = run.diagnostics[0];
  EXPECT_EQ(s0.message, "goal 'S0' can never complete");
  ASSERT_EQ(s0.notes.size(), 24u);
  EXPECT_EQ(s0.notes[20].message, "... 49978 more steps ...");
  const Diagnostic& w0 = run.diagnostics[kHalf];
  EXPECT_EQ(w0.message, "goal 'W0' can never complete");
  ASSERT_EQ(w0.notes.size(), 24u);
  EXPECT_EQ(w0.notes[0].message, "'W0' depends on 'S0'");
  EXPECT_EQ(w0.notes[19].message, "'S18' depends on 'S19'");
  EXPECT_EQ(w0.notes[20].message, "... 49979 more steps ...");
  EXPECT_EQ(w0.notes[21].message, "'S49998' depends on 'S49999'");
  EXPECT_EQ(w0.notes[22].message, "'S49999' depends on 'F'");
}

}  // namespace
}  // namespace biimaps::lint
