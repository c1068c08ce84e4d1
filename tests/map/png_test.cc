// SPDX-License-Identifier: Apache-2.0
// PNG through librsvg and cairo: a real PNG of the SVG's size, the same
// bytes every time, and a located failure for SVG it cannot read.
#include "map/png.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "map/map_view.h"
#include "tests/render/render_test_util.h"

namespace biimaps::map {
namespace {

using ::testing::HasSubstr;

uint32_t BigEndian32(const std::string& bytes, size_t at) {
  uint32_t v = 0;
  for (size_t i = 0; i < 4; ++i) {
    v = (v << 8) | static_cast<uint8_t>(bytes.at(at + i));
  }
  return v;
}

// The PNG signature, then IHDR (width and height) first.
void ExpectPng(const std::string& png, uint32_t width, uint32_t height) {
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(BigEndian32(png, 16), width);
  EXPECT_EQ(BigEndian32(png, 20), height);
  EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
}

TEST(PngTest, TheMapAsPngAtItsOwnSize) {
  const Plan plan = render::testing::LoadOk("plans/loch-earn.xml");
  const std::string svg = WriteMapSvg(plan, {});
  // <svg ... width="W" height="H": the map's pixel size.
  const size_t w = svg.find("width=\"") + 7;
  const size_t h = svg.find("height=\"") + 8;
  const auto width = static_cast<uint32_t>(std::stod(svg.substr(w)) + 0.999);
  const auto height = static_cast<uint32_t>(std::stod(svg.substr(h)) + 0.999);
  std::string png;
  ASSERT_TRUE(SvgToPng(svg, png).ok());
  ExpectPng(png, width, height);
  std::string again;
  ASSERT_TRUE(SvgToPng(svg, again).ok());
  EXPECT_TRUE(png == again) << "two renderings of one SVG differ";
}

TEST(PngTest, SvgItCannotReadIsAnError) {
  std::string png = "left over";
  const Status error = SvgToPng("<svg><unclosed", png);
  ASSERT_FALSE(error.ok());
  EXPECT_EQ(error.code(), StatusCode::kRenderError);
  EXPECT_THAT(error.message(), HasSubstr("librsvg could not read the SVG"));
  EXPECT_TRUE(png.empty());
}

TEST(PngTest, SvgWithoutASizeIsAnError) {
  std::string png;
  const Status error = SvgToPng(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"0\" height=\"0\"/>",
      png);
  ASSERT_FALSE(error.ok());
  EXPECT_THAT(error.message(), HasSubstr("no usable pixel size"));
}

}  // namespace
}  // namespace biimaps::map
