// SPDX-License-Identifier: Apache-2.0
#include "render/graphviz_renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "tests/render/render_test_util.h"
#include "tests/render/svg_check.h"

using ::testing::HasSubstr;

namespace biimaps::render {
namespace {

using testing::IsPng;
using testing::SvgText;

TEST(GraphvizRendererTest, SvgOfTheFeatureTour) {
  Plan plan = testing::LoadOk("tests/render/plans/features.xml");
  std::string svg;
  std::vector<std::string> warnings;
  ASSERT_TRUE(
      RenderDot(testing::Dot(plan), ImageFormat::kSvg, svg, &warnings).ok());
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  bool ok = false;
  const std::string text = SvgText(svg, ok);
  ASSERT_TRUE(ok) << svg.substr(0, 200);
  EXPECT_TRUE(testing::MissingNames(plan, text).empty());
  EXPECT_THAT(text, HasSubstr("lawnmower 4×200 m"));
  EXPECT_THAT(text, HasSubstr("EXECUTION LOCK"));
  EXPECT_THAT(text, HasSubstr("when leak = true"));
}

TEST(GraphvizRendererTest, PngStartsWithTheSignature) {
  std::string png;
  ASSERT_TRUE(RenderDot("digraph { a -> b }", ImageFormat::kPng, png).ok());
  EXPECT_TRUE(IsPng(png));
  EXPECT_GT(png.size(), 100u);
}

TEST(GraphvizRendererTest, BadDotIsAnErrorThenTheNextRenderWorks) {
  std::string out = "stale";
  Status error = RenderDot("digraph { a -> ", ImageFormat::kSvg, out);
  ASSERT_FALSE(error.ok());
  EXPECT_TRUE(error.message().starts_with("graphviz could not read the DOT"))
      << error.message();
  EXPECT_THAT(error.message(), HasSubstr("syntax error")) << error.message();
  EXPECT_TRUE(out.empty());
  ASSERT_TRUE(RenderDot("digraph { a -> b }", ImageFormat::kSvg, out).ok());
  bool ok = false;
  EXPECT_THAT(SvgText(out, ok), HasSubstr("a"));
  EXPECT_TRUE(ok);
}

TEST(GraphvizRendererTest, BadHtmlLabelIsAnError) {
  std::string out;
  Status error =
      RenderDot("digraph { a [label=<<B>unclosed>] }", ImageFormat::kSvg, out);
  ASSERT_FALSE(error.ok());
  EXPECT_THAT(error.message(), HasSubstr("Error")) << error.message();
  EXPECT_TRUE(out.empty());
}

TEST(GraphvizRendererTest, WarningsAreCollectedNotPrinted) {
  std::string out;
  std::vector<std::string> warnings;
  ASSERT_TRUE(RenderDot("digraph { a [shape=nosuchshape] }", ImageFormat::kSvg,
                        out, &warnings)
                  .ok());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_THAT(warnings[0], HasSubstr("nosuchshape")) << warnings[0];
}

TEST(GraphvizRendererTest, ConcurrentRendersAreSerialised) {
  Plan plan = testing::LoadOk("tests/render/plans/features.xml");
  const std::string dot = testing::Dot(plan);
  std::string expected;
  ASSERT_TRUE(RenderDot(dot, ImageFormat::kSvg, expected).ok());
  std::vector<std::string> results(4);
  std::vector<bool> failed(4, false);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < results.size(); ++i) {
    threads.emplace_back([&, i] {
      failed[i] = !RenderDot(dot, ImageFormat::kSvg, results[i]).ok();
    });
  }
  for (std::thread& t : threads) t.join();
  for (size_t i = 0; i < results.size(); ++i) {
    EXPECT_FALSE(failed[i]);
    EXPECT_EQ(results[i], expected);
  }
}

}  // namespace
}  // namespace biimaps::render
