// SPDX-License-Identifier: Apache-2.0
#include "compiler/diagnostic.h"

#include <gtest/gtest.h>

#include <set>
#include <string_view>
#include <vector>

namespace biimaps {
namespace {

TEST(DiagnosticTableTest, CodesAreUniqueAndNamed) {
  auto rules = AllRules();
  ASSERT_FALSE(rules.empty());
  for (const Rule& rule : rules) {
    EXPECT_FALSE(rule.slug.empty());
    EXPECT_FALSE(rule.summary.empty());
    EXPECT_EQ(ParseCode(CodeName(rule.code)), rule.code);
    EXPECT_EQ(ParseCode(rule.slug), rule.code);
    EXPECT_EQ(&RuleOf(rule.code), &rule);
  }
  EXPECT_EQ(CodeName(Code::kDuplicateGoalName), "BIM101");
  EXPECT_EQ(ParseCode("bim101"), Code::kDuplicateGoalName);
  EXPECT_EQ(ParseCode("BIM999"), std::nullopt);
}

// The phase column partitions the table, and every phase has codes.
TEST(DiagnosticTableTest, EveryCodeHasOnePhase) {
  size_t total = 0;
  std::set<std::string_view> names;
  for (Phase phase : kAllPhases) {
    EXPECT_TRUE(names.insert(PhaseName(phase)).second) << PhaseName(phase);
    const std::vector<Code> codes = CodesOf(phase);
    EXPECT_FALSE(codes.empty()) << PhaseName(phase);
    for (Code code : codes) EXPECT_EQ(RuleOf(code).phase, phase);
    total += codes.size();
  }
  EXPECT_EQ(total, AllRules().size());
  EXPECT_EQ(RuleOf(Code::kSchemaViolation).phase, Phase::kDocument);
  EXPECT_EQ(RuleOf(Code::kUnknownGoal).phase, Phase::kNames);
  EXPECT_EQ(RuleOf(Code::kLockOnLeaf).phase, Phase::kLint);
  EXPECT_EQ(CodesOf(Phase::kDeep), std::vector<Code>{Code::kLockDeadlock});
  EXPECT_EQ(RuleOf(Code::kChecksumMismatch).phase, Phase::kBinary);
  EXPECT_EQ(RuleOf(Code::kUnknownScriptGoal).phase, Phase::kScript);
}

TEST(DiagnosticTableTest, MakeDiagnosticUsesTheTable) {
  Diagnostic d = MakeDiagnostic<Code::kDuplicateGoalName>(
      "p.xml", SourceLoc{3, 4}, "Leg 1");
  EXPECT_EQ(d.message, "duplicate goal name 'Leg 1'");
  EXPECT_EQ(d.severity, Severity::kError);
  Diagnostic w =
      MakeDiagnostic<Code::kUnusedDefinition>("p.xml", SourceLoc{}, "x");
  EXPECT_EQ(w.severity, Severity::kWarning);
}

TEST(DiagnosticTableTest, SortIsByFileLocationCode) {
  std::vector<Diagnostic> ds = {
      MakeDiagnostic<Code::kUnknownGoal>("b.xml", SourceLoc{1, 1}, "x"),
      MakeDiagnostic<Code::kUnknownGoal>("a.xml", SourceLoc{2, 1}, "x"),
      MakeDiagnostic<Code::kDuplicateGoalName>("a.xml", SourceLoc{2, 1}, "x"),
      MakeDiagnostic<Code::kUnknownGoal>("a.xml", SourceLoc{1, 9}, "x"),
  };
  SortDiagnostics(ds);
  EXPECT_EQ(ds[0].loc, (SourceLoc{1, 9}));
  EXPECT_EQ(ds[1].code, Code::kDuplicateGoalName);
  EXPECT_EQ(ds[2].code, Code::kUnknownGoal);
  EXPECT_EQ(ds[3].file, "b.xml");
}

TEST(DiagnosticTableTest, ErrorCounterPassesThrough) {
  DiagnosticList list;
  ErrorCounter counter(list);
  counter.Report(
      MakeDiagnostic<Code::kUnusedDefinition>("p", SourceLoc{}, "x"));
  counter.Report(MakeDiagnostic<Code::kUnknownGoal>("p", SourceLoc{}, "x"));
  EXPECT_EQ(counter.errors(), 1u);
  EXPECT_EQ(list.items().size(), 2u);
  EXPECT_EQ(list.Count(Severity::kWarning), 1u);
}

}  // namespace
}  // namespace biimaps
