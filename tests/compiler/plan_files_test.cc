// SPDX-License-Identifier: Apache-2.0
// Finding plans under a directory (compiler/plan_files.h).
#include "compiler/plan_files.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace biimaps {
namespace {

TEST(PlanFilesTest, ExcludedPathMatchesPathsAndComponents) {
  const std::vector<std::string> legacy = {"legacy"};
  EXPECT_TRUE(ExcludedPath("legacy/a.xml", legacy));
  EXPECT_TRUE(ExcludedPath("plans/legacy/a.xml", legacy));
  EXPECT_FALSE(ExcludedPath("plans/legacy-2/a.xml", legacy));
  const std::vector<std::string> path = {"plans/*.xml"};
  EXPECT_TRUE(ExcludedPath("plans/a.xml", path));
  EXPECT_FALSE(ExcludedPath("plans/sub/a.xml", path));  // '*' stops at '/'
  EXPECT_FALSE(ExcludedPath("other/plans/a.xml", path));
  const std::vector<std::string> suffix = {"*.generated.xml"};
  EXPECT_TRUE(ExcludedPath("x/y/z.generated.xml", suffix));
  EXPECT_FALSE(ExcludedPath("x/y/z.xml", suffix));
  EXPECT_FALSE(ExcludedPath("x/y/z.xml", {}));
}

TEST(PlanFilesTest, FindsSortedXmlWithoutHiddenOrExcluded) {
  PlanFiles found = FindPlanFiles("tests/data/cli/tree", {});
  ASSERT_FALSE(found.error);
  EXPECT_EQ(found.files, (std::vector<std::string>{
                             "tests/data/cli/tree/a.xml",
                             "tests/data/cli/tree/generated/gen.xml",
                             "tests/data/cli/tree/plans/b.xml",
                             "tests/data/cli/tree/plans/legacy/old.xml",
                             "tests/data/cli/tree/pom.xml",
                         }));
  const std::vector<std::string> globs = {"plans/legacy", "gen*"};
  found = FindPlanFiles("tests/data/cli/tree/", globs);
  EXPECT_EQ(found.files, (std::vector<std::string>{
                             "tests/data/cli/tree/a.xml",
                             "tests/data/cli/tree/plans/b.xml",
                             "tests/data/cli/tree/pom.xml",
                         }));
  found = FindPlanFiles("tests/data/cli/no-such-directory", {});
  ASSERT_TRUE(found.error);
  EXPECT_NE(found.error->find("cannot read directory"), std::string::npos);
}

TEST(PlanFilesTest, RootElementName) {
  EXPECT_EQ(RootElementName("<plan name=\"x\">"), "plan");
  EXPECT_EQ(RootElementName("\xEF\xBB\xBF<?xml version=\"1.0\"?>\n"
                            "<!-- a <comment> -->\n<?pi x?>\n<project>"),
            "project");
  EXPECT_EQ(RootElementName("<plan/>"), "plan");
  EXPECT_EQ(RootElementName("  \n<m:plan\txmlns:m=\"u\">"), "m:plan");
  // Cannot tell: the full parse decides.
  EXPECT_EQ(RootElementName(""), std::nullopt);
  EXPECT_EQ(RootElementName("<!DOCTYPE plan><plan>"), std::nullopt);
  EXPECT_EQ(RootElementName("<!-- never closed"), std::nullopt);
  EXPECT_EQ(RootElementName("<pla"), std::nullopt);
  EXPECT_EQ(RootElementName("not xml"), std::nullopt);
  EXPECT_EQ(RootElementName(std::string("<\0p\0l\0a\0n\0>\0", 12)),
            std::nullopt);  // UTF-16
  EXPECT_EQ(FileRootElementName("tests/data/cli/tree/pom.xml"), "project");
  EXPECT_EQ(FileRootElementName("tests/data/cli/tree/a.xml"), "plan");
  EXPECT_EQ(FileRootElementName("tests/data/cli/no-such.xml"), std::nullopt);
}

}  // namespace
}  // namespace biimaps
