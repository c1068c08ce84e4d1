// SPDX-License-Identifier: Apache-2.0
#include "render/plan_view.h"

#include <gtest/gtest.h>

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
