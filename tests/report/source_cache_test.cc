// SPDX-License-Identifier: Apache-2.0
// SourceCache::Want: a report printed from the lines it keeps is the
// report printed from the whole file, whatever ends its lines, and the
// whole file is never held. LintFile reads its findings' lines into a
// cache it is given before it returns.
#include "report/source_cache.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "report/diagnostic_printer.h"
#include "report/lint_run.h"
#include "report/sarif_output.h"

namespace biimaps::report {
namespace {

namespace fs = std::filesystem;

std::string WriteTemp(const std::string& name, const std::string& text) {
  const fs::path path = fs::path(::testing::TempDir()) / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

Diagnostic At(const std::string& file, SourceLoc loc) {
  Diagnostic d;
  d.code = Code::kUnknownGoal;
  d.severity = Severity::kError;
  d.file = file;
  d.loc = loc;
  d.message = "reference to unknown goal 'x'";
  return d;
}

// The text report of `diagnostics` read from the file (Want, through
// PrintTextReport) and from the whole text given to the cache (Add).
void ExpectSameReport(const std::string& path, const std::string& text,
                      std::vector<Diagnostic> diagnostics) {
  LintReport report;
  report.diagnostics = std::move(diagnostics);
  SourceCache from_file;
  SourceCache whole;
  whole.Add(path, text);
  std::ostringstream sparse_out;
  std::ostringstream whole_out;
  PrintTextReport(report, from_file, false, sparse_out);
  PrintTextReport(report, whole, false, whole_out);
  EXPECT_EQ(sparse_out.str(), whole_out.str());
  std::ostringstream sparse_sarif;
  std::ostringstream whole_sarif;
  WriteSarifReport(report, from_file, "test", sparse_sarif);
  WriteSarifReport(report, whole, "test", whole_sarif);
  EXPECT_EQ(sparse_sarif.str(), whole_sarif.str());
  ASSERT_NE(from_file.Lines(path), nullptr);
  EXPECT_EQ(from_file.Lines(path)->line_count(),
            whole.Lines(path)->line_count());
}

TEST(SourceCacheTest, WantedLinesOfEveryLineEndingAreTheFilesLines) {
  // LF, CRLF, a lone CR, an empty line, a non-ASCII line, a last line
  // without a terminator.
  const std::string text =
      "<plan>\n  <goal name=\"A\"/>\r\n\r  <goal name=\"L\xC3\xA9gende\" "
      "ref=\"x\"/>\n\n\r\n  <goal\tname=\"B\"/>\r  </plan>";
  const std::string path = WriteTemp("endings.xml", text);
  std::vector<Diagnostic> ds;
  for (uint32_t line = 1; line <= 8; ++line) {
    ds.push_back(At(path, {line, 3}));
    ExpectSameReport(path, text, {At(path, {line, 3})});
  }
  ExpectSameReport(path, text, ds);
  ExpectSameReport(path, text, {At(path, {4, 24})});
}

TEST(SourceCacheTest, ALineEndCutBetweenChunksIsOneLineEnd) {
  // Read in chunks of 1 MiB: a "\r\n" across the first boundary, and a
  // "\r" then "\n" of two lines across the second.
  const size_t mib = size_t{1} << 20;
  std::string text = "<plan>\n";
  text += std::string(mib - 1 - text.size(), 'a');
  text += "\r\n<goal/>\n";
  text += std::string(2 * mib - 1 - text.size(), 'b');
  text += "\rc\n<goal/>\n</plan>\n";
  ASSERT_EQ(text[mib - 1], '\r');
  ASSERT_EQ(text[mib], '\n');
  const std::string path = WriteTemp("chunks.xml", text);
  std::vector<Diagnostic> ds;
  for (uint32_t line = 1; line <= 7; ++line) ds.push_back(At(path, {line, 1}));
  ExpectSameReport(path, text, {At(path, {3, 2}), At(path, {6, 2})});
  ExpectSameReport(path, text, ds);
}

TEST(SourceCacheTest, LinesCountedInBlocksAreTheFilesLines) {
  // Lines of 0 to 40 bytes, so that the lines skipped between wanted ones
  // end anywhere in the blocks they are counted in; the second half has
  // CRLF endings and a lone CR, so some 1 MiB chunks are read line by line.
  std::string text;
  for (uint32_t i = 0; i < 120'000; ++i) {
    text += std::string(i * 7 % 41, static_cast<char>('a' + i % 26));
    text += i < 60'000 ? "\n" : (i % 1000 == 0 ? "\r" : "\r\n");
  }
  text += "</plan>";
  const std::string path = WriteTemp("blocks.xml", text);
  std::vector<Diagnostic> ds;
  for (uint32_t line : {1U, 2U, 3U, 17U, 18U, 1000U, 32'768U, 59'999U, 60'000U,
                        60'001U, 60'002U, 90'001U, 119'999U, 120'001U}) {
    ds.push_back(At(path, {line, 5}));
  }
  ExpectSameReport(path, text, ds);
  ExpectSameReport(path, text, {At(path, {120'001, 2})});
}

TEST(SourceCacheTest, NotesInOtherFilesAndLaterWantsAreRead) {
  const std::string a_text = "<plan>\n  one\n  two\n  three\n</plan>\n";
  const std::string b_text = "<x>\n  bee\n</x>\n";
  const std::string a = WriteTemp("a.xml", a_text);
  const std::string b = WriteTemp("b.xml", b_text);
  Diagnostic d = At(a, {2, 3});
  d.notes.push_back({b, {2, 3}, "declared here"});
  d.notes.push_back({"", {4, 3}, "and here"});
  SourceCache cache;
  WantLinesOf(std::span<const Diagnostic>(&d, 1), cache);
  ASSERT_NE(cache.Lines(a), nullptr);
  EXPECT_EQ(cache.Lines(a)->Line(2), "  one");
  EXPECT_EQ(cache.Lines(a)->Line(4), "  three");
  EXPECT_NE(cache.Lines(a)->Line(3), "  two");  // not wanted: not kept
  EXPECT_EQ(cache.Lines(b)->Line(2), "  bee");
  // A later Want for a line not kept reads the file again for it.
  cache.Want(a, {3});
  EXPECT_EQ(cache.Lines(a)->Line(3), "  two");
  EXPECT_EQ(cache.Lines(a)->Line(2), "  one");
  EXPECT_EQ(cache.Lines(a)->line_count(), 6U);
}

TEST(SourceCacheTest, WhatCannotBeReadHasNoLines) {
  SourceCache cache;
  cache.Want("no/such/file.xml", {1});
  EXPECT_EQ(cache.Lines("no/such/file.xml"), nullptr);
  cache.Want(::testing::TempDir(), {1});  // a directory
  EXPECT_EQ(cache.Lines(::testing::TempDir()), nullptr);
}

TEST(SourceCacheTest, WholeTextGivenIsKeptWhole) {
  SourceCache cache;
  cache.Add("given.xml", "one\ntwo\n");
  cache.Want("given.xml", {1});
  EXPECT_EQ(cache.Lines("given.xml")->Line(2), "two");
}

// The lines of LintFile's findings are in the cache it was given when it
// returns, read during the lint: the file overwritten after it does not
// change the report. Without a cache they are read when printed. Both for
// a small plan and for one big enough to be validated beside the build
// (the padding comment after the root: overlap_min_bytes is 1 MiB).
TEST(SourceCacheTest, LintFileReadsItsFindingsLinesIntoTheCache) {
  // BIM301 is the linter's (a resolver's finding, such as an unused
  // definition, is the build's and read when printed).
  const std::string plan =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<plan name=\"Lock on a leaf\" format=\"1\">\n"
      "  <goal name=\"Mission\">\n"
      "    <goal name=\"Leg 1\" execution-lock=\"true\">\n"
      "      <operation><waypoint><request><coordinate x=\"0\" "
      "y=\"200\"/></request></waypoint></operation>\n"
      "    </goal>\n"
      "  </goal>\n"
      "</plan>\n";
  const std::string padding =
      "<!-- " + std::string(size_t{1} << 21, 'p') + " -->\n";
  for (const bool big : {false, true}) {
    const std::string text = big ? plan + padding : plan;
    for (const bool given : {true, false}) {
      const std::string path = WriteTemp("prefetch.xml", text);
      SourceCache cache;
      FileResult result = LintFile(path, {}, {}, given ? &cache : nullptr);
      ASSERT_TRUE(result.status.ok());
      ASSERT_EQ(result.diagnostics.size(), 1U) << big;
      EXPECT_EQ(result.diagnostics[0].code, Code::kLockOnLeaf);
      // Every line changed, none longer.
      WriteTemp("prefetch.xml",
                std::string(text.size(), '\n').replace(0, 8, "changed!"));
      LintReport report;
      report.diagnostics = std::move(result.diagnostics);
      std::ostringstream out;
      PrintTextReport(report, cache, false, out);
      EXPECT_EQ(out.str().find("<goal name=\"Leg 1\"") != std::string::npos,
                given)
          << "big " << big << ", given " << given << ":\n"
          << out.str();
    }
  }
}

}  // namespace
}  // namespace biimaps::report
