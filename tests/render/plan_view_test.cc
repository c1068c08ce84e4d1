// SPDX-License-Identifier: Apache-2.0
#include "render/plan_view.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

#include "tests/render/render_test_util.h"

namespace biimaps::render {
namespace {

class PlanViewTest : public ::testing::Test {
 protected:
  Plan plan_ = testing::LoadOk("tests/render/plans/features.xml");
  GoalIndex G(const char* name) {
    GoalIndex g = FindGoal(plan_, name);
    EXPECT_NE(g, kNone) << name;
    return g;
  }
  std::vector<std::string> Named(const PlanView& view, Role role) {
    std::vector<std::string> names;
    for (GoalIndex g = 0; g < plan_.goals.size(); ++g) {
      if (view.role[g] == role) names.push_back(plan_.goals[g].name);
    }
    return names;
  }
};

using Names = std::vector<std::string>;

TEST_F(PlanViewTest, WholePlanDrawsEveryGoal) {
  PlanView view = BuildView(plan_, {});
  EXPECT_EQ(Named(view, Role::kGoal).size(), plan_.goals.size());
  EXPECT_FALSE(view.focused);
  EXPECT_EQ(NodeId(view, G("Leg B")), "g3");
}

TEST_F(PlanViewTest, DepthFoldsDeeperGoalsIntoTheirAncestor) {
  RenderOptions options;
  options.depth = 1;
  PlanView view = BuildView(plan_, options);
  EXPECT_EQ(Named(view, Role::kGoal),
            (Names{"Mission", "Survey", "Return", "Leak", "Winch", "Target",
                   "Approach", "Film"}));
  EXPECT_EQ(Named(view, Role::kCollapsed), (Names{"Leg A", "Leg B", "Leg C"}));
  EXPECT_EQ(view.folded[G("Survey")], 3u);
  EXPECT_EQ(NodeId(view, G("Leg C")), "c1");
  options.depth = 0;
  view = BuildView(plan_, options);
  EXPECT_EQ(Named(view, Role::kGoal), (Names{"Mission", "Target"}));
  EXPECT_EQ(view.folded[G("Mission")], 7u);
  EXPECT_EQ(view.folded[G("Target")], 2u);
}

TEST_F(PlanViewTest, FocusDrawsSubtreeAncestorsAndDependencyNeighbours) {
  RenderOptions options;
  options.focus = G("Return");
  PlanView view = BuildView(plan_, options);
  EXPECT_TRUE(view.focused);
  EXPECT_EQ(Named(view, Role::kGoal), (Names{"Return"}));
  // Mission: ancestor; Survey, Leg B: Return depends on them; Winch
  // depends on Return.
  EXPECT_EQ(Named(view, Role::kContext),
            (Names{"Mission", "Survey", "Leg B", "Winch"}));
  EXPECT_EQ(NodeId(view, G("Leak")), "");
}

TEST_F(PlanViewTest, FocusWithDepthFoldsBelowTheFocus) {
  RenderOptions options;
  options.focus = G("Survey");
  options.depth = 0;
  PlanView view = BuildView(plan_, options);
  EXPECT_EQ(Named(view, Role::kGoal), (Names{"Survey"}));
  EXPECT_EQ(Named(view, Role::kCollapsed), (Names{"Leg A", "Leg B", "Leg C"}));
  // Return depends on Survey and on Leg B (folded, but still inside).
  EXPECT_EQ(Named(view, Role::kContext), (Names{"Mission", "Return"}));
}

TEST_F(PlanViewTest, DependencyGoalsInExpressionOrder) {
  std::vector<GoalIndex> goals = DependencyGoals(plan_, G("Return"));
  EXPECT_EQ(goals, (std::vector<GoalIndex>{G("Survey"), G("Leg B")}));
  EXPECT_TRUE(DependencyGoals(plan_, G("Leg A")).empty());
}

// features.xml by level: Mission and Target (both with sub-goals); six
// goals below them, one (Survey) with sub-goals; three legs.
TEST_F(PlanViewTest, GoalNodesCountsDrawnGoalsAndGroups) {
  EXPECT_EQ(GoalNodes(plan_, std::nullopt), plan_.goals.size());
  EXPECT_EQ(GoalNodes(plan_, 0), 4u);
  EXPECT_EQ(GoalNodes(plan_, 1), 9u);
  EXPECT_EQ(GoalNodes(plan_, 2), 11u);
  // The same count as the view: goals drawn plus one node per group.
  for (uint32_t depth = 0; depth < 3; ++depth) {
    RenderOptions options;
    options.depth = depth;
    PlanView view = BuildView(plan_, options);
    size_t nodes = Named(view, Role::kGoal).size();
    for (uint32_t folded : view.folded) nodes += folded > 0 ? 1 : 0;
    EXPECT_EQ(GoalNodes(plan_, depth), nodes) << depth;
  }
}

TEST_F(PlanViewTest, DepthWithinIsTheDeepestFoldThatFits) {
  EXPECT_EQ(DepthWithin(plan_, 0), std::nullopt);  // no budget
  EXPECT_EQ(DepthWithin(plan_, 11), std::nullopt);
  EXPECT_EQ(DepthWithin(plan_, 10), 1u);
  EXPECT_EQ(DepthWithin(plan_, 9), 1u);
  EXPECT_EQ(DepthWithin(plan_, 8), 0u);
  EXPECT_EQ(DepthWithin(plan_, 1), 0u);  // nothing smaller to draw
}

TEST_F(PlanViewTest, FoldToBudgetFoldsAndSaysSo) {
  RenderOptions options;
  DiagnosticList list;
  EXPECT_TRUE(FoldToBudget(plan_, 10, options, list));
  EXPECT_EQ(options.depth, 1u);
  EXPECT_TRUE(options.auto_folded);
  ASSERT_EQ(list.items().size(), 1u);
  const Diagnostic& note = list.items()[0];
  EXPECT_EQ(note.code, Code::kDrawingFolded);
  EXPECT_EQ(note.severity, Severity::kNote);
  EXPECT_EQ(note.file, plan_.file);
  EXPECT_EQ(note.loc.line, plan_.goals[0].loc.line);
  EXPECT_EQ(note.message,
            "the plan has 11 goals, more than --max-nodes 10 allows in one "
            "drawing: drawn folded below depth 1 (9 nodes)");
  EXPECT_THAT(note.help, ::testing::HasSubstr("--max-nodes 0"));
}

TEST_F(PlanViewTest, WhatTheUserAskedForWins) {
  DiagnosticList list;
  RenderOptions fits;
  EXPECT_FALSE(FoldToBudget(plan_, 11, fits, list));
  EXPECT_EQ(fits.depth, std::nullopt);
  RenderOptions depth;
  depth.depth = 2;
  EXPECT_FALSE(FoldToBudget(plan_, 3, depth, list));
  EXPECT_EQ(depth.depth, 2u);
  RenderOptions focus;
  focus.focus = G("Survey");
  EXPECT_FALSE(FoldToBudget(plan_, 3, focus, list));
  EXPECT_EQ(focus.depth, std::nullopt);
  RenderOptions unlimited;
  EXPECT_FALSE(FoldToBudget(plan_, 0, unlimited, list));
  EXPECT_FALSE(unlimited.auto_folded);
  EXPECT_TRUE(list.items().empty());
}

// Children must have larger indices (plan.h); a plan that breaks that
// rule is drawn without looping.
TEST(PlanViewMalformedTest, BackwardChildIsIgnored) {
  Plan plan;
  plan.goals.resize(2);
  plan.goals[0].children = {1};
  plan.goals[1].parent = 0;
  plan.goals[1].children = {0, 1};
  PlanView view = BuildView(plan, {});
  EXPECT_EQ(view.role[0], Role::kGoal);
  EXPECT_EQ(view.role[1], Role::kGoal);
  RenderOptions options;
  options.focus = 1;
  plan.goals[0].parent = 1;  // a parent cycle
  view = BuildView(plan, options);
  EXPECT_EQ(view.role[0], Role::kContext);
}

}  // namespace
}  // namespace biimaps::render
