// SPDX-License-Identifier: Apache-2.0
// Cycles of the wait graph (BIM201, BIM202) and dependencies on lineage
// (BIM204).
#include "lint/cycle_check.h"

#include <gtest/gtest.h>

#include "lint/check.h"
#include "lint/dependency_graph.h"
#include "tests/lint/lint_test_util.h"

namespace biimaps::lint {
namespace {

using testing::LintText;
using testing::PlanMaker;
using testing::RunLint;

TEST(CycleCheckTest, TwoGoalsWaitingOnEachOtherDeadlock) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="A">
      <dependency ref="B"/>
      <operation><surface/></operation>
    </goal>
    <goal name="B">
      <dependency ref="A"/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)",
                     Code::kDeadlockCycle),
            "4:19: error: dependency cycle: 'A' -> 'B' -> 'A' [BIM201]\n"
            "  4:19: note: 'A' depends on 'B'\n"
            "  8:19: note: 'B' depends on 'A'\n"
            "  help: remove or change one of the dependencies on the cycle\n");
}

TEST(CycleCheckTest, CycleBrokenByAnOrIsOnlyAWarning) {
  // A naive cycle check calls this a deadlock: 'C' waits on 'D' and 'D' on
  // 'C', but 'C' may also start once 'E' is complete.
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="C">
      <dependency><or><completed ref="D"/><completed ref="E"/></or></dependency>
      <operation><surface/></operation>
    </goal>
    <goal name="D">
      <dependency ref="C"/>
      <operation><surface/></operation>
    </goal>
    <goal name="E">
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)"),
            "4:23: warning: dependency cycle that only an alternative breaks: "
            "'C' -> 'D' -> 'C' [BIM202]\n"
            "  4:23: note: 'C' depends on 'D'\n"
            "  8:19: note: 'D' depends on 'C'\n"
            "  4:19: note: this 'or' can hold through 'E', outside the cycle\n"
            "  help: the cycle holds until the alternative completes; remove "
            "the dependency that closes it unless that wait is intended\n");
}

TEST(CycleCheckTest, AtLeastWithOneWayOutBreaksTheCycle) {
  EXPECT_EQ(
      LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="C">
      <dependency><atleast n="1"><completed ref="D"/><completed ref="E"/></atleast></dependency>
      <operation><surface/></operation>
    </goal>
    <goal name="D">
      <dependency ref="C"/>
      <operation><surface/></operation>
    </goal>
    <goal name="E"><operation><surface/></operation></goal>
  </goal>
</plan>)",
               Code::kBreakableCycle),
      "4:34: warning: dependency cycle that only an alternative breaks: "
      "'C' -> 'D' -> 'C' [BIM202]\n"
      "  4:34: note: 'C' depends on 'D'\n"
      "  8:19: note: 'D' depends on 'C'\n"
      "  4:19: note: this 'atleast' can hold through 'E', outside the cycle\n"
      "  help: the cycle holds until the alternative completes; remove "
      "the dependency that closes it unless that wait is intended\n");
}

TEST(CycleCheckTest, OrWhoseEveryAlternativeIsOnTheCycleDeadlocks) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="C">
      <dependency><or><completed ref="D"/><completed ref="E"/></or></dependency>
      <operation><surface/></operation>
    </goal>
    <goal name="D">
      <dependency ref="C"/>
      <operation><surface/></operation>
    </goal>
    <goal name="E">
      <dependency ref="D"/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)",
                     Code::kDeadlockCycle),
            "4:23: error: dependency cycle: 'C' -> 'D' -> 'C' [BIM201]\n"
            "  4:23: note: 'C' depends on 'D'\n"
            "  8:19: note: 'D' depends on 'C'\n"
            "  help: remove or change one of the dependencies on the cycle\n");
}

TEST(CycleCheckTest, AtLeastNeedingTheCycleDeadlocks) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="C">
      <dependency><atleast n="2"><completed ref="D"/><completed ref="E"/></atleast></dependency>
      <operation><surface/></operation>
    </goal>
    <goal name="D">
      <dependency ref="C"/>
      <operation><surface/></operation>
    </goal>
    <goal name="E">
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)",
                     Code::kDeadlockCycle),
            "4:34: error: dependency cycle: 'C' -> 'D' -> 'C' [BIM201]\n"
            "  4:34: note: 'C' depends on 'D'\n"
            "  8:19: note: 'D' depends on 'C'\n"
            "  help: remove or change one of the dependencies on the cycle\n");
}

TEST(CycleCheckTest, SubGoalWaitsOnItsParentsDependencies) {
  // 'X' can be ready only when the dependencies of its parent 'P' hold;
  // 'P' depends on 'Y', which depends on 'X'.
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="P">
      <dependency ref="Y"/>
      <goal name="X">
        <operation><surface/></operation>
      </goal>
    </goal>
    <goal name="Y">
      <dependency ref="X"/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)",
                     Code::kDeadlockCycle),
            "4:19: error: dependency cycle: 'P' -> 'Y' -> 'X' -> 'P' [BIM201]\n"
            "  4:19: note: 'P' depends on 'Y'\n"
            "  10:19: note: 'Y' depends on 'X'\n"
            "  5:7: note: 'X' can be ready only when its parent 'P' is\n"
            "  help: remove or change one of the dependencies on the cycle\n");
}

