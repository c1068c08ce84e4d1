// SPDX-License-Identifier: Apache-2.0
// The map view: golden SVGs of the example plans, what each layer holds,
// lint findings drawn as the tree view draws them, and the overlay hook.
#include "map/map_view.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "executor/cost_model.h"
#include "lint/linter.h"
#include "render/marks.h"
#include "tests/render/render_test_util.h"

namespace biimaps::map {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// The example plans with geometry, and their goldens' names.
const std::vector<std::string> kPlans = {"figure2-waypoint",
                                         "harbour-inspection", "loch-earn",
                                         "mcm-4auv", "minefield-crossing"};

std::string Map(const Plan& plan, const MapOptions& options = {}) {
  return WriteMapSvg(plan, options);
}

TEST(MapViewTest, TheExamplePlansAreThere) {
  for (const std::string& name : kPlans) {
    EXPECT_TRUE(std::filesystem::exists("plans/" + name + ".xml")) << name;
  }
}

TEST(MapViewTest, ExamplePlansMatchTheirGoldens) {
  for (const std::string& name : kPlans) {
    SCOPED_TRACE(name);
    const Plan plan = render::testing::LoadOk("plans/" + name + ".xml");
    render::testing::ExpectGolden(name + ".svg", Map(plan),
                                  "tests/map/golden/");
  }
}

TEST(MapViewTest, SameInputSameBytes) {
  const Plan plan = render::testing::LoadOk("plans/minefield-crossing.xml");
  EXPECT_EQ(Map(plan), Map(plan));
}

// Every goal with a fixed place is a <g id="goal-N">; the document is
// well-formed and has its scale bar and north arrow.
TEST(MapViewTest, EveryPlacedGoalIsOneGroup) {
  const Plan plan = render::testing::LoadOk("plans/harbour-inspection.xml");
  const std::string svg = Map(plan);
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.data(), svg.size()), tinyxml2::XML_SUCCESS);
  for (const GoalFeature& f : GeometryOf(plan, true).goals) {
    EXPECT_THAT(svg, HasSubstr("<g id=\"goal-" + std::to_string(f.goal) +
                               "\" class=\"goal "))
        << plan.goals[f.goal].name;
  }
  EXPECT_THAT(svg, HasSubstr("id=\"scale-bar\""));
  EXPECT_THAT(svg, HasSubstr("id=\"north-arrow\""));
  EXPECT_THAT(svg, HasSubstr("class=\"loiter\""));
  EXPECT_THAT(svg, HasSubstr("class=\"tolerance\""));
  EXPECT_THAT(Map(render::testing::LoadOk("plans/minefield-crossing.xml")),
              HasSubstr("class=\"inspect\""));
}

// The lawnmower is drawn along the cost model's track, point for point.
TEST(MapViewTest, LawnmowerIsTheCostModelsTrack) {
  const Plan plan = render::testing::LoadOk("plans/figure2-waypoint.xml");
  const PlanGeometry geometry = GeometryOf(plan, true);
  ASSERT_FALSE(geometry.goals.empty());
  for (const GoalFeature& f : geometry.goals) {
    const Operation& op = *plan.goals[f.goal].operation;
    const executor::OpPath path = executor::PathOf(op, nullptr, Vec3{});
    EXPECT_EQ(f.track, path.track);
    if (op.kind == OpKind::kLawnmower) {
      EXPECT_EQ(f.track.size(), 2u * op.legs);
      const Projection p = FitProjection(geometry.bounds);
      EXPECT_THAT(Map(plan), HasSubstr(Points(p, path.track)));
    }
  }
}

// Survey area and template area come from the simulator's reading of
// the survey; a plan with errors has neither.
TEST(MapViewTest, SurveyAndTemplateAreas) {
  const Plan plan = render::testing::LoadOk("plans/loch-earn.xml");
  const PlanGeometry geometry = GeometryOf(plan, true);
  ASSERT_TRUE(geometry.survey.has_value());
  EXPECT_DOUBLE_EQ(geometry.survey->x0, -12.5);
  EXPECT_DOUBLE_EQ(geometry.survey->x1, 87.5);
  EXPECT_EQ(geometry.swaths.size(), 7u);  // 4 legs and the hops between
  EXPECT_THAT(Map(plan), HasSubstr("class=\"survey-area\""));
  const PlanGeometry broken = GeometryOf(plan, false);
  EXPECT_FALSE(broken.survey.has_value());
  EXPECT_TRUE(broken.swaths.empty());
  MapOptions options;
  options.executable = false;
  EXPECT_THAT(Map(plan, options), Not(HasSubstr("class=\"survey-area\"")));
}

TEST(MapViewTest, LintFindingsAreMarkedOnTheirGoals) {
  const Plan plan = render::testing::LoadOk("plans/loch-earn.xml");
  render::Marks marks;
  const GoalIndex leg = FindGoal(plan, "Leg 2");
  marks.goals[leg].push_back({Severity::kError, Code::kDeadlockCycle, "x"});
  marks.goals[FindGoal(plan, "Search")].push_back(
      {Severity::kWarning, Code::kDeadlockCycle, "on a goal with no place"});
  MapOptions options;
  options.marks = marks;
  const std::string svg = Map(plan, options);
  EXPECT_THAT(svg, HasSubstr("id=\"goal-" + std::to_string(leg) +
                             "\" class=\"goal lawnmower error\""));
  EXPECT_THAT(svg, HasSubstr("class=\"label error\">Leg 2 [BIM201]"));
  EXPECT_THAT(svg, HasSubstr("lint: 1 error, 1 warning"));
  EXPECT_THAT(svg, HasSubstr("(Search): on a goal with no place"));
  EXPECT_THAT(Map(plan), Not(HasSubstr("lint:")));
}

TEST(MapViewTest, OverlaysGoAboveTheGeometryAndBelowTheLabels) {
  const Plan plan = render::testing::LoadOk("plans/loch-earn.xml");
  MapOptions options;
  options.overlays.push_back({"grid", [](const Projection& p) {
                                return "<circle r=\"" + Num(p.Length(10)) +
                                       "\"/>\n";
                              }});
  const std::string svg = Map(plan, options);
  const size_t grid = svg.find("<g id=\"grid\">");
  ASSERT_NE(grid, std::string::npos);
  EXPECT_LT(svg.find("<g id=\"goals\">"), grid);
  EXPECT_LT(grid, svg.find("<g id=\"labels\">"));
}

TEST(MapViewTest, NumbersHaveTwoDecimalsAndNoNegativeZero) {
  EXPECT_EQ(Num(-0.001), "0.00");
  EXPECT_EQ(Num(1.005), "1.00");  // binary 1.00499...
  EXPECT_EQ(Num(-12.345), "-12.35");
  EXPECT_EQ(Num(std::numeric_limits<double>::infinity()), "0.00");
}

}  // namespace
}  // namespace biimaps::map
