#include "render/graphviz_renderer.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "tests/render/render_test_util.h"
#include "tests/render/svg_check.h"

namespace biimaps::render {
namespace {

using testing::IsPng;
using testing::SvgText;

TEST(GraphvizRendererTest, SvgOfTheFeatureTour) {
  Plan plan = testing::LoadOk("tests/render/plans/features.xml");
  std::string svg;
  std::vector<std::string> warnings;
  ASSERT_FALSE(
      RenderDot(testing::Dot(plan), ImageFormat::kSvg, svg, &warnings));
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  bool ok = false;
  const std::string text = SvgText(svg, ok);
  ASSERT_TRUE(ok) << svg.substr(0, 200);
  EXPECT_TRUE(testing::MissingNames(plan, text).empty());
  EXPECT_NE(text.find("lawnmower 4×200 m"), std::string::npos);
  EXPECT_NE(text.find("EXECUTION LOCK"), std::string::npos);
  EXPECT_NE(text.find("when leak = true"), std::string::npos);
}

TEST(GraphvizRendererTest, PngStartsWithTheSignature) {
  std::string png;
  ASSERT_FALSE(RenderDot("digraph { a -> b }", ImageFormat::kPng, png));
  EXPECT_TRUE(IsPng(png));
  EXPECT_GT(png.size(), 100u);
}

TEST(GraphvizRendererTest, BadDotIsAnErrorThenTheNextRenderWorks) {
  std::string out = "stale";
  std::optional<RenderError> error =
      RenderDot("digraph { a -> ", ImageFormat::kSvg, out);
  ASSERT_TRUE(error.has_value());
  EXPECT_TRUE(error->message.starts_with("graphviz could not read the DOT"))
      << error->message;
  EXPECT_NE(error->message.find("syntax error"), std::string::npos)
      << error->message;
  EXPECT_TRUE(out.empty());
  ASSERT_FALSE(RenderDot("digraph { a -> b }", ImageFormat::kSvg, out));
  bool ok = false;
  EXPECT_NE(SvgText(out, ok).find("a"), std::string::npos);
  EXPECT_TRUE(ok);
}

TEST(GraphvizRendererTest, BadHtmlLabelIsAnError) {
  std::string out;
  std::optional<RenderError> error =
      RenderDot("digraph { a [label=<<B>unclosed>] }", ImageFormat::kSvg, out);
  ASSERT_TRUE(error.has_value());
  EXPECT_NE(error->message.find("Error"), std::string::npos) << error->message;
  EXPECT_TRUE(out.empty());
}

TEST(GraphvizRendererTest, WarningsAreCollectedNotPrinted) {
  std::string out;
  std::vector<std::string> warnings;
  ASSERT_FALSE(RenderDot("digraph { a [shape=nosuchshape] }", ImageFormat::kSvg,
                         out, &warnings));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("nosuchshape"), std::string::npos) << warnings[0];
}

TEST(GraphvizRendererTest, ConcurrentRendersAreSerialised) {
  Plan plan = testing::LoadOk("tests/render/plans/features.xml");
  const std::string dot = testing::Dot(plan);
  std::string expected;
  ASSERT_FALSE(RenderDot(dot, ImageFormat::kSvg, expected));
  std::vector<std::string> results(4);
  std::vector<bool> failed(4, false);
  std::vector<std::thread> threads;
  for (size_t i = 0; i < results.size(); ++i) {
    threads.emplace_back([&, i] {
      failed[i] = RenderDot(dot, ImageFormat::kSvg, results[i]).has_value();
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
