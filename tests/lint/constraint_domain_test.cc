// SPDX-License-Identifier: Apache-2.0
// Constraint domains and the rules on them (BIM209, BIM402).
#include "lint/constraint_domain.h"

#include <gtest/gtest.h>

#include "tests/lint/lint_test_util.h"

namespace biimaps::lint {
namespace {

using testing::LintText;
using testing::ParseOk;

// A plan whose goal 'G' has the constraints `constraints`, over a number
// variable x (declared min 0, max 100) and a bool variable b.
Plan PlanWith(std::string_view constraints) {
  return ParseOk(fmt::format(R"(<plan name="P" format="1">
  <world>
    <variable name="x" type="number" min="0" max="100" source="s"/>
    <variable name="b" type="bool" source="s"/>
  </world>
  <goal name="G">{}<operation><surface/></operation></goal>
</plan>)",
                             constraints));
}

bool Possible(std::string_view constraints, bool use_ranges = true) {
  Plan plan = PlanWith(constraints);
  return !OwnDomain(plan, 0, use_ranges).Never();
}

TEST(ConstraintDomainTest, IntervalEndsAreOpenOrClosed) {
  EXPECT_FALSE(Possible(
      R"(<constraint><and><var name="x" op="lt" value="5"/><var name="x" op="ge" value="5"/></and></constraint>)"));
  EXPECT_TRUE(Possible(
      R"(<constraint><and><var name="x" op="le" value="5"/><var name="x" op="ge" value="5"/></and></constraint>)"));
  EXPECT_TRUE(Possible(
      R"(<constraint><and><var name="x" op="gt" value="5"/><var name="x" op="lt" value="5.001"/></and></constraint>)"));
}

TEST(ConstraintDomainTest, NotEqualRemovesOnePoint) {
  EXPECT_FALSE(Possible(
      R"(<constraint><var name="x" op="ne" value="5"/></constraint><constraint><var name="x" op="eq" value="5"/></constraint>)"));
  EXPECT_TRUE(Possible(
      R"(<constraint><var name="x" op="ne" value="5"/></constraint><constraint><var name="x" op="ge" value="5"/></constraint>)"));
  EXPECT_FALSE(Possible(
      R"(<constraint><var name="x" op="ne" value="5"/></constraint><constraint><var name="x" op="ge" value="5"/></constraint><constraint><var name="x" op="le" value="5"/></constraint>)"));
}

TEST(ConstraintDomainTest, NegationsArePushedDown) {
  EXPECT_FALSE(Possible(
      R"(<constraint><not><var name="x" op="gt" value="5"/></not></constraint><constraint><var name="x" op="gt" value="6"/></constraint>)"));
  EXPECT_FALSE(Possible(
      R"(<constraint><not><or><var name="x" op="lt" value="3"/><var name="x" op="gt" value="4"/></or></not></constraint><constraint><var name="x" op="eq" value="10"/></constraint>)"));
  EXPECT_TRUE(Possible(
      R"(<constraint><not><and><var name="x" op="gt" value="1"/><var name="x" op="lt" value="3"/></and></not></constraint><constraint><var name="x" op="ge" value="3"/></constraint>)"));
  EXPECT_FALSE(Possible(
      R"(<constraint><not><not><var name="x" op="gt" value="50"/></not></not></constraint><constraint><var name="x" op="lt" value="50"/></constraint>)"));
}

TEST(ConstraintDomainTest, OrIsPossibleWhenOneAlternativeIs) {
  EXPECT_TRUE(Possible(
      R"(<constraint><or><var name="x" op="lt" value="10"/><var name="x" op="gt" value="90"/></or></constraint><constraint><var name="x" op="gt" value="95"/></constraint>)"));
  // The hull of the two alternatives, [0, 100], would wrongly allow 50.
  EXPECT_FALSE(Possible(
      R"(<constraint><or><var name="x" op="lt" value="10"/><var name="x" op="gt" value="90"/></or></constraint><constraint><var name="x" op="ge" value="40"/></constraint><constraint><var name="x" op="le" value="60"/></constraint>)"));
  EXPECT_FALSE(Possible(R"(<constraint><or/></constraint>)"));
  EXPECT_TRUE(Possible(R"(<constraint><and/></constraint>)"));
}

TEST(ConstraintDomainTest, BoolsArePoints) {
  EXPECT_FALSE(Possible(
      R"(<constraint><var name="b" op="eq" value="true"/></constraint><constraint><var name="b" op="ne" value="true"/></constraint>)"));
  EXPECT_FALSE(Possible(
      R"(<constraint><not><var name="b" op="eq" value="false"/></not></constraint><constraint><var name="b" op="eq" value="false"/></constraint>)"));
  EXPECT_TRUE(Possible(
      R"(<constraint><or><var name="b" op="eq" value="true"/><var name="b" op="eq" value="false"/></or></constraint>)"));
}

TEST(ConstraintDomainTest, ComparisonsWithNanAreFalseExceptNe) {
  EXPECT_FALSE(Possible(
      R"(<constraint><var name="x" op="lt" value="NaN"/></constraint>)"));
  EXPECT_TRUE(Possible(
      R"(<constraint><var name="x" op="ne" value="NaN"/></constraint>)"));
  EXPECT_TRUE(Possible(
      R"(<constraint><not><var name="x" op="eq" value="NaN"/></not></constraint>)"));
}

TEST(ConstraintDomainTest, DeclaredRangesBoundEveryComparison) {
  EXPECT_FALSE(Possible(
      R"(<constraint><var name="x" op="gt" value="120"/></constraint>)"));
  EXPECT_TRUE(Possible(
      R"(<constraint><var name="x" op="gt" value="120"/></constraint>)",
      false));
  EXPECT_FALSE(Possible(
      R"(<constraint><var name="x" op="lt" value="0"/></constraint>)"));
}

TEST(ConstraintDomainTest, ManyAlternativesStaySound) {
  // 20 disjoint alternatives exceed kMaxBoxes; merging keeps every value
  // that was possible.
  std::string alternatives;
  for (int i = 0; i < 20; ++i) {
    alternatives += fmt::format(R"(<var name="x" op="eq" value="{}"/>)", i * 5);
  }
  std::string both = fmt::format(
      R"(<constraint><or>{}</or></constraint><constraint><var name="x" op="eq" value="95"/></constraint>)",
      alternatives);
  EXPECT_TRUE(Possible(both));
}

// ------------------------------------------------------------- the rules

constexpr std::string_view kWorld = R"(
  <world>
    <variable name="battery" type="number" min="0" max="100" source="power"/>
    <variable name="leak" type="bool" source="leak-detector"/>
  </world>)";

