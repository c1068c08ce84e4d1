// SPDX-License-Identifier: Apache-2.0
// lint and compile hand their last plan to the slot that is never freed
// (cli/exit_keep.h): the plan kept is the one just built, a later run
// replaces it, and a run that built none leaves none.
#include "cli/exit_keep.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/cli/cli_test_util.h"
#include "tests/test_plan_parse.h"

namespace biimaps::cli {
namespace {

using testing::RunBiimaps;

// The kept plan is `path`'s: as many goals, the same first and last names.
void ExpectKept(const std::string& path) {
  const Plan expected = biimaps::testing::LoadOk(path);
  const Plan* kept = KeptUntilExit();
  ASSERT_NE(kept, nullptr) << path;
  ASSERT_EQ(kept->goals.size(), expected.goals.size()) << path;
  ASSERT_FALSE(expected.goals.empty());
  EXPECT_EQ(kept->goals.front().name, expected.goals.front().name);
  EXPECT_EQ(kept->goals.back().name, expected.goals.back().name);
}

TEST(ExitKeepTest, LintKeepsTheLastFilesPlan) {
  ASSERT_NE(biimaps::testing::LoadOk("plans/loch-earn.xml").goals.size(),
            biimaps::testing::LoadOk("plans/mcm-4auv.xml").goals.size());
  ASSERT_EQ(RunBiimaps({"lint", "--no-deep", "plans/loch-earn.xml"}).exit_code,
            0);
  ExpectKept("plans/loch-earn.xml");
  ASSERT_EQ(RunBiimaps({"lint", "--no-deep", "plans/loch-earn.xml",
                        "plans/mcm-4auv.xml"})
                .exit_code,
            0);
  ExpectKept("plans/mcm-4auv.xml");
}

TEST(ExitKeepTest, LintOfAFileWithoutAPlanKeepsNone) {
  ASSERT_EQ(RunBiimaps({"lint", "--no-deep", "plans/loch-earn.xml"}).exit_code,
            0);
  ASSERT_NE(KeptUntilExit(), nullptr);
  EXPECT_NE(RunBiimaps({"lint", "plans/no-such-plan.xml"}).exit_code, 0);
  EXPECT_EQ(KeptUntilExit(), nullptr);
}

class ExitKeepCompileTest : public testing::ScratchDirTest {
 protected:
  ExitKeepCompileTest() : ScratchDirTest("exit-keep") {}
};

TEST_F(ExitKeepCompileTest, CompileKeepsItsPlan) {
  KeepUntilExit(std::shared_ptr<const Plan>());
  ASSERT_EQ(KeptUntilExit(), nullptr);
  const std::string out = Path("mcm.bpl");
  ASSERT_EQ(RunBiimaps({"compile", "plans/mcm-4auv.xml", "-o", out}).exit_code,
            0);
  ExpectKept("plans/mcm-4auv.xml");
}

}  // namespace
}  // namespace biimaps::cli
