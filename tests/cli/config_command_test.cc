// SPDX-License-Identifier: Apache-2.0
// `biimaps lint` with biimaps.toml (docs/configuration.md): the walk up,
// overrides, --config and --no-config, precedence, and a wrong file
// stopping the run with located findings.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_test_util.h"

namespace biimaps::cli::testing {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
namespace fs = std::filesystem;

// A tree in a fresh temporary directory: a.xml (one warning, an unused
// definition) at the top and in legacy/.
class ConfigTree : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("biimaps_config_cli_" + std::to_string(getpid()));
    fs::remove_all(root_);
    fs::create_directories(root_ / "legacy");
    fs::copy_file("tests/data/cli/tree/a.xml", root_ / "a.xml");
    fs::copy_file("tests/data/cli/tree/a.xml", root_ / "legacy" / "a.xml");
  }
  void TearDown() override { fs::remove_all(root_); }

  void WriteConfig(const std::string& text, const fs::path& where = {}) {
    std::ofstream(root_ / where / "biimaps.toml") << text;
  }
  std::string Path(const std::string& relative) const {
    return (root_ / relative).string();
  }

  fs::path root_;
};

TEST_F(ConfigTree, WerrorFromTheFileAndOverriddenForAPath) {
  WriteConfig(
      "werror = true\n\n[[override]]\nfiles = [\"legacy\"]\nwerror = false\n");
  CliRun top = RunBiimaps({"lint", Path("a.xml")});
  EXPECT_EQ(top.exit_code, 1) << top.out << top.err;
  EXPECT_THAT(top.out, HasSubstr("warning"));
  CliRun legacy = RunBiimaps({"lint", Path("legacy/a.xml")});
  EXPECT_EQ(legacy.exit_code, 0) << legacy.out << legacy.err;
  // Both at once: the run fails for the top one only.
  EXPECT_EQ(RunBiimaps({"lint", Path("legacy/a.xml"), Path("a.xml")}).exit_code,
            1);
  EXPECT_EQ(RunBiimaps({"lint", "--no-config", Path("a.xml")}).exit_code, 0);
}

TEST_F(ConfigTree, DisableAddsUpWithTheCommandLine) {
  WriteConfig("disable = [\"unused-definition\"]\nwerror = true\n");
  CliRun run = RunBiimaps({"lint", Path("a.xml")});
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_THAT(run.out, Not(HasSubstr("warning")));
  // The file's directory search: the nearest file governs each plan.
  WriteConfig("werror = true\n", "legacy");
  CliRun tree = RunBiimaps({"lint", root_.string()});
  EXPECT_EQ(tree.exit_code, 1) << tree.out << tree.err;
  EXPECT_THAT(tree.out, HasSubstr("legacy/a.xml"));
  EXPECT_THAT(tree.out, Not(HasSubstr(Path("a.xml") + ":")));
  CliRun both =
      RunBiimaps({"lint", "--disable", "unused-definition", root_.string()});
  EXPECT_EQ(both.exit_code, 0) << both.out << both.err;
}

TEST_F(ConfigTree, ExcludeAppliesToDirectorySearches) {
  WriteConfig("exclude = [\"legacy\"]\n");
  CliRun run = RunBiimaps({"lint", root_.string()});
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_THAT(run.out, HasSubstr(Path("a.xml")));
  EXPECT_THAT(run.out, Not(HasSubstr("legacy")));
}

TEST_F(ConfigTree, ExplicitConfigIsUsedForEveryPlan) {
  WriteConfig("werror = true\n");
  fs::create_directories(root_ / "other");
  std::ofstream(root_ / "other" / "strict.toml")
      << "disable = [\"BIM402\", \"unused-definition\"]\n";
  const std::string strict = Path("other/strict.toml");
  CliRun run = RunBiimaps({"lint", "--config", strict, Path("a.xml")});
  EXPECT_EQ(run.exit_code, 0) << run.out << run.err;
  CliRun missing =
      RunBiimaps({"lint", "--config", Path("none.toml"), Path("a.xml")});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("none.toml"));
  EXPECT_EQ(
      RunBiimaps({"lint", "--config", strict, "--no-config", Path("a.xml")})
          .exit_code,
      2);
}

TEST_F(ConfigTree, DeepBudgetFromTheFile) {
  fs::copy_file("tests/data/cli/deep-budget.xml", root_ / "deep.xml");
  WriteConfig("deep-budget = 5\n");
  CliRun run = RunBiimaps({"lint", Path("deep.xml")});
  EXPECT_THAT(run.out, HasSubstr("state budget of 5 exhausted"));
  CliRun cli = RunBiimaps({"lint", "--deep-budget", "6", Path("deep.xml")});
  EXPECT_THAT(cli.out, HasSubstr("state budget of 6 exhausted"));
}

TEST_F(ConfigTree, WrongFileStopsTheRunWithEveryFindingLocated) {
  WriteConfig("disabel = [\"BIM402\"]\nwerror = 1\n");
  CliRun run = RunBiimaps({"lint", Path("a.xml")});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  const std::string file = Path("biimaps.toml");
  EXPECT_THAT(run.err, HasSubstr(file + ":1:1: error: unknown key 'disabel'; "
                                        "did you mean 'disable'? [BIM802]"));
  EXPECT_THAT(run.err, HasSubstr(file + ":2:10: error: 'werror' is true or "
                                        "false [BIM803]"));
  EXPECT_THAT(run.err, HasSubstr("nothing linted"));
  WriteConfig("werror = [\n");
  CliRun syntax = RunBiimaps({"lint", Path("a.xml")});
  EXPECT_EQ(syntax.exit_code, 2);
  EXPECT_THAT(syntax.err, HasSubstr("[BIM801]"));
  // --no-config gets past it.
  EXPECT_EQ(RunBiimaps({"lint", "--no-config", Path("a.xml")}).exit_code, 0);
}

}  // namespace
}  // namespace biimaps::cli::testing
