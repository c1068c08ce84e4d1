// SPDX-License-Identifier: Apache-2.0
// A 1,000-goal plan renders to SVG. The times are printed (and recorded as
// test properties) for the report, not asserted: the machine is shared.
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>
#include <string>

#include "render/graphviz_renderer.h"
#include "tests/render/render_test_util.h"
#include "tests/render/svg_check.h"

using ::testing::HasSubstr;

namespace biimaps::render {
namespace {

// Mission > 9 areas > 10 sectors > 10 legs: 1 + 9 + 90 + 900 goals. The
// first leg of each sector waits for the last leg of the sector before;
// every area but the first waits for one of two earlier sectors.
std::string LargePlanXml() {
  std::string xml =
      R"(<plan name="Large survey" format="1"><goal name="Mission">)";
  for (int a = 0; a < 9; ++a) {
    xml += fmt::format(R"(<goal name="Area {}"{}>)", a,
                       a % 3 == 0 ? R"( execution-lock="true")" : "");
    if (a > 0) {
      xml += fmt::format(
          R"(<dependency><or><completed ref="Sector {}.0"/><completed ref="Sector {}.9"/></or></dependency>)",
          a - 1, a - 1);
    }
    xml += "<operation><sidescan/></operation>";
    for (int s = 0; s < 10; ++s) {
      xml += fmt::format(R"(<goal name="Sector {}.{}">)", a, s);
      for (int l = 0; l < 10; ++l) {
        xml += fmt::format(R"(<goal name="Leg {}.{}.{}">)", a, s, l);
        if (l == 0 && s > 0) {
          xml += fmt::format(R"(<dependency ref="Leg {}.{}.9"/>)", a, s - 1);
        }
        xml += fmt::format(
            R"(<operation><lawnmower legs="1" leg-length="100"><origin x="{}" y="{}" z="2"/></lawnmower></operation></goal>)",
            a * 1000 + s * 100, l * 10);
      }
      xml += "</goal>";
    }
    xml += "</goal>";
  }
  return xml + "</goal></plan>";
}

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since)
      .count();
}

TEST(LargePlanTest, ThousandGoalsRenderToSvg) {
  Plan plan = testing::ParseOk(LargePlanXml(), "large.xml");
  ASSERT_EQ(plan.goals.size(), 1000u);
  auto start = std::chrono::steady_clock::now();
  const std::string dot = testing::Dot(plan);
  const double dot_seconds = Seconds(start);
  start = std::chrono::steady_clock::now();
  std::string svg;
  ASSERT_TRUE(RenderDot(dot, ImageFormat::kSvg, svg).ok());
  const double svg_seconds = Seconds(start);
  bool ok = false;
  const std::string text = testing::SvgText(svg, ok);
  EXPECT_TRUE(ok);
  EXPECT_TRUE(testing::MissingNames(plan, text).empty());
  std::cout << fmt::format(
      "[ timing ] 1000 goals: DOT {:.3f} s ({} bytes), SVG {:.3f} s ({} "
      "bytes)\n",
      dot_seconds, dot.size(), svg_seconds, svg.size());
  RecordProperty("dot_seconds", fmt::format("{:.3f}", dot_seconds));
  RecordProperty("svg_seconds", fmt::format("{:.3f}", svg_seconds));
}

TEST(LargePlanTest, DepthKeepsTheThousandGoalsReadable) {
  Plan plan = testing::ParseOk(LargePlanXml(), "large.xml");
  RenderOptions options;
  options.depth = 1;
  const std::string dot = testing::Dot(plan, options);
  EXPECT_THAT(dot, HasSubstr("<B>110 goals</B>"));
  std::string svg;
  ASSERT_TRUE(RenderDot(dot, ImageFormat::kSvg, svg).ok());
}

}  // namespace
}  // namespace biimaps::render