std::string PlanText(std::string_view goals) {
  return fmt::format(
      "<plan name=\"P\" format=\"1\">{}\n  <goal name=\"Mission\">{}\n  "
      "</goal>\n</plan>",
      kWorld, goals);
}

TEST(ConstraintRulesTest, ConstraintsThatContradictEachOther) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Charge">
      <constraint><var name="battery" op="gt" value="50"/></constraint>
      <constraint><var name="battery" op="lt" value="20"/></constraint>
      <operation><surface/></operation>
    </goal>)"),
                     Code::kConstraintsNeverTrue),
            "9:19: warning: goal 'Charge' can never be ready: its constraints "
            "can never all be true [BIM209]\n"
            "  help: correct the compared values so that they can hold "
            "together, or drop one of them\n");
}

TEST(ConstraintRulesTest, ImpossibleOnlyBecauseOfTheDeclaredRange) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Overcharge">
      <constraint><var name="battery" op="gt" value="120"/></constraint>
      <operation><surface/></operation>
    </goal>)"),
                     Code::kConstraintsNeverTrue),
            "8:19: warning: goal 'Overcharge' can never be ready: its "
            "constraints can never be true within the declared ranges "
            "[BIM209]\n"
            "  3:5: note: 'battery' is declared with min 0 and max 100\n"
            "  help: compare against values inside the declared range, or "
            "correct the range\n");
}