TEST(CycleCheckTest, ParentCompletionWaitsOnItsCondition) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="P">
      <condition><completed ref="X"/></condition>
      <goal name="X">
        <dependency ref="Y"/>
        <operation><surface/></operation>
      </goal>
    </goal>
    <goal name="Y">
      <dependency ref="P"/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)",
                     Code::kDeadlockCycle),
            "4:18: error: dependency cycle: 'P' -> 'X' -> 'Y' -> 'P' [BIM201]\n"
            "  4:18: note: 'P' completes only when 'X' does\n"
            "  6:21: note: 'X' depends on 'Y'\n"
            "  11:19: note: 'Y' depends on 'P'\n"
            "  help: remove or change one of the dependencies on the cycle\n");
}

TEST(CycleCheckTest, SelfDependencyIsACycle) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="A">
      <dependency ref="A"/>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)",
                     Code::kDeadlockCycle),
            "4:19: error: dependency cycle: 'A' -> 'A' [BIM201]\n"
            "  4:19: note: 'A' depends on 'A'\n"
            "  help: remove or change one of the dependencies on the cycle\n");
}

TEST(CycleCheckTest, DependencyOnAncestorIsBim204NotACycle) {
  EXPECT_EQ(
      LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="Group">
      <goal name="Inner">
        <dependency ref="Group"/>
        <operation><surface/></operation>
      </goal>
    </goal>
  </goal>
</plan>)"),
      "2:3: error: the mission can never complete [BIM203]\n"
      "  3:5: note: 'Mission' completes only when its sub-goal 'Group' "
      "does\n"
      "  4:7: note: 'Group' completes only when its sub-goal 'Inner' "
      "does\n"
      "  5:21: note: 'Inner' depends on 'Group'\n"
      "  3:5: note: 'Group' waits on itself\n"
      "  help: give the last goal in the notes a way to complete, or make "
      "it one alternative of an 'or'\n"
      "5:21: error: 'Inner' depends on its own ancestor 'Group' [BIM204]\n"
      "  3:5: note: 'Group' completes only after its sub-goals, and "
      "'Inner' is one of them\n"
      "  help: remove the dependency, or move 'Inner' out of 'Group'\n");
}

TEST(CycleCheckTest, DependencyOnDescendant) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="Group">
      <dependency ref="Inner"/>
      <goal name="Inner">
        <operation><surface/></operation>
      </goal>
    </goal>
  </goal>
</plan>)",
                     Code::kDependsOnLineage),
            "4:19: error: 'Group' depends on its own descendant 'Inner' "
            "[BIM204]\n"
            "  5:7: note: 'Inner' can be ready only when the dependencies of "
            "'Group' hold\n"
            "  help: name 'Inner' in the condition of 'Group' instead of its "
            "dependencies\n");
}

TEST(CycleCheckTest, AcyclicDependenciesAreClean) {
  EXPECT_EQ(LintText(R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="A"><operation><surface/></operation></goal>
    <goal name="B">
      <dependency ref="A"/>
      <operation><surface/></operation>
    </goal>
    <goal name="C">
      <dependency><and><completed ref="A"/><completed ref="B"/></and></dependency>
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)"),
            "");
}

TEST(CycleCheckTest, LongCycleIsAbbreviatedInMessageAndNotes) {
  PlanMaker maker;
  GoalIndex root = maker.Goal("Mission");
  constexpr int kRing = 40;
  std::vector<GoalIndex> ring;
  for (int i = 0; i < kRing; ++i) {
    ring.push_back(maker.Goal(fmt::format("G{}", i), root));
  }
  for (int i = 0; i < kRing; ++i) maker.Depend(ring[i], ring[(i + 1) % kRing]);
  Plan plan = maker.Finish();
  testing::LintRun run = RunLint(plan, {{Code::kNeverCompletes}});
  ASSERT_EQ(run.diagnostics.size(), 1u);
  const Diagnostic& d = run.diagnostics[0];
  EXPECT_EQ(d.message,
            "dependency cycle: 'G0' -> 'G1' -> 'G2' -> ... -> 'G0' (40 steps)");
  ASSERT_EQ(d.notes.size(), 24u);
  EXPECT_EQ(d.notes[0].message, "'G0' depends on 'G1'");
  EXPECT_EQ(d.notes[19].message, "'G19' depends on 'G20'");
  EXPECT_EQ(d.notes[20].message, "... 17 more steps ...");
  EXPECT_EQ(d.notes[21].message, "'G37' depends on 'G38'");
  EXPECT_EQ(d.notes[23].message, "'G39' depends on 'G0'");
}

TEST(CycleAnalysisTest, MarksGoalsOfDeadlocksOnly) {
  PlanMaker maker;
  GoalIndex root = maker.Goal("Mission");
  GoalIndex a = maker.Goal("A", root);
  GoalIndex b = maker.Goal("B", root);
  GoalIndex c = maker.Goal("C", root);
  maker.Depend(a, b);
  maker.Depend(b, a);
  Plan plan = maker.Finish();
  LintContext context(plan);
  const CycleAnalysis& cycles = context.cycles();
  ASSERT_EQ(cycles.cycles.size(), 1u);
  EXPECT_TRUE(cycles.cycles[0].deadlocks);
  EXPECT_EQ(cycles.in_deadlock[a], 1);
  EXPECT_EQ(cycles.in_deadlock[b], 1);
  EXPECT_EQ(cycles.in_deadlock[c], 0);
  EXPECT_EQ(cycles.in_deadlock[root], 0);
}

}  // namespace
}  // namespace biimaps::lint
