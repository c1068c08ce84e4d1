// SPDX-License-Identifier: Apache-2.0
// `biimaps render --view map` and `biimaps sim --replay`, run in-process:
// the files they write are map/'s output, bad input gets located
// diagnostics and no file, and the options that do not fit are refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/cli/cli_test_util.h"
#include "tests/render/render_test_util.h"

using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace biimaps::cli {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::RunBiimaps;

class MapCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("biimaps-map-cmd-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const char* name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(MapCommandTest, SvgIsTheGolden) {
  CliRun run = RunBiimaps({"render", "plans/loch-earn.xml", "--view", "map"});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out,
            render::testing::ReadFile("tests/map/golden/loch-earn.svg"));
  run = RunBiimaps({"render", "plans/loch-earn.xml", "--view", "map", "-T",
                    "svg", "-o", Path("m.svg")});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(render::testing::ReadFile(Path("m.svg")),
            render::testing::ReadFile("tests/map/golden/loch-earn.svg"));
}

TEST_F(MapCommandTest, PngIsAPngAndTheSameTwice) {
  for (const char* name : {"a.png", "b.png"}) {
    CliRun run = RunBiimaps({"render", "plans/minefield-crossing.xml", "--view",
                             "map", "-T", "png", "-o", Path(name)});
    EXPECT_EQ(run.exit_code, 0) << run.err;
  }
  const std::string png = render::testing::ReadFile(Path("a.png"));
  EXPECT_THAT(png, StartsWith(std::string("\x89PNG\r\n\x1a\n", 8)));
  EXPECT_TRUE(png == render::testing::ReadFile(Path("b.png")));
}

TEST_F(MapCommandTest, BadInputGetsLocatedDiagnosticsAndNoFile) {
  CliRun run = RunBiimaps({"render", "tests/render/plans/errors.xml", "--view",
                           "map", "-o", Path("bad.svg")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err,
              HasSubstr("tests/render/plans/errors.xml:8:21: error: "
                        "reference to unknown goal 'Launch' [BIM103]"));
  EXPECT_FALSE(fs::exists(Path("bad.svg")));
}

TEST_F(MapCommandTest, LintMarksFindingsOnTheMap) {
  CliRun run = RunBiimaps({"render", "tests/render/plans/errors.xml", "--view",
                           "map", "--lint", "-o", Path("lint.svg")});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_THAT(run.err, HasSubstr("[BIM103]"));
  const std::string svg = render::testing::ReadFile(Path("lint.svg"));
  EXPECT_THAT(svg, HasSubstr("class=\"goal lawnmower error\""));
  EXPECT_THAT(svg, HasSubstr("Leg [BIM103]"));
  EXPECT_THAT(svg, HasSubstr("lint: 1 error, 0 warnings"));
}

TEST_F(MapCommandTest, TreeOptionsAndDotAreRefused) {
  CliRun run = RunBiimaps(
      {"render", "plans/loch-earn.xml", "--view", "map", "-T", "dot"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("--view map draws -T svg or -T png"));
  run = RunBiimaps(
      {"render", "plans/loch-earn.xml", "--view", "map", "--depth", "1"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("are for the tree view"));
  run = RunBiimaps(
      {"render", "plans/loch-earn.xml", "--view", "map", "-T", "png"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("PNG output needs -o FILE"));
}

TEST_F(MapCommandTest, SimWritesTheReplay) {
  for (const char* name : {"r.svg", "r.html"}) {
    CliRun run = RunBiimaps(
        {"sim", "plans/loch-earn.xml", "--seed", "2", "--replay", Path(name)});
    EXPECT_EQ(run.exit_code, 0) << run.err;
    EXPECT_THAT(run.out, HasSubstr("mines"));
  }
  EXPECT_THAT(render::testing::ReadFile(Path("r.svg")),
              StartsWith("<svg xmlns="));
  EXPECT_THAT(render::testing::ReadFile(Path("r.html")),
              StartsWith("<!DOCTYPE html>"));
}

TEST_F(MapCommandTest, ReplayOfAnotherKindIsRefused) {
  CliRun run =
      RunBiimaps({"sim", "plans/loch-earn.xml", "--replay", Path("r.png")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("is neither .svg nor .html"));
  EXPECT_FALSE(fs::exists(Path("r.png")));
  run = RunBiimaps(
      {"sim", "plans/loch-earn.xml", "--replay", Path("no-such-dir/r.svg")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("error: "));
}

}  // namespace
}  // namespace biimaps::cli
