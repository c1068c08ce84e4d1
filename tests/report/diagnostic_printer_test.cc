// SPDX-License-Identifier: Apache-2.0
#include "report/diagnostic_printer.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace biimaps::report {
namespace {

Diagnostic Make(Code code, Severity severity, std::string file, SourceLoc loc,
                std::string message) {
  Diagnostic d;
  d.code = code;
  d.severity = severity;
  d.file = std::move(file);
  d.loc = loc;
  d.message = std::move(message);
  return d;
}

std::string Print(const Diagnostic& d, SourceCache& sources,
                  bool color = false) {
  std::ostringstream out;
  PrintDiagnostic(d, sources, color, out);
  return out.str();
}

class PrinterTest : public ::testing::Test {
 protected:
  SourceCache sources;
};

TEST_F(PrinterTest, LocationSourceLineAndCaret) {
  sources.Add("plan.xml", "<plan>\n  <goal name=\"A\"/>\n</plan>\n");
  Diagnostic d = Make(Code::kDuplicateGoalName, Severity::kError, "plan.xml",
                      {2, 9}, "duplicate goal name 'A'");
  EXPECT_EQ(Print(d, sources),
            "plan.xml:2:9: error: duplicate goal name 'A' [BIM101]\n"
            "  <goal name=\"A\"/>\n"
            "        ^\n");
}

TEST_F(PrinterTest, TabsAreKeptSoTheCaretAligns) {
  sources.Add("t.xml", "<plan>\n\t\t<goal\tname=\"A\"/>\n");
  Diagnostic d = Make(Code::kUnknownGoal, Severity::kError, "t.xml", {2, 9},
                      "reference to unknown goal 'A'");
  EXPECT_EQ(Print(d, sources),
            "t.xml:2:9: error: reference to unknown goal 'A' [BIM103]\n"
            "\t\t<goal\tname=\"A\"/>\n"
            "\t\t     \t^\n");
}

TEST_F(PrinterTest, MultibyteCharacterCountsAsOneColumn) {
  // "é" is two bytes of UTF-8 and one UTF-16 unit; 'r' of ref is column 24.
  sources.Add("m.xml", "  <goal name=\"L\xC3\xA9gende\" ref=\"x\"/>");
  Diagnostic d = Make(Code::kSchemaViolation, Severity::kError, "m.xml",
                      {1, 24}, "attribute 'ref' is not declared");
  EXPECT_EQ(Print(d, sources),
            "m.xml:1:24: error: attribute 'ref' is not declared [BIM002]\n"
            "  <goal name=\"L\xC3\xA9gende\" ref=\"x\"/>\n" +
                std::string(23, ' ') + "^\n");
}

TEST_F(PrinterTest, AstralAndWideCharactersTakeTwoColumns) {
  // U+1F41F (fish) is 4 bytes and two UTF-16 units; U+6C34 (water) is
  // one unit; both are two columns wide on a terminal.
  sources.Add("w.xml", "<g n=\"\xF0\x9F\x90\x9F\xE6\xB0\xB4\" r=\"x\"/>");
  // < g sp n = " 1-6, fish 7-8, water 9, " 10, sp 11, r 12.
  Diagnostic d =
      Make(Code::kSchemaViolation, Severity::kError, "w.xml", {1, 12}, "bad");
  EXPECT_EQ(Print(d, sources),
            "w.xml:1:12: error: bad [BIM002]\n"
            "<g n=\"\xF0\x9F\x90\x9F\xE6\xB0\xB4\" r=\"x\"/>\n" +
                std::string(6 + 2 + 2 + 2, ' ') + "^\n");
}

TEST_F(PrinterTest, NotesHaveTheirOwnSourceLineThenHelp) {
  sources.Add("p.xml", "<plan>\n  <goal name=\"A\"/>\n  <goal name=\"A\"/>\n");
  Diagnostic d = Make(Code::kDuplicateGoalName, Severity::kError, "p.xml",
                      {3, 3}, "duplicate goal name 'A'");
  d.notes.push_back({"", {2, 3}, "first goal named 'A'"});
  d.help = "rename one of the goals";
  EXPECT_EQ(Print(d, sources),
            "p.xml:3:3: error: duplicate goal name 'A' [BIM101]\n"
            "  <goal name=\"A\"/>\n"
            "  ^\n"
            "p.xml:2:3: note: first goal named 'A'\n"
            "  <goal name=\"A\"/>\n"
            "  ^\n"
            "  help: rename one of the goals\n");
}

TEST_F(PrinterTest, NoteInAnotherFileAndWithoutLocation) {
  sources.Add("a.xml", "<a/>\n");
  sources.Add("b.xml", "<b/>\n");
  Diagnostic d =
      Make(Code::kDuplicateGoalName, Severity::kError, "a.xml", {1, 2}, "m");
  d.notes.push_back({"b.xml", {1, 2}, "there"});
  d.notes.push_back({"", {}, "whole file"});
  EXPECT_EQ(Print(d, sources),
            "a.xml:1:2: error: m [BIM101]\n<a/>\n ^\n"
            "b.xml:1:2: note: there\n<b/>\n ^\n"
            "a.xml: note: whole file\n");
}

TEST_F(PrinterTest, NoLocationPrintsFileOnly) {
  Diagnostic d = Make(Code::kLimitExceeded, Severity::kError, "big.xml", {},
                      "file size exceeds the limit of 536870912");
  EXPECT_EQ(Print(d, sources),
            "big.xml: error: file size exceeds the limit of 536870912 "
            "[BIM004]\n");
}

TEST_F(PrinterTest, LinePastTheEndOfTheFilePrintsNoSource) {
  sources.Add("s.xml", "<plan/>\n");
  Diagnostic d = Make(Code::kXmlNotWellFormed, Severity::kError, "s.xml",
                      {40, 3}, "unexpected end");
  EXPECT_EQ(Print(d, sources), "s.xml:40:3: error: unexpected end [BIM001]\n");
}

TEST_F(PrinterTest, ColumnPastTheEndOfTheLinePutsTheCaretAfterIt) {
  sources.Add("c.xml", "<plan>\n");
  Diagnostic d =
      Make(Code::kXmlNotWellFormed, Severity::kError, "c.xml", {1, 99}, "m");
  EXPECT_EQ(Print(d, sources),
            "c.xml:1:99: error: m [BIM001]\n<plan>\n      ^\n");
}

TEST_F(PrinterTest, UnreadableFilePrintsNoSource) {
  Diagnostic d = Make(Code::kXmlNotWellFormed, Severity::kError,
                      "tests/data/cli/no-such-plan.xml", {1, 1}, "m");
  EXPECT_EQ(Print(d, sources),
            "tests/data/cli/no-such-plan.xml:1:1: error: m [BIM001]\n");
}

TEST_F(PrinterTest, ControlCharactersAreNotSentToTheTerminal) {
  sources.Add("x.xml", "<a \x1b[31m b=\"\xC2\x9B\xFF\"/>");
  Diagnostic d =
      Make(Code::kXmlNotWellFormed, Severity::kError, "x.xml", {1, 11}, "m");
  // ESC, CSI (U+009B, two bytes) and the invalid byte 0xFF each show as
  // one '?'.
  EXPECT_EQ(Print(d, sources),
            "x.xml:1:11: error: m [BIM001]\n<a ?[31m b=\"??\"/>\n"
            "          ^\n");
}

TEST_F(PrinterTest, LongLinesAreCutToAWindowAroundTheCaret) {
  std::string line = std::string(300, 'a') + "<goal/>" + std::string(300, 'b');
  sources.Add("l.xml", line);
  Diagnostic d =
      Make(Code::kXmlNotWellFormed, Severity::kError, "l.xml", {1, 301}, "m");
  std::string expected_line =
      "..." + std::string(60, 'a') + "<goal/>" + std::string(93, 'b') + "...";
  EXPECT_EQ(Print(d, sources), "l.xml:1:301: error: m [BIM001]\n" +
                                   expected_line + "\n" + std::string(63, ' ') +
                                   "^\n");
}

TEST_F(PrinterTest, WarningAndNoteSeverities) {
  Diagnostic w = Make(Code::kUnusedDefinition, Severity::kWarning, "p.xml", {},
                      "definition 'x' is never used");
  Diagnostic n = Make(Code::kRepeatedLock, Severity::kNote, "p.xml", {}, "m");
  EXPECT_EQ(Print(w, sources),
            "p.xml: warning: definition 'x' is never used [BIM107]\n");
  EXPECT_EQ(Print(n, sources), "p.xml: note: m [BIM304]\n");
}

TEST_F(PrinterTest, ColorOnlyWhenAsked) {
  sources.Add("k.xml", "<a/>\n");
  Diagnostic d =
      Make(Code::kUnusedDefinition, Severity::kWarning, "k.xml", {1, 2}, "m");
  d.notes.push_back({"", {1, 1}, "n"});
  EXPECT_EQ(Print(d, sources, true),
            "\x1b[1mk.xml:1:2: \x1b[0m\x1b[1;35mwarning:\x1b[0m "
            "\x1b[1mm [BIM107]\x1b[0m\n"
            "<a/>\n"
            "\x1b[1;32m ^\x1b[0m\n"
            "\x1b[1mk.xml:1:1: \x1b[0m\x1b[1;36mnote:\x1b[0m n\n"
            "<a/>\n"
            "\x1b[1;32m^\x1b[0m\n");
  Diagnostic e = Make(Code::kUnknownGoal, Severity::kError, "", {}, "m");
  EXPECT_EQ(Print(e, sources, true),
            "\x1b[1;31merror:\x1b[0m \x1b[1mm [BIM103]\x1b[0m\n");
  EXPECT_EQ(Print(e, sources, false), "error: m [BIM103]\n");
}

TEST(SummaryLineTest, Formats) {
  EXPECT_EQ(SummaryLine({}), "");
  EXPECT_EQ(SummaryLine({1, 0, 0, 0}), "1 error generated.");
  EXPECT_EQ(SummaryLine({2, 1, 0, 1}),
            "2 errors, 1 warning generated (1 suppressed).");
  EXPECT_EQ(SummaryLine({0, 3, 2, 0}), "3 warnings, 2 notes generated.");
  EXPECT_EQ(SummaryLine({0, 0, 1, 0}), "1 note generated.");
  EXPECT_EQ(SummaryLine({0, 0, 0, 3}),
            "no diagnostics generated (3 suppressed).");
}

TEST(TextReportTest, DiagnosticsThenSummary) {
  SourceCache sources;
  LintReport report;
  report.files = {{"a.xml", std::nullopt}};
  report.diagnostics.push_back(
      Make(Code::kUnknownGoal, Severity::kError, "a.xml", {}, "m1"));
  report.diagnostics.push_back(
      Make(Code::kUnusedDefinition, Severity::kWarning, "a.xml", {}, "m2"));
  report.suppressed = 2;
  std::ostringstream out;
  PrintTextReport(report, sources, false, out);
  EXPECT_EQ(out.str(),
            "a.xml: error: m1 [BIM103]\n"
            "a.xml: warning: m2 [BIM107]\n"
            "1 error, 1 warning generated (2 suppressed).\n");
  std::ostringstream empty;
  PrintTextReport(LintReport{}, sources, false, empty);
  EXPECT_EQ(empty.str(), "");
}

}  // namespace
}  // namespace biimaps::report
