// SPDX-License-Identifier: Apache-2.0
// Lock rules: BIM301-BIM304.
#include <gtest/gtest.h>

#include "tests/lint/lint_test_util.h"

namespace biimaps::lint {
namespace {

using testing::LintText;

TEST(LockRulesTest, LockOnALeafHasNoEffect) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="Leg" execution-lock="true" completion-lock="true">
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)"),
            "3:5: warning: execution-lock on leaf goal 'Leg' has no effect "
            "[BIM301]\n"
            "  help: remove execution-lock, or put it on the goal whose "
            "sub-goals must be kept together\n"
            "3:5: warning: completion-lock on leaf goal 'Leg' has no effect "
            "[BIM301]\n"
            "  help: remove completion-lock, or put it on the goal whose "
            "sub-goals must be kept together\n");
}

TEST(LockRulesTest, CompletionLockedGoalWaitingOutside) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="Calibrate"><operation><surface/></operation></goal>
    <goal name="Charts"><operation><surface/></operation></goal>
    <goal name="Search" completion-lock="true">
      <dependency ref="Charts"/>
      <goal name="Leg 1">
        <dependency ref="Calibrate"/>
        <operation><surface/></operation>
      </goal>
      <goal name="Leg 2">
        <dependency><and><completed ref="Leg 1"/><completed ref="Charts"/></and></dependency>
        <operation><surface/></operation>
      </goal>
    </goal>
  </goal>
</plan>)"),
            "8:21: warning: 'Leg 1' inside completion-locked 'Search' waits on "
            "'Calibrate', which is outside it [BIM302]\n"
            "  5:5: note: 'Search' is completion-locked: a vehicle that starts "
            "a goal inside it takes only goals inside it until it is "
            "complete\n"
            "  3:5: note: 'Calibrate' is outside 'Search'\n"
            "  help: make 'Search' depend on 'Calibrate' as well, or move "
            "'Calibrate' inside 'Search'\n");
}

TEST(LockRulesTest, FloatingGoalsAreExemptFromCompletionLocks) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <world><variable name="leak" type="bool" source="leak-detector"/></world>
  <goal name="Mission">
    <goal name="Calibrate"><operation><surface/></operation></goal>
    <goal name="Search" completion-lock="true">
      <goal name="Leg 1"><operation><surface/></operation></goal>
      <goal name="Leak" floating="true" priority="10">
        <dependency ref="Calibrate"/>
        <constraint><var name="leak" op="eq" value="true"/></constraint>
        <operation><surface/></operation>
      </goal>
    </goal>
  </goal>
</plan>)"),
            "");
}

TEST(LockRulesTest, FloatingGoalInsideAnExecutionLock) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <world><variable name="leak" type="bool" source="leak-detector"/></world>
  <goal name="Mission">
    <goal name="Search" execution-lock="true">
      <goal name="Leg 1"><operation><surface/></operation></goal>
      <goal name="Leak" floating="true" priority="10">
        <constraint><var name="leak" op="eq" value="true"/></constraint>
        <operation><surface/></operation>
      </goal>
    </goal>
  </goal>
</plan>)"),
            "6:7: warning: floating goal 'Leak' is inside execution-locked "
            "goal 'Search' [BIM303]\n"
            "  4:5: note: while one vehicle works inside 'Search', the other "
            "vehicles cannot take 'Leak'\n"
            "  help: move 'Leak' out of 'Search', for example directly under "
            "the root goal\n");
}

TEST(LockRulesTest, RepeatedExecutionLock) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="Search" execution-lock="true">
      <goal name="Box" execution-lock="true" completion-lock="true">
        <goal name="Leg 1"><operation><surface/></operation></goal>
        <goal name="Leg 2"><operation><surface/></operation></goal>
      </goal>
    </goal>
  </goal>
</plan>)"),
            "4:7: note: execution-lock on 'Box' repeats the one on its "
            "ancestor 'Search' [BIM304]\n"
            "  3:5: note: 'Search' is execution-locked here, which already "
            "locks everything inside it\n"
            "  help: remove execution-lock from 'Box'\n");
}

TEST(LockRulesTest, NestedCompletionLocksAreNotRepeats) {
  // An inner completion lock makes a vehicle finish 'Box' before other
  // parts of 'Search': not the same as the outer one.
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="Search" completion-lock="true">
      <goal name="Box" completion-lock="true">
        <goal name="Leg 1"><operation><surface/></operation></goal>
        <goal name="Leg 2"><operation><surface/></operation></goal>
      </goal>
      <goal name="Leg 3"><operation><surface/></operation></goal>
    </goal>
  </goal>
</plan>)"),
            "");
}

}  // namespace
}  // namespace biimaps::lint
