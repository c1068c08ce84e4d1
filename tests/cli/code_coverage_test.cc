// SPDX-License-Identifier: Apache-2.0
// Every code of the diagnostics table is produced by at least one golden
// test (as "[BIMnnn]" in some tests/data/**/*.expected), unless it is
// listed in tests/data/pending-codes.txt -- and a listed code that a
// golden test does produce fails too, so the list only ever shrinks
// honestly.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "compiler/diagnostic.h"
#include "tests/cli/pending_codes.h"
#include "tests/test_files.h"

namespace biimaps::cli {
namespace {

namespace fs = std::filesystem;
using ::biimaps::testing::ReadFile;

// Code name -> the first .expected file (from tests/data) that shows it.
std::map<std::string, std::string> ProducedCodes() {
  const fs::path data = fs::path(BIIMAPS_SOURCE_DIR) / "tests/data";
  std::set<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(data)) {
    if (entry.is_regular_file() && entry.path().extension() == ".expected") {
      files.insert(entry.path());
    }
  }
  const std::regex tag(R"(\[(BIM[0-9]{3})\])");
  std::map<std::string, std::string> produced;
  for (const fs::path& file : files) {
    const std::string text = ReadFile(file);
    for (std::sregex_iterator it(text.begin(), text.end(), tag), end; it != end;
         ++it) {
      produced.emplace((*it)[1], fs::relative(file, data).generic_string());
    }
  }
  return produced;
}

TEST(CodeCoverageTest, PendingListIsWellFormed) {
  PendingCodes pending = LoadPendingCodes();
  EXPECT_EQ(pending.errors, "");
}

TEST(CodeCoverageTest, EveryCodeIsProducedOrPending) {
  PendingCodes pending = LoadPendingCodes();
  std::map<std::string, std::string> produced = ProducedCodes();
  for (const Rule& rule : AllRules()) {
    std::string code = CodeName(rule.code);
    bool is_pending = pending.codes.count(rule.code) > 0;
    auto it = produced.find(code);
    if (it == produced.end()) {
      EXPECT_TRUE(is_pending)
          << code << " (" << rule.slug << ") is produced by no golden test: "
          << "add tests/data/<area>/NAME.xml with its NAME.expected, or list "
          << code << " in tests/data/pending-codes.txt";
    } else {
      EXPECT_FALSE(is_pending)
          << code << " is listed in tests/data/pending-codes.txt but "
          << "tests/data/" << it->second << " produces it: remove it from "
          << "the list";
    }
  }
}

TEST(CodeCoverageTest, ExpectedFilesShowOnlyKnownCodes) {
  for (const auto& [code, file] : ProducedCodes()) {
    EXPECT_TRUE(ParseCode(code).has_value())
        << "tests/data/" << file << " shows [" << code
        << "], which is not in compiler/diagnostics.def";
  }
}

}  // namespace
}  // namespace biimaps::cli
