// docs/diagnostics.md is generated: it must equal
// `biimaps rules --format markdown` exactly.
#include <gtest/gtest.h>

#include <string>

#include "tests/cli/cli_test_util.h"
#include "tests/test_files.h"

namespace biimaps::cli {
namespace {

using ::biimaps::testing::ReadFile;
using ::biimaps::testing::SourcePath;

// "line N: expected ... / actual ..." for the first difference.
std::string FirstDifference(const std::string& committed,
                            const std::string& generated) {
  size_t at = 0;
  while (at < committed.size() && at < generated.size() &&
         committed[at] == generated[at]) {
    ++at;
  }
  auto line_of = [](const std::string& text, size_t pos) {
    size_t begin = text.rfind('\n', pos == 0 ? 0 : pos - 1);
    begin = begin == std::string::npos ? 0 : begin + 1;
    return text.substr(begin, text.find('\n', begin) - begin);
  };
  size_t line = 1 + static_cast<size_t>(std::count(
                        committed.begin(),
                        committed.begin() + static_cast<long>(at), '\n'));
  return "first difference at line " + std::to_string(line) +
         ":\n  committed: " + line_of(committed, at) +
         "\n  generated: " + line_of(generated, at);
}

TEST(DocsTest, DiagnosticsMdIsGenerated) {
  testing::CliRun run = testing::RunBiimaps({"rules", "--format", "markdown"});
  ASSERT_EQ(run.exit_code, 0);
  const std::string committed = ReadFile(SourcePath("docs/diagnostics.md"));
  EXPECT_TRUE(committed == run.out)
      << "docs/diagnostics.md is out of date with compiler/diagnostics.def "
         "and compiler/rule_help.def; regenerate it with\n"
         "  biimaps rules --format markdown > docs/diagnostics.md\n"
      << FirstDifference(committed, run.out);
}

}  // namespace
}  // namespace biimaps::cli
