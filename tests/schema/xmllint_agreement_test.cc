// SPDX-License-Identifier: Apache-2.0
// A second, independent validator in the suite: libxml2's xmllint, run on
// every .xml file under plans/ and tests/data/, must agree with the biimaps
// front end on schema validity:
//
//   xmllint --noout --nonet --schema schema/biimaps.xsd FILE  exits 0
//   <=>  biimaps reports none of BIM001-BIM005 for FILE.
//
// Files where biimaps refuses by policy something XML Schema allows are
// listed in kPolicyFiles with the reason; for those the test asserts the
// code biimaps gives instead. Nothing else is left out.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"
#include "schema/plan_schema.h"
#include "tests/test_files.h"

namespace biimaps::schema {
namespace {

namespace fs = std::filesystem;
using ::biimaps::testing::RepositoryXmlFiles;

struct PolicyFile {
  std::string_view path;  // relative to the repository root
  Code code;              // what biimaps reports instead of validating
  std::string_view reason;
};

constexpr std::string_view kDoctypeReason =
    "biimaps refuses every DOCTYPE (BIM003) before validating; to xmllint "
    "--nonet a DTD is legal XML that it reads (or skips) and then validates "
    "the rest";

constexpr std::array kPolicyFiles = {
    PolicyFile{"tests/data/frontend/bim002-unknown-suppress-code.xml",
               Code::kSchemaViolation,
               "the XSD only checks the BIMnnn pattern of suppress codes; "
               "biimaps also checks the code is in its table"},
    PolicyFile{"tests/data/frontend/bim003-doctype-after-comment.xml",
               Code::kForbiddenConstruct, kDoctypeReason},
    PolicyFile{"tests/data/frontend/bim003-doctype-internal-subset.xml",
               Code::kForbiddenConstruct, kDoctypeReason},
    PolicyFile{"tests/data/frontend/bim003-doctype-only.xml",
               Code::kForbiddenConstruct, kDoctypeReason},
    PolicyFile{"tests/data/frontend/bim003-external-dtd.xml",
               Code::kForbiddenConstruct, kDoctypeReason},
    PolicyFile{"tests/data/hostile/xxe-parameter-entity.xml",
               Code::kForbiddenConstruct, kDoctypeReason},
    PolicyFile{"tests/data/hostile/quadratic-blowup.xml",
               Code::kForbiddenConstruct, kDoctypeReason},
    PolicyFile{"tests/data/hostile/doctype-utf32be-no-bom.xml",
               Code::kForbiddenConstruct, kDoctypeReason},
    PolicyFile{"tests/data/hostile/control-character-in-name.xml",
               Code::kSchemaViolation,
               "a plan's text holds no control characters (docs/limits.md: "
               "what a binary plan can hold), which the XSD's types allow"},
    PolicyFile{"tests/data/hostile/long-name.xml", Code::kLimitExceeded,
               "name length is a front-end limit (docs/limits.md), not part "
               "of the XSD's Name type"},
};

const PolicyFile* FindPolicy(std::string_view relative) {
  for (const PolicyFile& p : kPolicyFiles) {
    if (p.path == relative) return &p;
  }
  return nullptr;
}

fs::path SourceDir() { return fs::path(BIIMAPS_SOURCE_DIR); }

bool HaveXmllint() {
  return std::system("xmllint --version >/dev/null 2>&1") == 0;
}

std::string ShellQuote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') {
      out += "'\\''";
    } else {
      out += c;
    }
  }
  return out + "'";
}

struct XmllintResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr, for failure messages
};

XmllintResult RunXmllint(const fs::path& file) {
  std::string command =
      "xmllint --noout --nonet --schema " +
      ShellQuote((SourceDir() / "schema/biimaps.xsd").string()) + " " +
      ShellQuote(file.string()) + " 2>&1";
  XmllintResult result;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
    // Keep failure messages short: a hostile file can make xmllint chatty.
    if (result.output.size() < 4000) result.output.append(buffer.data(), n);
  }
  int status = pclose(pipe);
  if (status != -1 && WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  return result;
}

struct BiimapsResult {
  std::vector<Diagnostic> document;  // BIM001-BIM005
  std::string summary;               // every diagnostic, one per line
};

BiimapsResult RunBiimaps(const fs::path& file) {
  DiagnosticList list;
  LoadResult loaded = LoadPlan(file.string(), list);
  BiimapsResult result;
  if (!loaded.status.ok()) result.summary = loaded.status.message() + "\n";
  for (const Diagnostic& d : list.items()) {
    result.summary += std::to_string(d.loc.line) + ":" +
                      std::to_string(d.loc.column) + ": " + CodeName(d.code) +
                      ": " + d.message + "\n";
    if (static_cast<int>(d.code) >= 1 && static_cast<int>(d.code) <= 5) {
      result.document.push_back(d);
    }
  }
  return result;
}

std::string TestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name;
  for (char c : info.param) {
    name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  }
  return name;
}

class XmllintAgreementTest : public ::testing::TestWithParam<std::string> {};

TEST_P(XmllintAgreementTest, SameVerdictOnSchemaValidity) {
  if (!HaveXmllint()) {
    GTEST_SKIP() << "xmllint is not installed";
  }
  const std::string& relative = GetParam();
  const fs::path file = SourceDir() / relative;
  XmllintResult xmllint = RunXmllint(file);
  ASSERT_GE(xmllint.exit_code, 0) << "could not run xmllint on " << relative;
  BiimapsResult biimaps = RunBiimaps(file);

  if (const PolicyFile* policy = FindPolicy(relative)) {
    ASSERT_FALSE(biimaps.document.empty())
        << relative << " is listed as refused by policy (" << policy->reason
        << ") but biimaps accepted it:\n"
        << biimaps.summary;
    EXPECT_EQ(CodeName(biimaps.document.front().code), CodeName(policy->code))
        << relative << ": " << policy->reason << "\n"
        << biimaps.summary;
    return;
  }
  const bool xmllint_valid = xmllint.exit_code == 0;
  const bool biimaps_valid = biimaps.document.empty();
  EXPECT_EQ(xmllint_valid, biimaps_valid)
      << relative << "\nxmllint (exit " << xmllint.exit_code << "):\n"
      << xmllint.output << "biimaps:\n"
      << biimaps.summary;
}

INSTANTIATE_TEST_SUITE_P(AllPlans, XmllintAgreementTest,
                         ::testing::ValuesIn(RepositoryXmlFiles()), TestName);

// The walk above must not pass vacuously: the example plans and both
// corpora are there, and every policy entry names a file that exists.
TEST(XmllintAgreementCoverageTest, FindsThePlansAndTheCorpora) {
  std::vector<std::string> files = RepositoryXmlFiles();
  for (std::string_view must :
       {"plans/loch-earn.xml", "plans/figure2-waypoint.xml",
        "tests/data/frontend/bim101-duplicate-goal-name.xml",
        "tests/data/hostile/billion-laughs.xml"}) {
    EXPECT_NE(std::find(files.begin(), files.end(), must), files.end()) << must;
  }
  for (const PolicyFile& p : kPolicyFiles) {
    EXPECT_TRUE(fs::is_regular_file(SourceDir() / p.path)) << p.path;
  }
}

}  // namespace
}  // namespace biimaps::schema
