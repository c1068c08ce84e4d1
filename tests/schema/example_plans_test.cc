// SPDX-License-Identifier: Apache-2.0
// The example plans in plans/: each loads and lints without a single
// diagnostic, and says what its comments and docs/plan-language.md say it
// does (the paper's Loch Earn set-up, the id allocation worked out in the
// comments, the constructs each is there to show).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "lint/linter.h"
#include "schema/plan_schema.h"
#include "tests/schema/schema_test_util.h"
#include "tests/test_files.h"

namespace biimaps {
namespace {

namespace fs = std::filesystem;

using testing::SourcePath;
using testing::Summary;

// Loads a plan that must be clean; fails the test otherwise.
Plan LoadClean(std::string_view relative) {
  DiagnosticList list;
  LoadResult loaded = schema::LoadPlan(SourcePath(relative), list);
  EXPECT_TRUE(loaded.status.ok()) << relative;
  EXPECT_EQ(Summary(list.items()), "") << relative;
  if (!loaded.plan) {
    ADD_FAILURE() << relative << " did not load";
    return Plan{};
  }
  return *std::move(loaded.plan);
}

const Goal& GoalNamed(const Plan& plan, std::string_view name) {
  static const Goal kMissing{};
  GoalIndex g = FindGoal(plan, name);
  if (g == kNone) {
    ADD_FAILURE() << "no goal '" << name << "'";
    return kMissing;
  }
  return plan.goals[g];
}

struct ExpectedId {
  std::string_view goal;
  uint32_t id;
};

void ExpectIds(const Plan& plan, std::initializer_list<ExpectedId> ids) {
  for (const ExpectedId& e : ids) {
    EXPECT_EQ(GoalNamed(plan, e.goal).id, e.id) << e.goal;
  }
}

std::vector<std::string> ExamplePlans() {
  std::vector<std::string> plans;
  for (const auto& entry : fs::directory_iterator(SourcePath("plans"))) {
    if (entry.path().extension() == ".xml") {
      plans.push_back("plans/" + entry.path().filename().string());
    }
  }
  std::sort(plans.begin(), plans.end());
  return plans;
}

TEST(ExamplePlansTest, EveryPlanLintsClean) {
  std::vector<std::string> plans = ExamplePlans();
  EXPECT_GE(plans.size(), 4u);
  for (const std::string& path : plans) {
    Plan plan = LoadClean(path);
    DiagnosticList findings;
    lint::LintSummary summary = lint::Lint(plan, {}, findings);
    EXPECT_EQ(Summary(findings.items()), "") << path;
    EXPECT_EQ(summary.suppressed, 0u) << path;
  }
}

TEST(ExamplePlansTest, LochEarnIsThePapersTrial) {
  Plan plan = LoadClean("plans/loch-earn.xml");
  ASSERT_EQ(plan.fleet.size(), 2u);
  EXPECT_EQ(plan.fleet[0].name, "REMUS");
  EXPECT_EQ(plan.fleet[0].id, 1u);
  EXPECT_EQ(plan.fleet[0].speed, 2.0);
  EXPECT_EQ(plan.fleet[0].capabilities, std::vector<std::string>{"sidescan"});
  EXPECT_EQ(plan.fleet[1].name, "Nessie III");
  EXPECT_EQ(plan.fleet[1].id, 2u);
  EXPECT_EQ(plan.fleet[1].speed, 0.8);
  EXPECT_EQ(plan.fleet[1].capabilities,
            (std::vector<std::string>{"camera", "hover"}));

  const Goal& search = GoalNamed(plan, "Search");
  EXPECT_TRUE(search.execution_lock);
  EXPECT_TRUE(search.completion_lock);
  ASSERT_TRUE(search.operation.has_value());
  EXPECT_EQ(search.operation->kind, OpKind::kSidescan);
  ASSERT_EQ(search.children.size(), 4u);
  for (uint32_t i = 0; i < 4; ++i) {
    const Goal& leg = plan.goals[search.children[i]];
    EXPECT_EQ(leg.name, "Leg " + std::to_string(i + 1));
    EXPECT_TRUE(IsLeaf(leg));
    ASSERT_TRUE(leg.operation.has_value());
    const Operation& op = *leg.operation;
    EXPECT_EQ(op.kind, OpKind::kLawnmower);
    EXPECT_EQ(op.legs, 1u);
    EXPECT_EQ(op.leg_length, 200.0);
    ASSERT_TRUE(op.heading.has_value());
    EXPECT_EQ(op.heading->value, i % 2 == 0 ? 0.0 : 180.0) << leg.name;
    ASSERT_TRUE(op.position.has_value());
    EXPECT_EQ(op.position->value.x, 25.0 * i) << leg.name;
  }

  const Goal& leak = GoalNamed(plan, "Leak");
  const Goal& battery = GoalNamed(plan, "Low Battery");
  EXPECT_TRUE(leak.floating);
  EXPECT_TRUE(battery.floating);
  ASSERT_EQ(leak.constraints.size(), 1u);
  ASSERT_EQ(battery.constraints.size(), 1u);
  const Expr& leak_var = plan.exprs[leak.constraints[0]];
  const Expr& battery_var = plan.exprs[battery.constraints[0]];
  EXPECT_EQ(plan.variables[leak_var.variable].name, "leak");
  EXPECT_EQ(leak_var.op, CompareOp::kEq);
  EXPECT_EQ(leak_var.value, 1.0);
  EXPECT_EQ(plan.variables[battery_var.variable].name, "battery");
  EXPECT_EQ(battery_var.op, CompareOp::kLt);
  EXPECT_EQ(battery_var.value, 20.0);

  ASSERT_TRUE(plan.targets.has_value());
  EXPECT_EQ(plan.targets->max_per_vehicle, 16u);
  EXPECT_EQ(plan.targets->priority, 10);
  EXPECT_EQ(plan.targets->goal_count, 1u);
  ExpectIds(plan, {{"Mission", 0},
                   {"Search", 1},
                   {"Leg 1", 2},
                   {"Leg 4", 5},
                   {"Leak", 6},
                   {"Low Battery", 7}});
  EXPECT_EQ(plan.static_id_end, 8u);
  EXPECT_EQ(TargetBlockStart(plan, 0, 15), 23u);  // REMUS: 8..23
  EXPECT_EQ(TargetBlockStart(plan, 1, 0), 24u);   // Nessie III: 24..39
  EXPECT_EQ(plan.static_id_end + TargetIdCount(plan), 40u);
}

TEST(ExamplePlansTest, MinefieldCrossingHasItsAlternatives) {
  Plan plan = LoadClean("plans/minefield-crossing.xml");
  const Goal& clear = GoalNamed(plan, "Clear Field of Mines");
  EXPECT_EQ(plan.exprs[clear.condition].kind, ExprKind::kOr);
  EXPECT_FALSE(plan.exprs[clear.condition].implicit);

  const Goal& cross = GoalNamed(plan, "Navigate Across Field");
  ASSERT_EQ(cross.dependencies.size(), 2u);
  const Expr& on_clear = plan.exprs[cross.dependencies[0]];
  EXPECT_EQ(on_clear.kind, ExprKind::kCompleted);
  EXPECT_EQ(on_clear.goal, FindGoal(plan, "Clear Field of Mines"));
  const Expr& fixes = plan.exprs[cross.dependencies[1]];
  ASSERT_EQ(fixes.kind, ExprKind::kOr);
  ASSERT_EQ(fixes.children.size(), 2u);
  const Expr& two_of_three = plan.exprs[fixes.children[0]];
  EXPECT_EQ(two_of_three.kind, ExprKind::kAtLeast);
  EXPECT_EQ(two_of_three.n, 2u);
  EXPECT_EQ(two_of_three.children.size(), 3u);

  ASSERT_EQ(cross.constraints.size(), 1u);
  const Expr& battery = plan.exprs[cross.constraints[0]];
  EXPECT_EQ(plan.variables[battery.variable].name, "battery");
  EXPECT_EQ(battery.op, CompareOp::kGe);
  EXPECT_EQ(battery.value, 40.0);
}

TEST(ExamplePlansTest, HarbourInspectionIdsAreAsDocumented) {
  Plan plan = LoadClean("plans/harbour-inspection.xml");
  EXPECT_EQ(plan.id_bits, 10u);
  ExpectIds(plan, {{"Harbour Inspection", 0},
                   {"Wall Survey", 1},
                   {"Wall Run East", 2},
                   {"Wall Run West", 3},
                   {"Hull Check", 30},
                   {"Water Samples", 40},
                   {"Sample Bottle 1", 4},
                   {"Sample Bottle 2", 5},
                   {"Sample Bottle 3", 6},
                   {"Leak", 7},
                   {"Low Battery", 8}});
  EXPECT_TRUE(GoalNamed(plan, "Hull Check").explicit_id);
  EXPECT_FALSE(GoalNamed(plan, "Leak").explicit_id);
  EXPECT_EQ(plan.static_id_end, 41u);
  ASSERT_TRUE(plan.targets.has_value());
  EXPECT_EQ(plan.targets->goal_count, 3u);
  // Template goals carry their offset in the block.
  ExpectIds(plan,
            {{"Contact", 0}, {"Approach Contact", 1}, {"Film Contact", 2}});
  EXPECT_EQ(TargetBlockStart(plan, 0, 1), 44u);  // Nessie III: 41 + 3k
  EXPECT_EQ(TargetBlockStart(plan, 1, 0), 65u);  // Gavia: 41 + (8 + k) * 3
  EXPECT_EQ(plan.static_id_end + TargetIdCount(plan), 89u);

  const Goal& hull = GoalNamed(plan, "Hull Check");
  const Expr& either = plan.exprs[hull.condition];
  ASSERT_EQ(either.kind, ExprKind::kOr);
  for (ExprIndex e : either.children) {
    EXPECT_EQ(plan.exprs[e].kind, ExprKind::kMessage);
    EXPECT_EQ(plan.exprs[e].source, "cad-cac");
  }
  const Goal& survey = GoalNamed(plan, "Wall Survey");
  ASSERT_TRUE(survey.operation.has_value());
  EXPECT_EQ(survey.operation->kind, OpKind::kVideo);
  EXPECT_FALSE(IsLeaf(survey));
  const Goal& bottle = GoalNamed(plan, "Sample Bottle 2");
  ASSERT_TRUE(bottle.operation.has_value());
  EXPECT_EQ(bottle.operation->extra().action_type, "water-sample");
  EXPECT_EQ(bottle.operation->extra().capability, "sampler");
  ASSERT_EQ(bottle.operation->extra().params.size(), 3u);
  EXPECT_EQ(bottle.operation->extra().params[1].name, "depth");
  EXPECT_EQ(bottle.operation->extra().params[1].value, "6");
}

TEST(ExamplePlansTest, ExplicitIdsAreSkippedWhereverTheyAre) {
  Plan plan = LoadClean("tests/data/frontend/ok-explicit-ids-are-skipped.xml");
  ExpectIds(plan, {{"Mission", 0}, {"Leg 1", 2}, {"Leg 2", 1}, {"Leg 3", 3}});
  EXPECT_EQ(plan.static_id_end, 4u);
}

// Lexical forms that XML Schema allows come out as the values they denote.
TEST(CorpusIrTest, LexicalFormsMeanWhatXmlSchemaSays) {
  Plan plan = LoadClean("tests/data/frontend/ok-lexical-forms.xml");
  EXPECT_EQ(plan.id_bits, 16u);
  ASSERT_EQ(plan.fleet.size(), 1u);
  EXPECT_EQ(plan.fleet[0].id, 1u);
  EXPECT_EQ(plan.fleet[0].speed, 2.0);
  EXPECT_EQ(plan.fleet[0].capabilities,
            (std::vector<std::string>{"sidescan", "camera", "hover"}));
  const Goal& mission = GoalNamed(plan, "Mission");
  EXPECT_EQ(mission.priority, 7);
  EXPECT_TRUE(mission.execution_lock);
  EXPECT_FALSE(mission.completion_lock);
  const Goal& leg = GoalNamed(plan, "Leg 1");
  EXPECT_EQ(leg.id, 12u);
  EXPECT_TRUE(leg.explicit_id);
  ASSERT_TRUE(leg.operation.has_value());
  EXPECT_EQ(leg.operation->legs, 2u);
  EXPECT_EQ(leg.operation->leg_length, 200.0);
  EXPECT_EQ(leg.operation->spacing, 25.0);
  ASSERT_TRUE(leg.operation->position.has_value());
  EXPECT_EQ(leg.operation->position->value, (Vec3{0.5, -0.1, 3}));
  ExpectIds(plan, {{"Mission", 0}, {"Leg 2", 1}});
  EXPECT_EQ(plan.static_id_end, 13u);
}

}  // namespace
}  // namespace biimaps
