// SPDX-License-Identifier: Apache-2.0
// The lint framework: the registry of checks, suppression, --disable,
// determinism, and the example plans.
#include "lint/linter.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <vector>

#include "lint/check.h"
#include "lint/filter.h"
#include "tests/lint/lint_test_util.h"

namespace biimaps::lint {
namespace {

using testing::ParseOk;
using testing::RunLint;

constexpr std::string_view kLockedLeaves = R"(<plan name="P" format="1">
  <goal name="Mission" suppress="BIM301">
    <goal name="Quiet" execution-lock="true" suppress="BIM301 BIM207">
      <operation><surface/></operation>
    </goal>
    <goal name="Loud" execution-lock="true">
      <operation><surface/></operation>
    </goal>
  </goal>
</plan>)";

TEST(LinterTest, SuppressedFindingsAreCountedNotReported) {
  testing::LintRun run = RunLint(ParseOk(kLockedLeaves));
  // Mission's suppress covers Mission only, not its sub-goals.
  EXPECT_EQ(run.Text(),
            "6:5: warning: execution-lock on leaf goal 'Loud' has no effect "
            "[BIM301]\n"
            "  help: remove execution-lock, or put it on the goal whose "
            "sub-goals must be kept together\n");
  EXPECT_EQ(run.summary.suppressed, 1u);
}

TEST(LinterTest, DisabledCodesAreNeitherReportedNorCounted) {
  testing::LintRun run =
      RunLint(ParseOk(kLockedLeaves), LintOptions{{Code::kLockOnLeaf}});
  EXPECT_EQ(run.Text(), "");
  EXPECT_EQ(run.summary.suppressed, 0u);
}

// The one filter (lint/filter.h), as the Reporter and the lint pipeline
// use it.
TEST(LintFilterTest, DisabledDropsSuppressedCountsTheRestReports) {
  const Plan plan = ParseOk(kLockedLeaves);
  const std::vector<Code> disabled = {Code::kUnneededSubgoal};
  const Filter filter(disabled);
  const GoalIndex mission = 0;
  const GoalIndex quiet = 1;
  const GoalIndex loud = 2;
  ASSERT_EQ(plan.goals[mission].name, "Mission");
  ASSERT_EQ(plan.goals[quiet].name, "Quiet");
  ASSERT_EQ(plan.goals[loud].name, "Loud");
  using Verdict = Filter::Verdict;
  EXPECT_EQ(filter.Judge(plan, quiet, Code::kUnneededSubgoal), Verdict::kDrop);
  EXPECT_EQ(filter.Judge(plan, quiet, Code::kLockOnLeaf), Verdict::kSuppress);
  EXPECT_EQ(filter.Judge(plan, mission, Code::kLockOnLeaf), Verdict::kSuppress);
  EXPECT_EQ(filter.Judge(plan, loud, Code::kLockOnLeaf), Verdict::kReport);
  EXPECT_EQ(filter.Judge(plan, kNone, Code::kLockOnLeaf), Verdict::kReport);
  EXPECT_TRUE(filter.Disabled(Code::kUnneededSubgoal));
  EXPECT_FALSE(filter.Disabled(Code::kLockOnLeaf));
}

TEST(LintFilterTest, APhaseIsDisabledWhenAllItsCodesAre) {
  const std::vector<Code> none;
  EXPECT_FALSE(Filter(none).DisablesPhase(Phase::kDeep));
  const std::vector<Code> deep = CodesOf(Phase::kDeep);
  EXPECT_TRUE(Filter(deep).DisablesPhase(Phase::kDeep));
  EXPECT_FALSE(Filter(deep).DisablesPhase(Phase::kLint));
  const std::vector<Code> one_lint_code = {Code::kLockOnLeaf};
  EXPECT_FALSE(Filter(one_lint_code).DisablesPhase(Phase::kLint));
}

TEST(LintFilterTest, DropDisabledForwardsTheRest) {
  const std::vector<Code> disabled = {Code::kUnknownGoal};
  const Filter filter(disabled);
  DiagnosticList kept;
  DropDisabled drop(filter, kept);
  drop.Report(
      MakeDiagnostic<Code::kUnknownGoal>("p.xml", SourceLoc{1, 1}, "X"));
  drop.Report(
      MakeDiagnostic<Code::kDuplicateGoalName>("p.xml", SourceLoc{2, 1}, "Y"));
  ASSERT_EQ(kept.items().size(), 1u);
  EXPECT_EQ(kept.items()[0].code, Code::kDuplicateGoalName);
}

TEST(LinterTest, EveryLintCodeBelongsToExactlyOneCheck) {
  std::set<Code> seen;
  std::set<std::string_view> names;
  for (const Check& check : AllChecks()) {
    EXPECT_TRUE(names.insert(check.name).second) << check.name;
    for (Code code : check.codes) {
      EXPECT_TRUE(seen.insert(code).second) << CodeName(code);
    }
  }
  // The codes of phase "lint" in diagnostics.def (BIM305, a lint-range
  // number, is the deep check's phase).
  const std::vector<Code> lint_codes = CodesOf(Phase::kLint);
  EXPECT_EQ(seen, std::set<Code>(lint_codes.begin(), lint_codes.end()));
}

TEST(LinterTest, OutputIsDeterministic) {
  constexpr std::string_view kBusy = R"(<plan name="P" format="1">
  <goal name="Mission">
    <goal name="A"><dependency ref="B"/><operation><surface/></operation></goal>
    <goal name="B"><dependency ref="A"/><operation><surface/></operation></goal>
    <goal name="C" completion-lock="true"><goal name="D"/></goal>
  </goal>
</plan>)";
  Plan plan = ParseOk(kBusy);
  std::string first = RunLint(plan).Text();
  EXPECT_FALSE(first.empty());
  for (int i = 0; i < 3; ++i) EXPECT_EQ(RunLint(plan).Text(), first);
}

TEST(LinterTest, ExamplePlansLintClean) {
  namespace fs = std::filesystem;
  size_t plans = 0;
  for (const auto& entry : fs::directory_iterator("plans")) {
    if (entry.path().extension() != ".xml") continue;
    ++plans;
    DiagnosticList front_end;
    LoadResult loaded = schema::LoadPlan(entry.path().string(), front_end);
    ASSERT_TRUE(loaded.plan.has_value()) << entry.path();
    ASSERT_FALSE(front_end.HasErrors()) << entry.path();
    EXPECT_EQ(RunLint(*loaded.plan).Text(), "") << entry.path();
  }
  EXPECT_GE(plans, 4u);
}

TEST(LinterTest, EmptyPlanIsHarmless) {
  Plan plan;
  EXPECT_EQ(RunLint(plan).Text(), "");
}

}  // namespace
}  // namespace biimaps::lint
