// SPDX-License-Identifier: Apache-2.0
// map/graticule.h: the lat/lon grid of a georeferenced plan's map, on the
// plan's own conversion.
#include "map/graticule.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <regex>
#include <string>

#include "tests/render/render_test_util.h"

namespace biimaps::map {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

TEST(GraticuleTest, StepsAreRoundAndFewLinesCrossTheView) {
  EXPECT_DOUBLE_EQ(GraticuleStep(4.0), 1.0);
  EXPECT_DOUBLE_EQ(GraticuleStep(0.05), 1.0 / 60);  // 3' over Loch Earn
  EXPECT_DOUBLE_EQ(GraticuleStep(0.02), 15.0 / 3600);
  EXPECT_DOUBLE_EQ(GraticuleStep(1e-5), 1.0 / 3600);
  EXPECT_DOUBLE_EQ(GraticuleStep(40), 1.0);
}

TEST(GraticuleTest, LabelsInDegreesMinutesAndSeconds) {
  EXPECT_EQ(GraticuleLabel(56.4, true), "56°24'N");
  EXPECT_EQ(GraticuleLabel(-4.2 - 30.0 / 3600, false), "4°12'30\"W");
  EXPECT_EQ(GraticuleLabel(-33.5, true), "33°30'S");
  EXPECT_EQ(GraticuleLabel(151.0, false), "151°00'E");
}

// A plan with a <geo-origin> gets a grid, labelled in seconds near
// Loch Earn (a 5" grid over a survey some hundreds of metres wide); a
// plan without one gets none.
TEST(GraticuleTest, GridOnlyForAGeoreferencedPlan) {
  const Plan plan = render::testing::LoadOk("plans/loch-earn-geo.xml");
  ASSERT_TRUE(plan.geo_origin.has_value());
  const std::string svg = WriteMapSvg(plan, {});
  EXPECT_THAT(svg, HasSubstr("<g id=\"graticule\">"));
  EXPECT_THAT(svg, HasSubstr("56°23'05&quot;N"));
  EXPECT_THAT(svg, HasSubstr("4°12'W"));
  const std::regex line("class=\"graticule\"[^>]*points=\"([^\"]*)\"");
  size_t lines = 0;
  for (std::sregex_iterator it(svg.begin(), svg.end(), line), end; it != end;
       ++it) {
    ++lines;
  }
  EXPECT_GE(lines, 4u);
  EXPECT_LE(lines, 14u);
  // A map without an origin has no grid.
  const Plan local = render::testing::LoadOk("plans/loch-earn.xml");
  EXPECT_THAT(WriteMapSvg(local, {}), Not(HasSubstr("graticule")));
}

TEST(GraticuleTest, SameInputSameBytes) {
  const Plan plan = render::testing::LoadOk("plans/loch-earn-geo.xml");
  EXPECT_EQ(WriteMapSvg(plan, {}), WriteMapSvg(plan, {}));
}

}  // namespace
}  // namespace biimaps::map
