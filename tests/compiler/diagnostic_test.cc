#include "compiler/diagnostic.h"

#include <gtest/gtest.h>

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
