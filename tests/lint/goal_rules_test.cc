// SPDX-License-Identifier: Apache-2.0
// Goal structure rules: BIM205-BIM208.
#include <gtest/gtest.h>

#include "tests/lint/lint_test_util.h"

namespace biimaps::lint {
namespace {

using testing::LintText;

TEST(GoalRulesTest, LeafWithoutOperationOrMessage) {
  EXPECT_EQ(
      LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="Placeholder"/>
    <goal name="Wait For Other">
      <condition><completed ref="Placeholder"/></condition>
    </goal>
    <goal name="Wait For Message">
      <condition><message type="cleared"/></condition>
    </goal>
  </goal>
</plan>)",
               Code::kNothingToDo),
      "3:5: error: leaf goal 'Placeholder' has nothing to do [BIM205]\n"
      "  help: give it an operation, or a condition that waits for a "
      "message; a goal that only groups others needs sub-goals\n"
      "4:5: error: leaf goal 'Wait For Other' has nothing to do [BIM205]\n"
      "  help: give it an operation, or a condition that waits for a "
      "message; a goal that only groups others needs sub-goals\n");
}

TEST(GoalRulesTest, ConditionNamingAGoalThatIsNotASubGoal) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="Survey">
      <condition><or><completed ref="Leg"/><completed ref="Elsewhere"/></or></condition>
      <goal name="Leg">
        <goal name="Deep"><operation><surface/></operation></goal>
      </goal>
    </goal>
    <goal name="Elsewhere"><operation><surface/></operation></goal>
    <goal name="Other">
      <condition><completed ref="Deep"/></condition>
      <goal name="Mine"><operation><surface/></operation></goal>
    </goal>
  </goal>
</plan>)",
                     Code::kConditionNotSubgoal),
            "4:44: error: condition of 'Survey' names 'Elsewhere', which is "
            "not its sub-goal [BIM206]\n"
            "  9:5: note: 'Elsewhere' is a sub-goal of 'Mission'\n"
            "  help: a goal completes through its own sub-goals: move "
            "'Elsewhere' under 'Survey', or wait for it with a dependency\n"
            "11:18: error: condition of 'Other' names 'Deep', which is not its "
            "sub-goal [BIM206]\n"
            "  6:9: note: 'Deep' is a sub-goal of 'Leg'\n"
            "  help: a goal completes through its own sub-goals: move 'Deep' "
            "under 'Other', or wait for it with a dependency\n");
}

TEST(GoalRulesTest, SubGoalNothingNeeds) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="Survey">
      <condition><completed ref="Leg 1"/></condition>
      <goal name="Leg 1"><operation><surface/></operation></goal>
      <goal name="Leg 2"><operation><surface/></operation></goal>
      <goal name="Calibrate"><operation><surface/></operation></goal>
      <goal name="Use Calibration">
        <dependency ref="Calibrate"/>
        <operation><surface/></operation>
      </goal>
    </goal>
  </goal>
</plan>)",
                     Code::kUnneededSubgoal),
            "6:7: warning: the condition of 'Survey' never needs its sub-goal "
            "'Leg 2' [BIM207]\n"
            "  4:18: note: the condition of 'Survey' is here\n"
            "  help: name 'Leg 2' in the condition, mark it floating=\"true\", "
            "or remove it\n"
            "8:7: warning: the condition of 'Survey' never needs its sub-goal "
            "'Use Calibration' [BIM207]\n"
            "  4:18: note: the condition of 'Survey' is here\n"
            "  help: name 'Use Calibration' in the condition, mark it "
            "floating=\"true\", or remove it\n");
}

TEST(GoalRulesTest, EmptyLogicAndAtLeastOutOfRange) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <world><variable name="x" type="number" source="s"/></world>
  <goal name="Mission">
    <goal name="A">
      <dependency><and/></dependency>
      <operation><surface/></operation>
    </goal>
    <goal name="B">
      <constraint><or/></constraint>
      <operation><surface/></operation>
    </goal>
    <goal name="C">
      <dependency><atleast n="0"><completed ref="A"/></atleast></dependency>
      <operation><surface/></operation>
    </goal>
    <goal name="D">
      <dependency><atleast n="2"><completed ref="A"/></atleast></dependency>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)",
                     Code::kBadLogicArity),
            "5:19: error: empty 'and' is always true [BIM208]\n"
            "  help: add the expressions it should combine, or remove it\n"
            "9:19: error: empty 'or' is never true [BIM208]\n"
            "  help: add the alternatives, or remove it\n"
            "13:19: error: 'atleast' with n=\"0\" is always true [BIM208]\n"
            "  help: set n to 1, or use the expression alone\n"
            "17:19: error: 'atleast' needs 2 but has only 1 alternative "
            "[BIM208]\n"
            "  help: set n to 1, or use the expression alone\n");
}

TEST(GoalRulesTest, DefaultConditionsAreNotFlagged) {
  // A default condition (no expression: plan.h, HasDefaultCondition)
  // names every non-floating sub-goal and is never empty by mistake.
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="Leg 1"><operation><surface/></operation></goal>
    <goal name="Leg 2"><operation><surface/></operation></goal>
  </goal>
</plan>)"),
            "");
}

}  // namespace
}  // namespace biimaps::lint