TEST(ConstraintRulesTest, ConflictWithAnAncestorIsReportedOnce) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Long Leg">
      <constraint><var name="battery" op="gt" value="50"/></constraint>
      <goal name="Low Power Work">
        <constraint><var name="battery" op="lt" value="20"/></constraint>
        <goal name="Step"><operation><surface/></operation></goal>
      </goal>
    </goal>)"),
                     Code::kConstraintsNeverTrue),
            "10:21: warning: goal 'Low Power Work' can never be ready: its "
            "constraints contradict those of its ancestor 'Long Leg' "
            "[BIM209]\n"
            "  8:19: note: conflicts with the constraints of 'Long Leg'\n"
            "  help: a goal is ready only when its ancestors' constraints hold "
            "too: change the constraint, or move 'Low Power Work' to where it "
            "can hold\n");
}

TEST(ConstraintRulesTest, OrAgainstAncestorRange) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Mid Charge">
      <constraint><and><var name="battery" op="ge" value="40"/><var name="battery" op="le" value="60"/></and></constraint>
      <goal name="Extremes">
        <constraint><or><var name="battery" op="lt" value="10"/><var name="battery" op="gt" value="90"/></or></constraint>
        <operation><surface/></operation>
      </goal>
    </goal>)"),
                     Code::kConstraintsNeverTrue),
            "10:21: warning: goal 'Extremes' can never be ready: its "
            "constraints contradict those of its ancestor 'Mid Charge' "
            "[BIM209]\n"
            "  8:19: note: conflicts with the constraints of 'Mid Charge'\n"
            "  help: a goal is ready only when its ancestors' constraints hold "
            "too: change the constraint, or move 'Extremes' to where it can "
            "hold\n");
}

TEST(ConstraintRulesTest, FloatingGoalConflictingOnlyWithItsAncestor) {
  // Alone, 'Leak' is fine; under 'Dry Run', which needs no leak, it can
  // never run.
  EXPECT_EQ(
      LintText(PlanText(R"(
    <goal name="Dry Run">
      <constraint><var name="leak" op="eq" value="false"/></constraint>
      <goal name="Work"><operation><surface/></operation></goal>
      <goal name="Leak" floating="true" priority="10">
        <constraint><var name="leak" op="eq" value="true"/></constraint>
        <operation><surface/></operation>
      </goal>
    </goal>)"),
               Code::kFloatingNeverTrue),
      "11:21: error: floating goal 'Leak' can never run: its constraints "
      "contradict those of its ancestor 'Dry Run' [BIM402]\n"
      "  8:19: note: conflicts with the constraints of 'Dry Run'\n"
      "  help: a goal is ready only when its ancestors' constraints hold "
      "too: change the constraint, or move 'Leak' to where it can hold\n");
}

TEST(ConstraintRulesTest, FloatingGoalWithImpossibleConstraint) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Work"><operation><surface/></operation></goal>
    <goal name="Flat" floating="true" priority="10">
      <constraint><var name="battery" op="lt" value="0"/></constraint>
      <operation><surface/></operation>
    </goal>)"),
                     Code::kFloatingNeverTrue),
            "9:19: error: floating goal 'Flat' can never run: its constraints "
            "can never be true within the declared ranges [BIM402]\n"
            "  3:5: note: 'battery' is declared with min 0 and max 100\n"
            "  help: compare against values inside the declared range, or "
            "correct the range\n");
}

TEST(ConstraintRulesTest, SatisfiableConstraintsAreClean) {
  EXPECT_EQ(LintText(PlanText(R"(
    <goal name="Long Leg">
      <constraint><var name="battery" op="gt" value="50"/></constraint>
      <goal name="Leg">
        <constraint><not><var name="battery" op="gt" value="90"/></not></constraint>
        <operation><surface/></operation>
      </goal>
    </goal>)")),
            "");
}

}  // namespace
}  // namespace biimaps::lint
