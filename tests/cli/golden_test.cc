// SPDX-License-Identifier: Apache-2.0
// The golden runner: every tests/data/**/NAME.xml (or NAME.bpl) with a
// sibling NAME.expected is one test. It runs `biimaps ARGS` in-process,
// ARGS from NAME.args (one line, split like a shell: quotes and
// backslashes; `{}` is the input's path from the repository root) or
// `lint {}` by default, with colour off, and compares
//   stdout, then "[exit N]", then, if stderr is not empty, "--- stderr"
//   and stderr
// with NAME.expected byte for byte. BIIMAPS_UPDATE_GOLDEN=1 rewrites the
// .expected files instead: to add a case, write NAME.xml (and NAME.args),
// create an empty NAME.expected, run this test with the variable set, and
// review what it wrote.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/cli/cli_test_util.h"
#include "tests/test_files.h"

namespace biimaps::cli {
namespace {

namespace fs = std::filesystem;
using ::biimaps::testing::ReadFile;

struct GoldenCase {
  std::string input;     // from the repository root: tests/data/cli/x.xml
  std::string expected;  // the .expected file, same form
  std::string args;      // the .args file, or "" for the default
  std::string test_name;
};

// For gtest's messages about a parameter.
void PrintTo(const GoldenCase& c, std::ostream* out) { *out << c.input; }

std::string TestName(const std::string& relative) {
  std::string name;
  for (char c : relative) {
    name += std::isalnum(static_cast<unsigned char>(c)) != 0 ? c : '_';
  }
  return name;
}

// Runs at registration time, before any environment: absolute paths.
std::vector<GoldenCase> FindGoldenCases() {
  const fs::path root = BIIMAPS_SOURCE_DIR;
  std::vector<GoldenCase> cases;
  for (const auto& entry :
       fs::recursive_directory_iterator(root / "tests/data")) {
    const fs::path& path = entry.path();
    if (!entry.is_regular_file()) continue;
    if (path.extension() != ".xml" && path.extension() != ".bpl") continue;
    fs::path expected = fs::path(path).replace_extension(".expected");
    if (!fs::exists(expected)) continue;
    fs::path args = fs::path(path).replace_extension(".args");
    GoldenCase c;
    c.input = fs::relative(path, root).generic_string();
    c.expected = fs::relative(expected, root).generic_string();
    if (fs::exists(args)) c.args = fs::relative(args, root).generic_string();
    c.test_name =
        TestName(fs::relative(path, root / "tests/data").generic_string());
    cases.push_back(std::move(c));
  }
  std::sort(cases.begin(), cases.end(),
            [](const GoldenCase& a, const GoldenCase& b) {
              return a.input < b.input;
            });
  return cases;
}

// Shell-like split: white space separates words; '...' is literal; "..."
// allows \" and \\; a backslash outside quotes escapes the next character.
std::vector<std::string> SplitArgs(std::string_view line) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false;
  char quote = 0;
  for (size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quote == '\'') {
      if (c == '\'')
        quote = 0;
      else
        word += c;
    } else if (quote == '"') {
      if (c == '"') {
        quote = 0;
      } else if (c == '\\' && i + 1 < line.size() &&
                 (line[i + 1] == '"' || line[i + 1] == '\\')) {
        word += line[++i];
      } else {
        word += c;
      }
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (in_word) words.push_back(std::move(word));
      word.clear();
      in_word = false;
    } else {
      in_word = true;
      if (c == '\'' || c == '"') {
        quote = c;
      } else if (c == '\\' && i + 1 < line.size()) {
        word += line[++i];
      } else {
        word += c;
      }
    }
  }
  if (in_word) words.push_back(std::move(word));
  return words;
}

std::vector<std::string> CaseArgs(const GoldenCase& c) {
  std::string line = "lint {}";
  if (!c.args.empty()) {
    line = ReadFile(c.args);
    line = line.substr(0, line.find('\n'));
  }
  std::vector<std::string> args = SplitArgs(line);
  for (std::string& arg : args) {
    for (size_t at = arg.find("{}"); at != std::string::npos;
         at = arg.find("{}", at + c.input.size())) {
      arg.replace(at, 2, c.input);
    }
  }
  return args;
}

std::string Transcript(const testing::CliRun& run) {
  std::string text = run.out;
  if (!text.empty() && text.back() != '\n') text += '\n';
  text += "[exit " + std::to_string(run.exit_code) + "]\n";
  if (!run.err.empty()) {
    text += "--- stderr\n" + run.err;
    if (text.back() != '\n') text += '\n';
  }
  return text;
}

class GoldenTest : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenTest, OutputMatchesExpected) {
  const GoldenCase& c = GetParam();
  std::string actual = Transcript(testing::RunBiimaps(CaseArgs(c)));
  const char* update = std::getenv("BIIMAPS_UPDATE_GOLDEN");
  if (update != nullptr && std::string_view(update) == "1") {
    std::ofstream(c.expected, std::ios::binary) << actual;
    std::cout << "updated " << c.expected << '\n';
    return;
  }
  EXPECT_EQ(ReadFile(c.expected), actual)
      << c.expected << " differs from the output of `biimaps "
      << (c.args.empty() ? "lint {}" : "ARGS of " + c.args)
      << "`; if the new output is right, rerun with BIIMAPS_UPDATE_GOLDEN=1";
}

INSTANTIATE_TEST_SUITE_P(Corpus, GoldenTest,
                         ::testing::ValuesIn(FindGoldenCases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& info) {
                           return info.param.test_name;
                         });

TEST(GoldenRunnerTest, SplitsArgumentsLikeAShell) {
  EXPECT_EQ(SplitArgs("lint  --format json {}"),
            (std::vector<std::string>{"lint", "--format", "json", "{}"}));
  EXPECT_EQ(SplitArgs(R"(a 'b c' "d \"e\"" f\ g '')"),
            (std::vector<std::string>{"a", "b c", "d \"e\"", "f g", ""}));
  EXPECT_EQ(SplitArgs(""), std::vector<std::string>{});
}

TEST(GoldenRunnerTest, FindsTheCliCases) {
  std::vector<GoldenCase> cases = FindGoldenCases();
  auto has = [&](const std::string& input) {
    return std::any_of(cases.begin(), cases.end(),
                       [&](const GoldenCase& c) { return c.input == input; });
  };
  EXPECT_TRUE(has("tests/data/cli/text-output.xml"));
  EXPECT_TRUE(has("tests/data/cli/json-output.xml"));
}

}  // namespace
}  // namespace biimaps::cli
