// SPDX-License-Identifier: Apache-2.0
// `biimaps render`, run in-process.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/draw_module.h"
#include "tests/cli/draw_module_env.h"
#include "tests/render/render_test_util.h"
#include "tests/render/svg_check.h"

using ::testing::HasSubstr;
using ::testing::Not;

namespace biimaps::cli {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

CliRun Biimaps(const std::vector<std::string>& args) {
  std::ostringstream out;
  std::ostringstream err;
  CliRun run;
  run.exit_code = RunCli(args, Io{out, err, false, false});
  run.out = out.str();
  run.err = err.str();
  return run;
}

class RenderCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("biimaps-render-cmd-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const char* name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

constexpr const char* kFeatures = "tests/render/plans/features.xml";

TEST_F(RenderCommandTest, DotToStdoutIsTheWritersOutput) {
  CliRun run = Biimaps({"render", kFeatures});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(run.out,
            render::testing::ReadFile("tests/render/golden/features.dot"));
}

TEST_F(RenderCommandTest, SvgToStdout) {
  CliRun run = Biimaps({"render", kFeatures, "-T", "svg"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  bool ok = false;
  const std::string text = render::testing::SvgText(run.out, ok);
  EXPECT_TRUE(ok);
  EXPECT_THAT(text, HasSubstr("Feature tour"));
}

TEST_F(RenderCommandTest, PngToAFile) {
  CliRun run = Biimaps(
      {"render", "plans/loch-earn.xml", "-T", "png", "-o", Path("l.png")});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_TRUE(render::testing::IsPng(render::testing::ReadFile(Path("l.png"))));
}

TEST_F(RenderCommandTest, PngNeedsAnOutputFile) {
  CliRun run = Biimaps({"render", kFeatures, "-T", "png"});
  EXPECT_EQ(run.exit_code, kExitUsage);
  EXPECT_EQ(run.err, "error: PNG output needs -o FILE (it is binary)\n");
  EXPECT_EQ(run.out, "");
}

TEST_F(RenderCommandTest, FrontEndErrorsRenderNothing) {
  CliRun run = Biimaps({"render", "tests/render/plans/errors.xml", "-T", "svg",
                        "-o", Path("e.svg")});
  EXPECT_EQ(run.exit_code, kExitFindings);
  EXPECT_THAT(run.err,
              HasSubstr("tests/render/plans/errors.xml:8:21: error: reference "
                        "to unknown goal 'Launch' [BIM103]"))
      << run.err;
  EXPECT_EQ(run.out, "");
  EXPECT_FALSE(fs::exists(Path("e.svg")));
}

TEST_F(RenderCommandTest, LintErrorsRenderNothing) {
  CliRun run = Biimaps(
      {"render", "tests/render/plans/lint-errors.xml", "-o", Path("d.dot")});
  EXPECT_EQ(run.exit_code, kExitFindings);
  EXPECT_THAT(run.err, HasSubstr("[BIM201]")) << run.err;
  EXPECT_FALSE(fs::exists(Path("d.dot")));
}

TEST_F(RenderCommandTest, LintDrawsTheFrontEndErrors) {
  CliRun run = Biimaps({"render", "tests/render/plans/errors.xml", "--lint",
                        "-T", "svg", "-o", Path("e.svg")});
  EXPECT_EQ(run.exit_code, kExitFindings);
  EXPECT_THAT(run.err, HasSubstr("[BIM103]")) << run.err;
  bool ok = false;
  const std::string text =
      render::testing::SvgText(render::testing::ReadFile(Path("e.svg")), ok);
  ASSERT_TRUE(ok);
  EXPECT_THAT(text, HasSubstr("✖ BIM103"));
  EXPECT_THAT(text,
              HasSubstr("BIM103 error: reference to unknown goal 'Launch'"));
  EXPECT_THAT(text, HasSubstr("lint: 1 error"));
}

TEST_F(RenderCommandTest, LintDrawsTheLinterFindings) {
  CliRun run =
      Biimaps({"render", "tests/render/plans/lint-errors.xml", "--lint"});
  EXPECT_EQ(run.exit_code, kExitFindings);
  EXPECT_THAT(run.out, HasSubstr("BIM201"));
  EXPECT_THAT(run.out, HasSubstr("BIM301"));
  EXPECT_THAT(run.out, HasSubstr("fillcolor=\"#fadbd8\", color=\"#c0392b\""));
}

TEST_F(RenderCommandTest, LintOnACleanPlanSaysSo) {
  CliRun run = Biimaps({"render", "plans/figure2-waypoint.xml", "--lint"});
  EXPECT_EQ(run.exit_code, kExitOk) << run.err;
  EXPECT_THAT(run.out, HasSubstr("lint: no findings"));
}

TEST_F(RenderCommandTest, ViewOptions) {
  CliRun run = Biimaps({"render", kFeatures, "--focus", "Return", "--depth",
                        "1", "--rankdir", "LR", "--no-operations"});
  EXPECT_EQ(run.exit_code, kExitOk) << run.err;
  EXPECT_THAT(run.out, HasSubstr("rankdir=LR"));
  EXPECT_THAT(run.out, HasSubstr("focus: Return"));
  EXPECT_THAT(run.out, HasSubstr("folded below depth 1"));
  EXPECT_THAT(run.out, Not(HasSubstr("waypoint dock (-5, 0, 0)</FONT>")));
}

// A plan of more goals than --max-nodes is folded, with a note that says
// how; what the user asks for (--depth, --focus, --max-nodes 0) wins.
TEST_F(RenderCommandTest, BigPlanIsFoldedWithANote) {
  CliRun run = Biimaps({"render", kFeatures, "--max-nodes", "10"});
  EXPECT_EQ(run.exit_code, kExitOk) << run.err;
  EXPECT_THAT(run.err, HasSubstr(std::string(kFeatures) + ":"));
  EXPECT_THAT(run.err, HasSubstr("note: the plan has 11 goals, more than "
                                 "--max-nodes 10 allows in one drawing: "
                                 "drawn folded below depth 1 (9 nodes) "
                                 "[BIM901]"));
  EXPECT_THAT(run.err, HasSubstr("--focus GOAL"));
  EXPECT_THAT(run.out, HasSubstr("folded below depth 1 to stay readable"));
  EXPECT_THAT(run.out, HasSubstr("c1 ["));  // Survey's legs, one group
  for (std::vector<std::string> chosen :
       {std::vector<std::string>{"--depth", "2"},
        {"--focus", "Survey"},
        {"--max-nodes", "0"},
        {"--max-nodes", "11"}}) {
    std::vector<std::string> args = {"render", kFeatures, "--max-nodes", "3"};
    if (chosen[0] == "--max-nodes") args.resize(2);
    args.insert(args.end(), chosen.begin(), chosen.end());
    CliRun asked = Biimaps(args);
    EXPECT_EQ(asked.exit_code, kExitOk) << asked.err;
    EXPECT_EQ(asked.err, "") << chosen[0];
    EXPECT_THAT(asked.out, Not(HasSubstr("to stay readable"))) << chosen[0];
  }
  EXPECT_EQ(Biimaps({"render", kFeatures, "--max-nodes", "11"}).out,
            Biimaps({"render", kFeatures}).out);
}

TEST_F(RenderCommandTest, MaxNodesIsForTheTree) {
  CliRun run = Biimaps({"render", kFeatures, "--view", "map", "--max-nodes",
                        "5", "-o", Path("map.svg")});
  EXPECT_EQ(run.exit_code, kExitUsage);
  EXPECT_THAT(run.err, HasSubstr("--max-nodes"));
  EXPECT_FALSE(fs::exists(Path("map.svg")));
}

// Without the drawing module SVG and PNG fail with its path (exit 2, no
// file); DOT never needs it.
TEST_F(RenderCommandTest, MissingDrawModuleIsNamed) {
  const std::string saved = DrawModulePath();
  const std::string absent = Path("no-such/biimaps_draw.so");
  ::setenv("BIIMAPS_DRAW_MODULE", absent.c_str(), 1);
  CliRun svg = Biimaps({"render", kFeatures, "-T", "svg", "-o", Path("a.svg")});
  CliRun png = Biimaps(
      {"render", kFeatures, "--view", "map", "-T", "png", "-o", Path("a.png")});
  CliRun dot = Biimaps({"render", kFeatures});
  ::setenv("BIIMAPS_DRAW_MODULE", saved.c_str(), 1);
  EXPECT_EQ(svg.exit_code, kExitUsage);
  EXPECT_THAT(svg.err, HasSubstr("cannot load the drawing module " + absent));
  EXPECT_FALSE(fs::exists(Path("a.svg")));
  EXPECT_EQ(png.exit_code, kExitUsage);
  EXPECT_THAT(png.err, HasSubstr(absent));
  EXPECT_FALSE(fs::exists(Path("a.png")));
  EXPECT_EQ(dot.exit_code, kExitOk) << dot.err;
  // A shared library that is not a drawing module is refused too.
  const char* zlib = "/lib/x86_64-linux-gnu/libz.so.1";  // xerces needs it
  if (!fs::exists(zlib)) GTEST_SKIP() << "no " << zlib;
  ::setenv("BIIMAPS_DRAW_MODULE", zlib, 1);
  CliRun other = Biimaps({"render", kFeatures, "-T", "svg"});
  ::setenv("BIIMAPS_DRAW_MODULE", saved.c_str(), 1);
  EXPECT_EQ(other.exit_code, kExitUsage);
  EXPECT_THAT(other.err, HasSubstr("is not a biimaps drawing module"));
}

TEST_F(RenderCommandTest, UnknownFocusGoal) {
  CliRun run = Biimaps({"render", kFeatures, "--focus", "Nope"});
  EXPECT_EQ(run.exit_code, kExitUsage);
  EXPECT_EQ(run.err, "error: --focus: no goal named 'Nope'\n");
  EXPECT_EQ(run.out, "");
}

TEST_F(RenderCommandTest, BadOptionValues) {
  EXPECT_EQ(Biimaps({"render", kFeatures, "-T", "gif"}).exit_code, kExitUsage);
  EXPECT_EQ(Biimaps({"render", kFeatures, "--rankdir", "BT"}).exit_code,
            kExitUsage);
  EXPECT_EQ(Biimaps({"render", kFeatures, "--depth", "-1"}).exit_code,
            kExitUsage);
}

TEST_F(RenderCommandTest, IoFailures) {
  CliRun missing = Biimaps({"render", Path("absent.xml")});
  EXPECT_EQ(missing.exit_code, kExitUsage);
  EXPECT_TRUE(missing.err.starts_with("error: cannot open")) << missing.err;
  CliRun unwritable =
      Biimaps({"render", kFeatures, "-o", Path("no/such/dir/x.dot")});
  EXPECT_EQ(unwritable.exit_code, kExitUsage);
  EXPECT_TRUE(unwritable.err.starts_with("error: cannot")) << unwritable.err;
}

TEST_F(RenderCommandTest, OutputFileIsReplaced) {
  std::ofstream(Path("x.dot")) << "old";
  CliRun run = Biimaps({"render", kFeatures, "-o", Path("x.dot")});
  EXPECT_EQ(run.exit_code, kExitOk) << run.err;
  EXPECT_EQ(render::testing::ReadFile(Path("x.dot")),
            render::testing::ReadFile("tests/render/golden/features.dot"));
}

}  // namespace
}  // namespace biimaps::cli
