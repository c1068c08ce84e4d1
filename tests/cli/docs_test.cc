// SPDX-License-Identifier: Apache-2.0
// docs/diagnostics.md is generated: it must equal
// `biimaps rules --format markdown` exactly. And every citation in the
// repository points at a section of its own docs that exists.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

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

// ---- citations: the repository explains itself.
//
// Code and docs cite the repository's own docs, by file and section
// heading, e.g. (docs/design.md, "Goal ids") or, between docs, a link
// [design.md, "Goal ids"](design.md#goal-ids). A clone has nothing else:
// no project brief, no issue tracker, nothing outside the checkout. So
// no file may cite the brief's numbered sections, a path outside the
// checkout or an issue number, and every cited section must exist.

namespace fs = std::filesystem;

// The files people read: sources, build files, scripts, docs and example
// plans; not the golden data (whose bytes are outputs, colours included).
std::vector<fs::path> CitingFiles() {
  const fs::path root(BIIMAPS_SOURCE_DIR);
  const std::set<std::string> extensions = {".cc",    ".h",    ".def", ".md",
                                            ".txt",   ".sh",   ".py",  ".xsd",
                                            ".cmake", ".yaml", ".xml", ".in"};
  const std::set<std::string> skipped = {"tests/data", "tests/render/golden",
                                         "docs/images"};
  std::vector<fs::path> files;
  for (const char* top :
       {"README.md", "CMakeLists.txt", ".ci", "bench", "cli", "cmake",
        "compiler", "docs", "executor", "lint", "plans", "render", "schema",
        "scripts", "tests", "tools"}) {
    const fs::path start = root / top;
    if (fs::is_regular_file(start)) files.push_back(start);
    if (!fs::is_directory(start)) continue;
    for (auto it = fs::recursive_directory_iterator(start);
         it != fs::recursive_directory_iterator(); ++it) {
      const std::string relative =
          fs::relative(it->path(), root).generic_string();
      if (it->is_directory() && skipped.count(relative) > 0) {
        it.disable_recursion_pending();
        continue;
      }
      const std::string ext = it->path().extension().string();
      if (it->is_regular_file() &&
          (extensions.count(ext) > 0 || relative == ".ci/run")) {
        files.push_back(it->path());
      }
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

size_t LineOf(const std::string& text, size_t offset) {
  return 1 + static_cast<size_t>(std::count(
                 text.begin(), text.begin() + static_cast<long>(offset), '\n'));
}

// The headings of a markdown file, without their #s; nullopt when there
// is no such file.
std::optional<std::set<std::string>> Headings(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::set<std::string> headings;
  static const std::regex kHeading(R"(^#{1,6} (.*\S)\s*$)");
  std::string line;
  bool in_code = false;
  while (std::getline(in, line)) {
    if (line.rfind("```", 0) == 0) in_code = !in_code;
    std::smatch m;
    if (!in_code && std::regex_match(line, m, kHeading)) headings.insert(m[1]);
  }
  return headings;
}

// GitHub's anchor for a heading: lower case, punctuation dropped, spaces
// to hyphens (non-ASCII letters kept).
std::string Anchor(const std::string& heading) {
  std::string anchor;
  for (unsigned char c : heading) {
    if (c >= 0x80 || std::isalnum(c) || c == '-' || c == '_') {
      anchor += static_cast<char>(std::tolower(c));
    } else if (c == ' ') {
      anchor += '-';
    }
  }
  return anchor;
}

// A heading quoted across comment lines, back to one line.
std::string Unwrap(const std::string& quoted) {
  static const std::regex kBreak(R"(\s*\n\s*(//+|#)?\s*)");
  return std::regex_replace(quoted, kBreak, " ");
}

TEST(CitationTest, NothingCitesWhatACloneDoesNotHave) {
  // Written so that this file does not match itself.
  const std::regex forbidden(
      "DESIG"
      R"(N\s*(§|:|'s\b|\.md))"
      "|"
      R"(\.\./share)"
      "d\\b"
      "|"
      R"(\b[Ii]ssues? #?[0-9]+)"
      "|"
      R"((^|[\s(])#[0-9]+\b)");
  for (const fs::path& file : CitingFiles()) {
    const std::string text = ReadFile(file);
    for (std::sregex_iterator it(text.begin(), text.end(), forbidden), end;
         it != end; ++it) {
      ADD_FAILURE() << file.string() << ":"
                    << LineOf(text, static_cast<size_t>(it->position()))
                    << ": cites '" << it->str()
                    << "'; cite a section of the repository's docs instead, "
                       "e.g. (docs/design.md, \"Goal ids\")";
    }
  }
}

TEST(CitationTest, EveryCitedSectionExists) {
  const fs::path root(BIIMAPS_SOURCE_DIR);
  // (docs/X.md, "Heading"), the quotes possibly escaped in a C++ string.
  const std::regex cite(
      R"re(docs/([a-z0-9-]+)\.md,(?:\s|//|#)*\\?"([^"\\]{1,100})\\?")re");
  // [text](X.md#anchor) in markdown, relative to the citing file.
  const std::regex link(R"(\]\(([a-z0-9./-]+)\.md#([^)\s]+)\))");
  size_t citations = 0;
  for (const fs::path& file : CitingFiles()) {
    const std::string text = ReadFile(file);
    for (std::sregex_iterator it(text.begin(), text.end(), cite), end;
         it != end; ++it) {
      ++citations;
      const std::string doc = "docs/" + (*it)[1].str() + ".md";
      const std::string heading = Unwrap((*it)[2]);
      const auto headings = Headings(root / doc);
      EXPECT_TRUE(headings && headings->count(heading) > 0)
          << file.string() << ":"
          << LineOf(text, static_cast<size_t>(it->position())) << ": " << doc
          << " has no section \"" << heading << "\"";
    }
    if (file.extension() != ".md") continue;
    for (std::sregex_iterator it(text.begin(), text.end(), link), end;
         it != end; ++it) {
      ++citations;
      const fs::path target = file.parent_path() / ((*it)[1].str() + ".md");
      const auto headings = Headings(target);
      bool found = false;
      if (headings) {
        for (const std::string& h : *headings) found |= Anchor(h) == (*it)[2];
      }
      EXPECT_TRUE(found) << file.string() << ":"
                         << LineOf(text, static_cast<size_t>(it->position()))
                         << ": no section #" << (*it)[2] << " in "
                         << target.string();
    }
  }
  EXPECT_GT(citations, 50u);  // the scan found the citations it checks
}

// docs/design.md's headings are cited from code: they are its anchors.
TEST(CitationTest, DesignSectionsThatCodeCitesExist) {
  const auto headings = Headings(SourcePath("docs/design.md"));
  ASSERT_TRUE(headings.has_value());
  for (const char* section :
       {"Goal ids", "Semantics", "Selection", "Locks", "Status frames",
        "Phases and exit codes", "Diagnostics", "Hostile input", "Binary plans",
        "Conditions", "Priorities", "Determinism"}) {
    EXPECT_EQ(headings->count(section), 1u) << section;
  }
}

}  // namespace
}  // namespace biimaps::cli
