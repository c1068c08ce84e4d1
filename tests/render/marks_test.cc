// SPDX-License-Identifier: Apache-2.0
#include "render/marks.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/render/render_test_util.h"

namespace biimaps::render {
namespace {

Diagnostic At(std::string file, uint32_t line, uint32_t column, Code code,
              Severity severity = Severity::kError) {
  Diagnostic d;
  d.code = code;
  d.severity = severity;
  d.file = std::move(file);
  d.loc = {line, column};
  d.message = "m";
  return d;
}

TEST(MarksTest, EachFindingGoesToTheInnermostGoalBeforeIt) {
  const std::string xml =
      "<plan name=\"p\" format=\"1\">\n"                               // 1
      "  <targets><goal name=\"T\"><operation><inspect/></operation>"  // 2
      "</goal></targets>\n"
      "  <goal name=\"Root\">\n"                                         // 3
      "    <goal name=\"A\">\n"                                          // 4
      "      <operation><surface/></operation>\n"                        // 5
      "    </goal>\n"                                                    // 6
      "    <goal name=\"B\"><operation><surface/></operation></goal>\n"  // 7
      "  </goal>\n"
      "</plan>\n";
  Plan plan = testing::ParseOk(xml, "p.xml");
  std::vector<Diagnostic> diagnostics = {
      At("p.xml", 5, 18, Code::kNothingToDo),    // inside A
      At("p.xml", 3, 3, Code::kNeverCompletes),  // Root's own tag
      At("p.xml", 6, 5, Code::kLockOnLeaf, Severity::kWarning),  // A's end
      At("p.xml", 2, 20, Code::kTargetTemplateProblem),  // in the template
      At("p.xml", 1, 1, Code::kDuplicateVehicle),        // before any goal
      At("p.xml", 0, 0, Code::kIdSpaceExhausted),        // no location
      At("other.xml", 5, 1, Code::kUnknownGoal),         // another file
      At("p.xml", 7, 30, Code::kRepeatedLock, Severity::kNote),
  };
  Marks marks = MarksFromDiagnostics(plan, diagnostics);
  ASSERT_EQ(marks.goals.size(), 4u);
  const std::vector<Mark>& a = marks.goals[FindGoal(plan, "A")];
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].code, Code::kNothingToDo);
  EXPECT_EQ(a[1].code, Code::kLockOnLeaf);
  EXPECT_EQ(WorstSeverity(a), Severity::kError);
  EXPECT_EQ(marks.goals[0].front().code, Code::kNeverCompletes);
  EXPECT_EQ(marks.goals[FindGoal(plan, "T")].front().code,
            Code::kTargetTemplateProblem);
  EXPECT_EQ(WorstSeverity(marks.goals[FindGoal(plan, "B")]), Severity::kNote);
  ASSERT_EQ(marks.plan.size(), 3u);
  EXPECT_EQ(marks.plan[0].code, Code::kDuplicateVehicle);
  EXPECT_EQ(marks.plan[1].code, Code::kIdSpaceExhausted);
  EXPECT_EQ(marks.plan[2].code, Code::kUnknownGoal);
}

}  // namespace
}  // namespace biimaps::render
