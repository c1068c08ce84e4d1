// SPDX-License-Identifier: Apache-2.0
// Floating goals: BIM401, BIM403, BIM404, BIM405.
#include <gtest/gtest.h>

#include "tests/lint/lint_test_util.h"

namespace biimaps::lint {
namespace {

using testing::LintText;

std::string PlanText(std::string_view goals) {
  return fmt::format(R"(<plan name="P" format="1">
  <world>
    <variable name="leak" type="bool" source="leak-detector"/>
    <variable name="battery" type="number" min="0" max="100" source="power"/>
    <variable name="tide" type="number"/>
  </world>
  <goal name="Mission">{}
  </goal>
</plan>)",
                     goals);
}

TEST(FloatingRulesTest, FloatingGoalWithoutConstraint) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Work"><operation><surface/></operation></goal>
    <goal name="Always" floating="true" priority="10">
      <operation><surface/></operation>
    </goal>)"),
                     Code::kFloatingWithoutConstraint),
            "9:5: error: floating goal 'Always' has no constraint [BIM401]\n"
            "  help: add a constraint that says when 'Always' is needed, or "
            "remove floating=\"true\"\n");
}

TEST(FloatingRulesTest, FloatingGoalWithACondition) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Work"><operation><surface/></operation></goal>
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <condition><completed ref="this"/></condition>
      <operation><surface/></operation>
    </goal>)"),
                     Code::kFloatingHasCondition),
            "11:18: warning: floating goal 'Leak' has a condition, which is "
            "ignored [BIM405]\n"
            "  help: remove the condition: a floating goal runs while its "
            "constraint holds, and never completes\n");
}

TEST(FloatingRulesTest, FloatingGoalReadingAnUnpublishedVariable) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Work"><operation><surface/></operation></goal>
    <goal name="Low Tide" floating="true" priority="10">
      <constraint><and><var name="tide" op="lt" value="1"/><var name="tide" op="gt" value="0"/></and></constraint>
      <operation><surface/></operation>
    </goal>)"),
                     Code::kFloatingUnpublished),
            "10:24: error: floating goal 'Low Tide' reads 'tide', which no "
            "module publishes [BIM403]\n"
            "  5:5: note: 'tide' is declared without a source, so it never "
            "changes\n"
            "  help: name the module that publishes 'tide' with "
            "source=\"...\" on its declaration\n");
}

TEST(FloatingRulesTest, FloatingGoalWhoseParentCanNeverBeReady) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Gate">
      <dependency ref="Never"/>
      <goal name="Inside"><operation><surface/></operation></goal>
      <goal name="Leak" floating="true" priority="10">
        <constraint><var name="leak" op="eq" value="true"/></constraint>
        <operation><surface/></operation>
      </goal>
    </goal>
    <goal name="Never" floating="true" priority="10">
      <constraint><var name="battery" op="lt" value="5"/></constraint>
      <operation><surface/></operation>
    </goal>)"),
                     Code::kFloatingUnpublished),
            "11:7: error: floating goal 'Leak' can never run: its parent "
            "'Gate' can never be ready [BIM403]\n"
            "  9:19: note: 'Gate' depends on 'Never'\n"
            "  16:5: note: 'Never' is floating, and floating goals never "
            "complete\n"
            "  help: move 'Leak' under a goal that can be ready\n");
}

TEST(FloatingRulesTest, FloatingGoalWhoseParentCompletesAtOnce) {
  // 'Handlers' has only floating sub-goals: its default condition (all
  // non-floating sub-goals complete) holds at once.
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Work"><operation><surface/></operation></goal>
    <goal name="Handlers">
      <goal name="Leak" floating="true" priority="10">
        <constraint><var name="leak" op="eq" value="true"/></constraint>
        <operation><surface/></operation>
      </goal>
    </goal>)"),
                     Code::kFloatingUnpublished),
            "10:7: error: floating goal 'Leak' can never run: 'Handlers' "
            "completes as soon as it is ready [BIM403]\n"
            "  9:5: note: no sub-goal of 'Handlers' counts toward its "
            "completion: floating goals do not\n"
            "  help: give 'Handlers' work that keeps it current, or move "
            "'Leak' under a goal that does\n");
}

