// SPDX-License-Identifier: Apache-2.0
// Every plan in plans/ (and the render tests' own plans) through the
// whole renderer: the `dot` program accepts our DOT without a word, the
// in-process SVG is well-formed and names every goal, and the PNG is one.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "render/graphviz_renderer.h"
#include "tests/render/render_test_util.h"
#include "tests/render/svg_check.h"

namespace biimaps::render {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> PlanFiles() {
  std::vector<std::string> files;
  for (const char* dir : {"plans", "tests/render/plans"}) {
    for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() == ".xml")
        files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// The plan in `path`; front-end errors are fine as long as there is a
// plan (the renderer must draw those too, for --lint).
std::optional<Plan> Load(const std::string& path) {
  DiagnosticList list;
  return schema::LoadPlan(path, list).plan;
}

class PlansRenderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("biimaps-render-test-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(PlansRenderTest, TheLochEarnAndMinefieldPlansAreThere) {
  const std::vector<std::string> files = PlanFiles();
  EXPECT_NE(std::find(files.begin(), files.end(), "plans/loch-earn.xml"),
            files.end());
  EXPECT_NE(
      std::find(files.begin(), files.end(), "plans/minefield-crossing.xml"),
      files.end());
}

TEST_F(PlansRenderTest, DotProgramAcceptsOurDot) {
  if (!fs::exists("/usr/bin/dot")) {
    GTEST_SKIP() << "no /usr/bin/dot";
  }
  for (const std::string& file : PlanFiles()) {
    SCOPED_TRACE(file);
    std::optional<Plan> plan = Load(file);
    ASSERT_TRUE(plan.has_value());
    const fs::path in = dir_ / "plan.dot";
    const fs::path out = dir_ / "plan.svg";
    const fs::path err = dir_ / "stderr.txt";
    std::ofstream(in, std::ios::binary) << testing::Dot(*plan);
    const std::string command = "/usr/bin/dot -Tsvg '" + in.string() +
                                "' -o '" + out.string() + "' 2> '" +
                                err.string() + "'";
    EXPECT_EQ(std::system(command.c_str()), 0);
    EXPECT_EQ(testing::ReadFile(err.string()), "");
    bool ok = false;
    (void)testing::SvgText(testing::ReadFile(out.string()), ok);
    EXPECT_TRUE(ok);
  }
}

TEST_F(PlansRenderTest, InProcessSvgNamesEveryGoal) {
  for (const std::string& file : PlanFiles()) {
    SCOPED_TRACE(file);
    std::optional<Plan> plan = Load(file);
    ASSERT_TRUE(plan.has_value());
    std::string svg;
    std::vector<std::string> warnings;
    ASSERT_TRUE(
        RenderDot(testing::Dot(*plan), ImageFormat::kSvg, svg, &warnings).ok());
    EXPECT_TRUE(warnings.empty()) << warnings.front();
    bool ok = false;
    const std::string text = testing::SvgText(svg, ok);
    EXPECT_TRUE(ok);
    for (const std::string& name : testing::MissingNames(*plan, text)) {
      ADD_FAILURE() << "no '" << name << "' in the SVG";
    }
  }
}

TEST_F(PlansRenderTest, InProcessPngIsAPng) {
  for (const std::string& file : PlanFiles()) {
    SCOPED_TRACE(file);
    std::optional<Plan> plan = Load(file);
    ASSERT_TRUE(plan.has_value());
    std::string png;
    ASSERT_TRUE(RenderDot(testing::Dot(*plan), ImageFormat::kPng, png).ok());
    EXPECT_TRUE(testing::IsPng(png));
  }
}

}  // namespace
}  // namespace biimaps::render
