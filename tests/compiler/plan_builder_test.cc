// SPDX-License-Identifier: Apache-2.0
#include "compiler/plan_builder.h"

#include <gtest/gtest.h>

#include "tests/compiler/test_plans.h"

namespace biimaps {
namespace {

using ::biimaps::testing::InPlan;
using ::biimaps::testing::ParseText;
using ::biimaps::testing::Summaries;
using Lines = std::vector<std::string>;

std::string Leaf(std::string_view name, std::string_view attrs = "") {
  return "<goal name=\"" + std::string(name) + "\"" + std::string(attrs) +
         "><operation><surface/></operation></goal>";
}

TEST(PlanBuilderTest, IdsInPreOrderSkippingExplicitOnes) {
  auto parsed = ParseText(InPlan(
      "<goal name=\"r\">" + Leaf("a", " id=\"1\"") + "<goal name=\"b\">" +
      Leaf("c") + Leaf("d", " id=\"7\"") + "</goal>" + Leaf("e") + "</goal>"));
  ASSERT_EQ(Summaries(parsed.diagnostics), Lines{});
  const Plan& p = *parsed.plan;
  std::vector<std::pair<std::string, uint32_t>> ids;
  for (const Goal& g : p.goals) ids.emplace_back(g.name, g.id);
  EXPECT_EQ(ids,
            (std::vector<std::pair<std::string, uint32_t>>{
                {"r", 0}, {"a", 1}, {"b", 2}, {"c", 3}, {"d", 7}, {"e", 4}}));
  EXPECT_EQ(p.static_id_end, 8u);
  EXPECT_EQ(p.goals[p.goal_by_id.at(7)].name, "d");
}

TEST(PlanBuilderTest, TemplateGoalsFollowTheStaticTree) {
  auto parsed = ParseText(InPlan(
      "<fleet><vehicle name=\"A\" id=\"1\" speed=\"1\" capabilities=\"camera "
      "hover\"/>"
      "<vehicle name=\"B\" id=\"2\" speed=\"1\"/></fleet>"
      "<targets max-per-vehicle=\"4\"><goal name=\"Target\">"
      "<goal name=\"Look\"><operation><inspect/></operation></goal>"
      "<goal "
      "name=\"Film\"><operation><camera/></operation></goal></goal></targets>"
      "<goal name=\"r\">" +
      Leaf("a") + "</goal>"));
  ASSERT_EQ(Summaries(parsed.diagnostics), Lines{});
  const Plan& p = *parsed.plan;
  ASSERT_EQ(p.goals.size(), 5u);
  EXPECT_EQ(p.static_goal_count, 2u);
  EXPECT_EQ(p.goals[0].name, "r");
  EXPECT_EQ(p.goals[2].name, "Target");
  EXPECT_EQ(p.goals[3].parent, 2u);
  EXPECT_TRUE(p.goals[4].in_template);
  EXPECT_EQ(p.goals[4].id, 2u);  // offset in the block
  ASSERT_TRUE(p.targets);
  EXPECT_EQ(p.targets->root, 2u);
  EXPECT_EQ(p.targets->goal_count, 3u);
  EXPECT_EQ(p.targets->priority, 10);
  EXPECT_EQ(TargetIdCount(p), 2u * 4u * 3u);
  EXPECT_EQ(TargetBlockStart(p, 1, 2), 2u + (1u * 4u + 2u) * 3u);
  EXPECT_EQ(p.fleet[0].capabilities,
            (std::vector<std::string>{"camera", "hover"}));
}

TEST(PlanBuilderTest, DefaultConditionsAreAFlagNotExpressions) {
  auto parsed = ParseText(InPlan("<goal name=\"r\">" + Leaf("a") +
                                 Leaf("f", " floating=\"true\"") + "</goal>"));
  const Plan& p = *parsed.plan;
  EXPECT_TRUE(p.exprs.empty());  // no expression is made for a default
  EXPECT_TRUE(HasDefaultCondition(p.goals[0]));
  EXPECT_TRUE(HasDefaultCondition(p.goals[1]));
  EXPECT_FALSE(HasDefaultCondition(p.goals[2]));  // floating: none
  for (const Goal& g : p.goals) EXPECT_EQ(g.condition, kNone);
  auto waits_for = [&](GoalIndex g) {
    std::vector<GoalIndex> out;
    ForEachDefaultConditionGoal(p, g, [&](GoalIndex x) { out.push_back(x); });
    return out;
  };
  // The floating goal does not count; a leaf waits for itself.
  EXPECT_EQ(waits_for(0), std::vector<GoalIndex>{1});
  EXPECT_EQ(waits_for(1), std::vector<GoalIndex>{1});
}

TEST(PlanBuilderTest, WrittenConditionIsNotTheDefault) {
  // Written out as the default reads, it is still a written condition.
  auto parsed = ParseText(
      InPlan("<goal name=\"r\"><condition><and><completed ref=\"a\"/></and>"
             "</condition>" +
             Leaf("a") + "</goal>"));
  const Plan& p = *parsed.plan;
  EXPECT_FALSE(HasDefaultCondition(p.goals[0]));
  ASSERT_NE(p.goals[0].condition, kNone);
  EXPECT_FALSE(p.exprs[p.goals[0].condition].implicit);
  EXPECT_TRUE(HasDefaultCondition(p.goals[1]));
}

TEST(PlanBuilderTest, ExpressionsKeepTheirShape) {
  auto parsed = ParseText(InPlan(
      "<world><variable name=\"battery\" type=\"number\" min=\"0\" "
      "max=\"100\"/></world>"
      "<goal name=\"r\">" +
      Leaf("a") + Leaf("b") +
      "<goal name=\"c\"><dependency><atleast n=\"1\"><completed ref=\"a\"/>"
      "<completed ref=\"b\"/></atleast></dependency>"
      "<constraint><not><var name=\"battery\" op=\"lt\" "
      "value=\"20.5\"/></not></constraint>"
      "<operation><surface/></operation></goal></goal>"));
  ASSERT_EQ(Summaries(parsed.diagnostics), Lines{});
  const Plan& p = *parsed.plan;
  const Goal& c = p.goals[3];
  ASSERT_EQ(c.dependencies.size(), 1u);
  const Expr& atleast = p.exprs[c.dependencies[0]];
  EXPECT_EQ(atleast.kind, ExprKind::kAtLeast);
  EXPECT_EQ(atleast.n, 1u);
  ASSERT_EQ(atleast.children.size(), 2u);
  EXPECT_EQ(p.exprs[atleast.children[1]].goal, 2u);
  for (ExprIndex child : atleast.children) EXPECT_GT(child, c.dependencies[0]);
  const Expr& var = p.exprs[p.exprs[c.constraints[0]].children[0]];
  EXPECT_EQ(var.kind, ExprKind::kVar);
  EXPECT_EQ(var.variable, 0u);
  EXPECT_EQ(var.op, CompareOp::kLt);
  EXPECT_DOUBLE_EQ(var.value, 20.5);
}

TEST(PlanBuilderTest, DefinitionsResolveIntoOperands) {
  auto parsed = ParseText(
      InPlan("<definitions><number name=\"v\" value=\"1.5\"/>"
             "<coordinate name=\"tol\" x=\"2\" y=\"2\" z=\"1\"/></definitions>"
             "<goal name=\"w\"><operation><waypoint><request><coordinate "
             "x=\"0\" y=\"20\"/>"
             "<speed ref=\"v\"/></request><tolerance><coordinate "
             "ref=\"tol\"/></tolerance>"
             "</waypoint></operation></goal>"));
  ASSERT_EQ(Summaries(parsed.diagnostics), Lines{});
  const Operation& op = *parsed.plan->goals[0].operation;
  EXPECT_EQ(op.kind, OpKind::kWaypoint);
  EXPECT_EQ(op.position->value, (Vec3{0, 20, 0}));
  EXPECT_DOUBLE_EQ(op.speed->value, 1.5);
  EXPECT_EQ(op.speed->definition, 0u);
  EXPECT_EQ(op.position_tolerance->value, (Vec3{2, 2, 1}));
}

TEST(PlanBuilderTest, NameAndReferenceErrorsAllInOnePass) {
  auto parsed = ParseText(InPlan(
      "<definitions><number name=\"n\" value=\"1\"/><number name=\"spare\" "
      "value=\"2\"/>"
      "</definitions>\n"
      "<goal name=\"r\">\n" +
      Leaf("a") + "\n" + Leaf("a") + "\n" +
      "<goal name=\"b\"><dependency ref=\"aa\"/><operation><waypoint><request>"
      "<coordinate "
      "ref=\"n\"/></request></waypoint></operation></goal>\n</goal>"));
  EXPECT_EQ(Summaries(parsed.diagnostics),
            (Lines{"2:42 BIM107 definition 'spare' is never used",
                   "5:1 BIM101 duplicate goal name 'a'",
                   "6:28 BIM103 reference to unknown goal 'aa'",
                   "6:80 BIM104 'n' is a number definition, but a coordinate "
                   "is needed here"}));
  EXPECT_EQ(parsed.diagnostics[2].help, "did you mean 'a'?");
  ASSERT_EQ(parsed.diagnostics[1].notes.size(), 1u);
  EXPECT_EQ(parsed.diagnostics[1].notes[0].loc, (SourceLoc{4, 1}));
}

TEST(PlanBuilderTest, IdProblems) {
  auto parsed = ParseText(InPlan(
      "<goal name=\"r\">\n" + Leaf("a", " id=\"9\"") + "\n" +
          Leaf("b", " id=\"5\"") + "\n" + Leaf("c", " id=\"5\"") + "\n</goal>",
      " id-bits=\"3\""));
  EXPECT_EQ(
      Summaries(parsed.diagnostics),
      (Lines{"3:16 BIM102 goal id 9 does not fit in id-bits=3 (ids go up to 7)",
             "5:16 BIM102 duplicate goal id 5"}));
}

TEST(PlanBuilderTest, TargetBlocksMustFitIdBits) {
  auto parsed =
      ParseText(InPlan("<fleet><vehicle name=\"A\" id=\"1\" "
                       "speed=\"1\"/><vehicle name=\"B\" id=\"2\" "
                       "speed=\"1\"/></fleet>\n"
                       "<targets max-per-vehicle=\"8\"><goal "
                       "name=\"T\"><operation><surface/></operation>"
                       "</goal></targets>\n" +
                           Leaf("r"),
                       " id-bits=\"4\""));
  EXPECT_EQ(Summaries(parsed.diagnostics),
            Lines{"1:1 BIM105 the plan needs 1 static ids + 2 vehicles x 8 "
                  "targets x 1 goals "
                  "= 17 ids, but id-bits=4 allows 16"});
}

TEST(PlanBuilderTest, VehiclesMustBeDistinct) {
  auto parsed =
      ParseText(InPlan("<fleet>\n<vehicle name=\"A\" id=\"1\" "
                       "speed=\"1\"/>\n<vehicle name=\"A\" id=\"1\" "
                       "speed=\"1\"/>\n</fleet>\n" +
                       Leaf("r")));
  EXPECT_EQ(Summaries(parsed.diagnostics),
            (Lines{"4:1 BIM106 duplicate vehicle name 'A'",
                   "4:1 BIM106 duplicate vehicle id '1'"}));
}

TEST(PlanBuilderTest, WorldVariableChecks) {
  auto parsed = ParseText(InPlan(
      "<world><variable name=\"leak\" type=\"bool\"/><variable name=\"depth\" "
      "type=\"number\"/></world>\n"
      "<goal name=\"r\"><constraint><and>\n"
      "<var name=\"leek\" op=\"eq\" value=\"true\"/>\n"
      "<var name=\"leak\" op=\"lt\" value=\"true\"/>\n"
      "<var name=\"leak\" op=\"eq\" value=\"yes\"/>\n"
      "<var name=\"depth\" op=\"gt\" value=\"deep\"/>\n"
      "</and></constraint><operation><surface/></operation></goal>"));
  EXPECT_EQ(
      Summaries(parsed.diagnostics),
      (Lines{
          "4:1 BIM108 constraint reads undeclared world variable 'leek'",
          "5:1 BIM108 bool world variable 'leak' can only be compared with eq "
          "or ne",
          "6:26 BIM108 value 'yes' is not true or false, as bool world "
          "variable "
          "'leak' needs",
          "7:27 BIM108 value 'deep' is not a number, as world variable 'depth' "
          "needs"}));
}

TEST(PlanBuilderTest, ThisOnlyInALeafCondition) {
  auto parsed =
      ParseText(InPlan("<goal name=\"r\">\n<dependency "
                       "ref=\"this\"/>\n<condition><completed ref=\"this\"/>"
                       "</condition>\n" +
                       Leaf("a") + "\n</goal>"));
  EXPECT_EQ(Summaries(parsed.diagnostics),
            (Lines{"3:13 BIM109 ref=\"this\" in a dependency; only a leaf "
                   "goal's condition can "
                   "refer to its own operation",
                   "4:12 BIM109 ref=\"this\" in the condition of a goal with "
                   "sub-goals; only a "
                   "leaf goal's condition can refer to its own operation"}));
}

TEST(PlanBuilderTest, OperandsNeedExactlyOneOfRefAndValue) {
  auto parsed = ParseText(
      InPlan("<definitions><number name=\"h\" value=\"1\"/></definitions>\n"
             "<goal name=\"r\"><dependency/>\n"
             "<operation><waypoint><request><coordinate ref=\"c\" x=\"1\"/>\n"
             "<heading ref=\"h\" "
             "value=\"2\"/><speed/></request></waypoint></operation></goal>"));
  EXPECT_EQ(Summaries(parsed.diagnostics),
            (Lines{"3:16 BIM110 dependency needs either a ref or an expression",
                   "4:31 BIM110 'coordinate' has both x/y/z and a ref",
                   "5:1 BIM110 'heading' has both a value and a ref",
                   "5:29 BIM110 'speed' needs a value or a ref"}));
}

TEST(PlanBuilderTest, NoPhaseTwoFindingsWhenTheDocumentIsInvalid) {
  auto parsed = ParseText(InPlan("<goal name=\"r\" priority=\"0\">" +
                                 Leaf("a") + Leaf("a") + "</goal>"));
  ASSERT_EQ(parsed.diagnostics.size(), 1u);
  EXPECT_EQ(parsed.diagnostics[0].code, Code::kSchemaViolation);
  EXPECT_FALSE(parsed.plan);
}

}  // namespace
}  // namespace biimaps
