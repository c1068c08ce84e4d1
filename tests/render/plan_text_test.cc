// SPDX-License-Identifier: Apache-2.0
#include "render/plan_text.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/render/render_test_util.h"

namespace biimaps::render {
namespace {

using testing::ParseOk;

// A plan around one goal body (the root's only sub-goal, named "G").
Plan PlanWith(const std::string& body, const std::string& head = "") {
  return ParseOk(R"(<plan name="p" format="1">)" + head +
                 R"(<goal name="Root"><goal name="G">)" + body +
                 "</goal></goal></plan>");
}

OperationText OpOf(const Plan& plan) {
  GoalIndex g = FindGoal(plan, "G");
  EXPECT_NE(g, kNone);
  EXPECT_TRUE(plan.goals[g].operation.has_value());
  return DescribeOperation(plan, *plan.goals[g].operation, false);
}

TEST(PlanTextTest, NumbersInShortestForm) {
  EXPECT_EQ(NumberText(20), "20");
  EXPECT_EQ(NumberText(1.5), "1.5");
  EXPECT_EQ(NumberText(-0.0), "0");
  EXPECT_EQ(NumberText(0.1), "0.1");
}

TEST(PlanTextTest, Figure2Waypoint) {
  Plan plan = testing::LoadOk("tests/render/plans/figure2.xml");
  GoalIndex g = FindGoal(plan, "Waypoint 1");
  ASSERT_NE(g, kNone);
  OperationText text = DescribeOperation(plan, *plan.goals[g].operation, false);
  EXPECT_EQ(text.summary, "waypoint (0, 20, 0)");
  EXPECT_EQ(text.detail, "heading 1.5°, ± stdPTol (2, 2, 1)");
  g = FindGoal(plan, "Clear Area of Mines");
  text = DescribeOperation(plan, *plan.goals[g].operation, false);
  EXPECT_EQ(text.summary, "lawnmower 4×200 m");
  EXPECT_EQ(text.detail, "from (0, 0, 0), 25 m apart, heading 0°");
}

TEST(PlanTextTest, OtherOperations) {
  const std::string defs =
      R"(<definitions><coordinate name="home" x="1" y="2" z="0"/></definitions>)";
  EXPECT_EQ(
      OpOf(
          PlanWith(
              R"(<operation><loiter duration="60"><coordinate ref="home"/></loiter></operation>)",
              defs))
          .summary,
      "loiter home (1, 2, 0)");
  EXPECT_EQ(OpOf(PlanWith(R"(<operation><loiter duration="60"/></operation>)"))
                .detail,
            "60 s, radius 5 m");
  EXPECT_EQ(
      OpOf(PlanWith(R"(<operation><sidescan range="40"/></operation>)")).detail,
      "range 40 m");
  EXPECT_EQ(OpOf(PlanWith(R"(<operation><surface/></operation>)")).summary,
            "surface");
  const OperationText action = OpOf(PlanWith(
      R"(<operation><action type="winch" capability="hover" duration="5"><param name="length" value="3"/><param name="mode" value="fast"/></action></operation>)"));
  EXPECT_EQ(action.summary, "action winch");
  EXPECT_EQ(action.detail, "length=3, mode=fast, needs hover, 5 s");
}

TEST(PlanTextTest, InspectInTheTemplateLooksAtTheTarget) {
  Plan plan = ParseOk(
      R"(<plan name="p" format="1"><targets><goal name="T"><operation><inspect/></operation></goal></targets><goal name="Root"><operation><surface/></operation></goal></plan>)");
  GoalIndex t = FindGoal(plan, "T");
  ASSERT_NE(t, kNone);
  EXPECT_EQ(DescribeOperation(plan, *plan.goals[t].operation, true).summary,
            "inspect target");
}

TEST(PlanTextTest, WorldExpressions) {
  const std::string world =
      R"(<world><variable name="battery" type="number" source="p"/><variable name="leak" type="bool" source="l"/></world>)";
  Plan plan = PlanWith(
      R"(<constraint><or><var name="battery" op="ge" value="20"/><not><var name="leak" op="eq" value="true"/></not></or></constraint>)"
      R"(<constraint><var name="battery" op="ne" value="50"/></constraint><operation><surface/></operation>)",
      world);
  const Goal& g = plan.goals[FindGoal(plan, "G")];
  EXPECT_EQ(ConstraintText(plan, g),
            "(battery ≥ 20 or not (leak = true)) and battery ≠ 50");
}

TEST(PlanTextTest, ConditionKinds) {
  Plan plan = ParseOk(R"(<plan name="p" format="1"><goal name="Root">
      <goal name="Any"><condition><or><completed ref="A1"/><completed ref="A2"/></or></condition>
        <goal name="A1"><operation><surface/></operation></goal>
        <goal name="A2"><operation><surface/></operation></goal></goal>
      <goal name="Some"><condition><atleast n="2"><completed ref="S1"/><completed ref="S2"/><completed ref="S3"/></atleast></condition>
        <goal name="S1"><operation><surface/></operation></goal>
        <goal name="S2"><operation><surface/></operation></goal>
        <goal name="S3"><operation><surface/></operation></goal></goal>
      <goal name="Mixed"><condition><or><and><completed ref="M1"/><completed ref="M2"/></and><message type="done" source="cad"/></or></condition>
        <goal name="M1"><operation><surface/></operation></goal>
        <goal name="M2"><operation><surface/></operation></goal></goal>
      <goal name="Wait"><condition><message type="mine"/></condition></goal>
      <goal name="Leaf"><condition><completed ref="this"/></condition><operation><surface/></operation></goal>
    </goal></plan>)");
  using Kind = ConditionSummary::Kind;
  const auto of = [&](const char* name) {
    return DescribeCondition(plan, FindGoal(plan, name));
  };
  EXPECT_EQ(of("Root").kind, Kind::kAnd);
  EXPECT_EQ(of("Root").text, "and");
  EXPECT_EQ(of("Any").kind, Kind::kOr);
  EXPECT_EQ(of("Some").text, "at least 2 of 3");
  EXPECT_EQ(of("Mixed").kind, Kind::kExpression);
  EXPECT_EQ(of("Mixed").text, "(M1 and M2) or message done from cad");
  EXPECT_EQ(of("Wait").text, "message mine");
  EXPECT_EQ(of("Leaf").kind, Kind::kDefault);
  EXPECT_EQ(of("A1").kind, Kind::kDefault);
}

// A hand-built chain of 20,000 nested not/and/or: no recursion, and the
// text is cut to kMaxExprText code points.
TEST(PlanTextTest, DeepExpressionIsWalkedWithoutRecursion) {
  Plan plan;
  plan.variables.push_back({.name = "v", .type = VarType::kNumber});
  constexpr uint32_t kDepth = 20000;
  for (uint32_t i = 0; i < kDepth; ++i) {
    Expr e;
    e.kind = i % 3 == 0 ? ExprKind::kNot
                        : (i % 3 == 1 ? ExprKind::kAnd : ExprKind::kOr);
    e.children = {i + 1};
    if (e.kind != ExprKind::kNot) e.children.push_back(kDepth);
    plan.exprs.push_back(e);
  }
  Expr leaf;
  leaf.kind = ExprKind::kVar;
  leaf.variable = 0;
  leaf.value = 1;
  plan.exprs.push_back(leaf);
  const std::string text = ExprText(plan, 0);
  EXPECT_TRUE(text.starts_with("not ((")) << text;
  EXPECT_TRUE(text.ends_with("…")) << text;
  size_t code_points = 0;
  for (char c : text)
    code_points += (static_cast<unsigned char>(c) & 0xC0) != 0x80;
  EXPECT_EQ(code_points, kMaxExprText);
}

TEST(PlanTextTest, BadIndicesShowAsQuestionMarks) {
  Plan plan;
  Expr e;
  e.kind = ExprKind::kAnd;
  e.children = {0, 7};  // itself and out of range
  plan.exprs.push_back(e);
  EXPECT_EQ(ExprText(plan, 0), "? and ?");
  EXPECT_EQ(ExprText(plan, 3), "?");
}

}  // namespace
}  // namespace biimaps::render
