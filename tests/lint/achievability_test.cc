// SPDX-License-Identifier: Apache-2.0
// Achievability (BIM203): the fixed point and the reason chains.
#include "lint/achievability.h"

#include <gtest/gtest.h>

#include "lint/check.h"
#include "tests/lint/lint_test_util.h"

namespace biimaps::lint {
namespace {

using testing::LintText;
using testing::PlanMaker;
using testing::RunLint;

TEST(AchievabilityTest, MissionNeedingAFloatingGoalNeverCompletes) {
  EXPECT_EQ(
      LintText(R"(<plan name="P" format="1">
  <world><variable name="leak" type="bool" source="sensor"/></world>
  <goal name="Mission">
    <condition><and><completed ref="Survey"/><completed ref="Leak"/></and></condition>
    <goal name="Survey"><operation><surface/></operation></goal>
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)",
               Code::kNeverCompletes),
      "3:3: error: the mission can never complete [BIM203]\n"
      "  4:46: note: 'Mission' completes only when 'Leak' does\n"
      "  6:5: note: 'Leak' is floating, and floating goals never "
      "complete\n"
      "  help: give the last goal in the notes a way to complete, or make "
      "it one alternative of an 'or'\n");
}

TEST(AchievabilityTest, DeadAlternativeIsReportedOnItsOwn) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <world><variable name="leak" type="bool" source="sensor"/></world>
  <goal name="Mission">
    <condition><or><completed ref="Route A"/><completed ref="Route B"/></or></condition>
    <goal name="Route A">
      <dependency ref="Leak"/>
      <operation><surface/></operation>
    </goal>
    <goal name="Route B"><operation><surface/></operation></goal>
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)",
                     Code::kNeverCompletes),
            "5:5: error: goal 'Route A' can never complete [BIM203]\n"
            "  6:19: note: 'Route A' depends on 'Leak'\n"
            "  10:5: note: 'Leak' is floating, and floating goals never "
            "complete\n"
            "  help: give 'Route A' a way to complete, or remove it if it is "
            "not needed\n");
}

TEST(AchievabilityTest, ChainEndsAtImpossibleConstraints) {
  EXPECT_EQ(
      LintText(R"(<plan name="P" format="1">
  <world><variable name="depth" type="number" source="ctd"/></world>
  <goal name="Mission">
    <goal name="Dive">
      <constraint><var name="depth" op="gt" value="10"/></constraint>
      <constraint><var name="depth" op="lt" value="5"/></constraint>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)",
               Code::kNeverCompletes),
      "3:3: error: the mission can never complete [BIM203]\n"
      "  4:5: note: 'Mission' completes only when its sub-goal 'Dive' "
      "does\n"
      "  5:19: note: the constraints of 'Dive' can never all be true\n"
      "  help: give the last goal in the notes a way to complete, or make "
      "it one alternative of an 'or'\n");
}

TEST(AchievabilityTest, ChainThroughParentAndImpossibleAtLeast) {
  EXPECT_EQ(
      LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="Gate">
      <dependency><atleast n="3"><completed ref="Scout"/><completed ref="Probe"/></atleast></dependency>
      <goal name="Work"><operation><surface/></operation></goal>
    </goal>
    <goal name="Scout"><operation><surface/></operation></goal>
    <goal name="Probe"><operation><surface/></operation></goal>
  </goal>
</plan>)",
               Code::kNeverCompletes),
      "2:3: error: the mission can never complete [BIM203]\n"
      "  3:5: note: 'Mission' completes only when its sub-goal 'Gate' "
      "does\n"
      "  4:19: note: this 'atleast' needs 3 but has only 2 alternatives\n"
      "  help: give the last goal in the notes a way to complete, or make "
      "it one alternative of an 'or'\n");
}

TEST(AchievabilityTest, MessageConditionsCanAlwaysHold) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="Classify">
      <condition><message type="contact-classified" source="cac"/></condition>
    </goal>
    <goal name="Report">
      <dependency ref="Classify"/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)"),
            "");
}

TEST(AchievabilityTest, FixedPointOverHandBuiltPlan) {
  PlanMaker maker;
  GoalIndex root = maker.Goal("Mission");
  GoalIndex a = maker.Goal("A", root);
  GoalIndex f = maker.Goal("F", root);
  GoalIndex b = maker.Goal("B", root);
  GoalIndex c = maker.Goal("C", b);
  maker[f].floating = true;
  maker.Depend(a, f);  // never: F is floating
  maker.Depend(b, root);
  Plan plan = maker.Finish();
  LintContext context(plan);
  const Achievability& reach = context.achievability();
  EXPECT_TRUE(reach.CanBeReady(root));
  EXPECT_FALSE(reach.CanComplete(root));
  EXPECT_FALSE(reach.CanBeReady(a));
  EXPECT_TRUE(reach.CanBeReady(f));
  EXPECT_FALSE(reach.CanComplete(f));
  EXPECT_FALSE(reach.CanBeReady(b));
  EXPECT_FALSE(reach.CanBeReady(c));
}

TEST(AchievabilityTest, LongReasonChainIsTrimmedButKeepsTheCause) {
  PlanMaker maker;
  GoalIndex root = maker.Goal("Mission");
  std::vector<GoalIndex> chain;
  for (int i = 0; i < 50; ++i) {
    chain.push_back(maker.Goal(fmt::format("S{}", i), root));
  }
  GoalIndex f = maker.Goal("F", root);
  maker[f].floating = true;
  for (int i = 0; i + 1 < 50; ++i) maker.Depend(chain[i], chain[i + 1]);
  maker.Depend(chain[49], f);
  Plan plan = maker.Finish();
  testing::LintRun run = RunLint(plan);
  ASSERT_FALSE(run.diagnostics.empty());
  const Diagnostic& d = run.diagnostics[0];
  EXPECT_EQ(d.message, "the mission can never complete");
  ASSERT_EQ(d.notes.size(), 24u);
  EXPECT_EQ(d.notes[0].message,
            "'Mission' completes only when its sub-goal 'S0' does");
  EXPECT_EQ(d.notes[20].message, "... 29 more steps ...");
  EXPECT_EQ(d.notes[23].message,
            "'F' is floating, and floating goals never complete");
}

}  // namespace
}  // namespace biimaps::lint