TEST(FloatingRulesTest, FloatingGoalShadowedByHigherPriorityWork) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Urgent Survey" priority="8"><operation><surface/></operation></goal>
    <goal name="Leak" floating="true" priority="6">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <operation><surface/></operation>
    </goal>)"),
                     Code::kFloatingShadowed),
            "9:5: warning: floating goal 'Leak' (priority 6) is shadowed by "
            "'Urgent Survey' (priority 8) [BIM404]\n"
            "  8:5: note: 'Urgent Survey' can be ready at the same time and is "
            "selected first\n"
            "  help: raise the priority of 'Leak' to 9 or more\n");
}

TEST(FloatingRulesTest, HigherPriorityGoalThatCannotBeReadyAtTheSameTime) {
  // 'Charge' needs a full battery and 'Low Battery' an empty one: they
  // are never ready together, so the handler is not shadowed.
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Charge" priority="9">
      <constraint><var name="battery" op="gt" value="90"/></constraint>
      <operation><surface/></operation>
    </goal>
    <goal name="Low Battery" floating="true" priority="7">
      <constraint><var name="battery" op="lt" value="20"/></constraint>
      <operation><surface/></operation>
    </goal>)"),
                     Code::kFloatingShadowed),
            "");
}

TEST(FloatingRulesTest, TargetTemplatePriorityCounts) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <world><variable name="leak" type="bool" source="leak-detector"/></world>
  <targets priority="10">
    <goal name="Target"><operation><inspect/></operation></goal>
  </targets>
  <goal name="Mission">
    <goal name="Work"><operation><sidescan/></operation></goal>
    <goal name="Leak" floating="true" priority="9">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)",
                     Code::kFloatingShadowed),
            "8:5: warning: floating goal 'Leak' (priority 9) is shadowed by "
            "'Target' (priority 10) [BIM404]\n"
            "  4:5: note: 'Target' can be ready at the same time and is "
            "selected first\n"
            "  help: give 'Leak' priority 10 and lower that of 'Target'\n");
}

TEST(FloatingRulesTest, ParentPrioritiesShadowAHandler) {
  // The leaves' own priorities favour the handler (9 against 5), but the
  // survey's parent outranks the handlers' parent, and priorities compare
  // along the path from the root.
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Survey" priority="8">
      <goal name="Leg"><operation><surface/></operation></goal>
    </goal>
    <goal name="Handlers" priority="3">
      <goal name="Low Battery" floating="true" priority="9">
        <constraint><var name="battery" op="lt" value="15"/></constraint>
        <operation><surface/></operation>
      </goal>
      <goal name="Check"><operation><surface/></operation></goal>
    </goal>)"),
                     Code::kFloatingShadowed),
            "12:7: warning: floating goal 'Low Battery' (priority 9) is "
            "shadowed by 'Leg' (priority 5) [BIM404]\n"
            "  9:7: note: 'Leg' can be ready at the same time and is selected "
            "first\n"
            "  8:5: note: priorities compare along the path from the root: "
            "'Survey' (priority 8, above 'Leg') outranks 'Handlers' "
            "(priority 3, above 'Low Battery')\n"
            "  help: raise the priority of 'Handlers' to 9 or more\n");
}

TEST(FloatingRulesTest, ParentPrioritiesProtectAHandler) {
  // The other way round: the handler's parent outranks the survey's, so
  // the survey leaf's own priority 10 does not shadow it.
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Survey" priority="3">
      <goal name="Leg" priority="10"><operation><surface/></operation></goal>
    </goal>
    <goal name="Handlers" priority="8">
      <goal name="Low Battery" floating="true" priority="6">
        <constraint><var name="battery" op="lt" value="15"/></constraint>
        <operation><surface/></operation>
      </goal>
      <goal name="Check"><operation><surface/></operation></goal>
    </goal>)"),
                     Code::kFloatingShadowed),
            "");
}

TEST(FloatingRulesTest, WellFormedHandlerIsClean) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Work"><operation><surface/></operation></goal>
    <goal name="Leak" floating="true" priority="10">
      <constraint><var name="leak" op="eq" value="true"/></constraint>
      <operation><surface/></operation>
    </goal>)")),
            "");
}

}  // namespace
}  // namespace biimaps::lint
