// SPDX-License-Identifier: Apache-2.0
// The command-line habits of docs/cli.md: `-` for standard input with
// --stdin-filename, directories searched for plans with --exclude, and
// "did you mean" for commands, options, codes and names.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/xml_frontend.h"
#include "lint/fixes.h"
#include "schema/plan_schema.h"
#include "tests/cli/cli_test_util.h"
#include "tests/test_files.h"

namespace biimaps::cli {
namespace {

using ::biimaps::testing::ReadFile;
using testing::CliRun;
using testing::RunBiimaps;
using testing::RunBiimapsWithInput;

constexpr const char* kThreeCodes = "tests/data/cli/disable.xml";
constexpr const char* kTree = "tests/data/cli/tree";

TEST(StdinTest, LintReadsStandardInputUnderItsName) {
  const std::string plan = ReadFile(kThreeCodes);
  CliRun file = RunBiimaps({"lint", kThreeCodes});
  CliRun piped = RunBiimapsWithInput({"lint", "-"}, plan);
  EXPECT_EQ(piped.exit_code, file.exit_code);
  // The same report, source lines included, with the file's name replaced.
  std::string expected = file.out;
  for (size_t at = expected.find(kThreeCodes); at != std::string::npos;
       at = expected.find(kThreeCodes, at)) {
    expected.replace(at, std::string(kThreeCodes).size(), "<stdin>");
  }
  EXPECT_EQ(piped.out, expected);
  EXPECT_NE(piped.out.find("    <number name=\"unused\""), std::string::npos);

  CliRun named =
      RunBiimapsWithInput({"lint", "--stdin-filename", kThreeCodes, "-"}, plan);
  EXPECT_EQ(named.out, file.out);
  EXPECT_EQ(named.err, "");
}

TEST(StdinTest, LintStandardInputBesideFilesAndInJson) {
  CliRun run =
      RunBiimapsWithInput({"lint", "--format", "json", "--stdin-filename",
                           "piped.xml", "-", "tests/data/cli/werror.xml"},
                          ReadFile(kThreeCodes));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("      \"path\": \"piped.xml\"\n"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("\"file\": \"piped.xml\""), std::string::npos);
  EXPECT_NE(run.out.find("\"file\": \"tests/data/cli/werror.xml\""),
            std::string::npos);
}

TEST(StdinTest, StandardInputOnlyOnceAndMustExist) {
  CliRun run = RunBiimapsWithInput({"lint", "-", "-"}, "");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err, "error: '-' (standard input) can be given only once\n");
  run = RunBiimaps({"lint", "-"});  // no input stream at all
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("there is none"), std::string::npos) << run.err;
  // Empty input is the front end's finding, as an empty file is.
  run = RunBiimapsWithInput({"lint", "-"}, "");
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out.rfind("<stdin>", 0), 0u) << run.out;
}

TEST(StdinTest, CompileRenderAndSimReadStandardInput) {
  const std::filesystem::path out =
      std::filesystem::temp_directory_path() / "habits_stdin_test.bpl";
  std::filesystem::remove(out);
  const std::string plan = ReadFile("plans/figure2-waypoint.xml");
  CliRun run = RunBiimapsWithInput({"compile", "-"}, plan);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("needs -o OUT.bpl"), std::string::npos);
  run = RunBiimapsWithInput({"compile", "-o", out.string(), "-"}, plan);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  CliRun from_file =
      RunBiimaps({"compile", "-o", out.string(), "plans/figure2-waypoint.xml"});
  EXPECT_EQ(run.out, from_file.out);
  std::filesystem::remove(out);

  run = RunBiimapsWithInput(
      {"compile", "--stdin-filename", "p.xml", "-o", out.string(), "-"},
      ReadFile(kThreeCodes));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.err.find("p.xml:10:19: error: reference to unknown goal"),
            std::string::npos)
      << run.err;
  EXPECT_NE(run.err.find("      <dependency ref=\"Nowhere\"/>"),
            std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out));

  const std::string waypoint = "plans/figure2-waypoint.xml";
  run =
      RunBiimapsWithInput({"render", "--stdin-filename", waypoint, "-"}, plan);
  EXPECT_EQ(run.exit_code, 0) << run.err;
  EXPECT_EQ(run.out, RunBiimaps({"render", waypoint}).out);
  run = RunBiimapsWithInput({"render", "--stdin-filename", "r.xml", "-"},
                            ReadFile(kThreeCodes));
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.err.rfind("r.xml:", 0), 0u) << run.err;

  const std::string loch = "plans/loch-earn.xml";
  CliRun sim_file = RunBiimaps({"sim", loch});
  CliRun sim_pipe = RunBiimapsWithInput({"sim", "--stdin-filename", loch, "-"},
                                        ReadFile(loch));
  EXPECT_EQ(sim_pipe.err, sim_file.err);
  EXPECT_EQ(sim_pipe.exit_code, sim_file.exit_code);
  EXPECT_EQ(sim_pipe.out, sim_file.out);
}

TEST(DirectoryTest, LintSearchesTheTreeSortedSkippingNonPlans) {
  CliRun run = RunBiimaps({"lint", "--format", "json", kTree});
  EXPECT_EQ(run.exit_code, 1);
  // Sorted by relative path; hidden directories and non-*.xml left out;
  // pom.xml skipped with a note, not a BIM002.
  const std::string files =
      "  \"files\": [\n"
      "    {\n"
      "      \"path\": \"tests/data/cli/tree/a.xml\"\n"
      "    },\n"
      "    {\n"
      "      \"path\": \"tests/data/cli/tree/generated/gen.xml\"\n"
      "    },\n"
      "    {\n"
      "      \"path\": \"tests/data/cli/tree/plans/b.xml\"\n"
      "    },\n"
      "    {\n"
      "      \"path\": \"tests/data/cli/tree/plans/legacy/old.xml\"\n"
      "    }\n"
      "  ],\n";
  EXPECT_NE(run.out.find(files), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("BIM002"), std::string::npos);
  EXPECT_EQ(run.err,
            "note: skipped 'tests/data/cli/tree/pom.xml': its root element is "
            "<project>, not <plan>\n");
  // Named on its own, it is linted: the user asked for it.
  EXPECT_NE(
      RunBiimaps({"lint", "tests/data/cli/tree/pom.xml"}).out.find("[BIM002]"),
      std::string::npos);
}

TEST(DirectoryTest, ExcludeMatchesComponentsAndRelativePaths) {
  // A component name, and a path relative to the argument.
  CliRun run = RunBiimaps({"lint", "--format", "json", "--exclude", "legacy",
                           "--exclude", "generated/*.xml", kTree});
  const std::string files =
      "  \"files\": [\n"
      "    {\n"
      "      \"path\": \"tests/data/cli/tree/a.xml\"\n"
      "    },\n"
      "    {\n"
      "      \"path\": \"tests/data/cli/tree/plans/b.xml\"\n"
      "    }\n"
      "  ],\n";
  EXPECT_NE(run.out.find(files), std::string::npos) << run.out;
  run = RunBiimaps({"lint", "--exclude", "plans", "--exclude", "generated",
                    "--exclude", "*.xml", kTree});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(run.err, "note: no plan (*.xml) under 'tests/data/cli/tree'\n");
  // A glob does not cross '/': "plans*" is no match for plans/b.xml's
  // path, but it is for its component "plans".
  run = RunBiimaps({"lint", "--format", "json", "--exclude", "p*/b.xml",
                    "--exclude", "*/*/old.xml", "--exclude", "gen*", kTree});
  EXPECT_NE(run.out.find("      \"path\": \"tests/data/cli/tree/a.xml\"\n"
                         "    }\n  ]"),
            std::string::npos)
      << run.out;
}

TEST(DirectoryTest, UnreadableDirectoryIsAnIoError) {
  CliRun run = RunBiimaps({"lint", "tests/data/cli/tree/no-such-dir"});
  EXPECT_EQ(run.exit_code, 2);  // a missing path stays a missing file
  EXPECT_NE(run.err.find("cannot open"), std::string::npos) << run.err;
}

TEST(DidYouMeanTest, Commands) {
  CliRun run = RunBiimaps({"lnit", "x.xml"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "unknown command 'lnit'; did you mean 'lint'?\n"
            "Run with --help for more information.\n");
  EXPECT_EQ(RunBiimaps({"frobnicate"}).err,
            "unknown command 'frobnicate'\n"
            "Run with --help for more information.\n");
}

TEST(DidYouMeanTest, Options) {
  CliRun run = RunBiimaps({"lint", "--werorr", kThreeCodes});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "The following argument was not expected: --werorr\n"
            "unknown option '--werorr'; did you mean '--werror'?\n"
            "Run with --help for more information.\n");
  run = RunBiimaps({"render", "--focsu=Leg", kThreeCodes});
  EXPECT_NE(run.err.find("did you mean '--focus'?"), std::string::npos)
      << run.err;
  // Nothing close: CLI11's message alone.
  run = RunBiimaps({"lint", "--bogus", kThreeCodes});
  EXPECT_EQ(run.err.find("did you mean"), std::string::npos) << run.err;
}

TEST(DidYouMeanTest, CodesAndSlugs) {
  CliRun run = RunBiimaps({"explain", "BIM13"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "error: unknown diagnostic code 'BIM13' (`biimaps rules` lists "
            "them); did you mean 'BIM103'?\n");
  EXPECT_NE(RunBiimaps({"explain", "bim1030"}).err.find("'BIM103'"),
            std::string::npos);
  EXPECT_NE(RunBiimaps({"explain", "unknwon-goal"}).err.find("'unknown-goal'"),
            std::string::npos);
  // Codes are numbers: one edit only ("BIM999" is no typo of BIM109).
  EXPECT_EQ(RunBiimaps({"explain", "BIM999"}).err.find("did you mean"),
            std::string::npos);
  run = RunBiimaps({"lint", "--disable", "unused-defintion", kThreeCodes});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("did you mean 'unused-definition'?"),
            std::string::npos)
      << run.err;
}

TEST(DidYouMeanTest, FocusLeakAndWorld) {
  CliRun run =
      RunBiimaps({"render", "--focus", "Misison", "tests/data/cli/werror.xml"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "error: --focus: no goal named 'Misison'; did you mean "
            "'Mission'?\n");
  const std::string loch = "plans/loch-earn.xml";
  run = RunBiimaps({"sim", "--leak", "REMSU@10", loch});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("got 'REMSU@10'; did you mean 'REMUS'?"),
            std::string::npos)
      << run.err;
  run = RunBiimaps({"sim", "--world", "batery=3", loch});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("got 'batery=3'; did you mean 'battery'?"),
            std::string::npos)
      << run.err;
}

TEST(DidYouMeanTest, SchemaNames) {
  CliRun run = RunBiimaps({"lint", "tests/data/cli/misspelt-schema.xml"});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_NE(run.out.find("  help: did you mean 'name'?"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("  help: did you mean 'operation'?"),
            std::string::npos)
      << run.out;
}

constexpr const char* kTypos = "tests/data/fix/typos.xml";

TEST(FixTest, DryRunPrintsTheUnifiedDiffAndWritesNothing) {
  const std::string before = ReadFile(kTypos);
  CliRun run = RunBiimaps({"lint", "--fix", "--dry-run", kTypos});
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out, ReadFile("tests/data/fix/typos.diff"));
  EXPECT_EQ(run.err,
            "would fix tests/data/fix/typos.xml:7:5: BIM107 removed unused "
            "definition 'unused'\n"
            "would fix tests/data/fix/typos.xml:8:5: BIM107 removed unused "
            "definition 'speed'\n"
            "would fix tests/data/fix/typos.xml:11:21: BIM103 'Lge' -> "
            "'Leg'\n");
  EXPECT_EQ(ReadFile(kTypos), before);
  // Nothing to fix: no diff, exit 0.
  run = RunBiimaps({"lint", "--fix", "--dry-run", "tests/data/cli/tree/a.xml",
                    "--disable", "BIM107"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out, "");
  // --dry-run alone, and --fix on standard input, are usage errors.
  EXPECT_EQ(RunBiimaps({"lint", "--dry-run", kTypos}).exit_code, 2);
  EXPECT_EQ(RunBiimapsWithInput({"lint", "--fix", "-"}, before).exit_code, 2);
}

TEST(FixTest, FixRewritesOnlyTheFixedBytesAndRelints) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "habits_fix_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "typos.xml").string();
  std::filesystem::copy_file(kTypos, path);
  CliRun run = RunBiimaps({"lint", "--fix", path});
  // Byte for byte: comments, spacing and the CRLF line kept.
  EXPECT_EQ(ReadFile(path), ReadFile("tests/data/fix/typos.xml.fixed"));
  // The report is of what is left: the ambiguous reference.
  EXPECT_EQ(run.exit_code, 1);
  EXPECT_EQ(run.out.find("BIM107"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("'Lge'"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find(path + ":10:47: error: reference to unknown goal "
                                "'Leg C' [BIM103]"),
            std::string::npos)
      << run.out;
  EXPECT_NE(run.err.find("fixed " + path + ":11:21: BIM103 'Lge' -> 'Leg'\n"),
            std::string::npos)
      << run.err;
  // A second run has nothing left to fix and leaves the file alone.
  run = RunBiimaps({"lint", "--fix", path});
  EXPECT_EQ(run.err, "");
  EXPECT_EQ(ReadFile(path), ReadFile("tests/data/fix/typos.xml.fixed"));
  std::filesystem::remove_all(dir);
}

TEST(FixTest, LibraryEditsAndDiff) {
  const std::string xml = "<a>\n  <number name=\"x\" value=\"1\"/>\n</a>";
  Diagnostic unused =
      MakeDiagnostic<Code::kUnusedDefinition>("f.xml", SourceLoc{2, 3}, "x");
  const std::vector<Diagnostic> found = {unused};
  std::vector<lint::Fix> fixes = lint::FixesFor(xml, found);
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_EQ(fixes[0].edits,
            (std::vector<lint::TextEdit>{{4, 35, ""}}));  // the whole line
  const std::string fixed = lint::ApplyFixes(xml, fixes);
  EXPECT_EQ(fixed, "<a>\n</a>");
  EXPECT_EQ(lint::UnifiedDiff("f.xml", xml, fixed),
            "--- a/f.xml\n+++ b/f.xml\n@@ -1,3 +1,2 @@\n <a>\n"
            "-  <number name=\"x\" value=\"1\"/>\n </a>\n"
            "\\ No newline at end of file\n");
  EXPECT_EQ(lint::UnifiedDiff("f.xml", xml, xml), "");
  // The text is not what the finding says (the file changed): no fix.
  Diagnostic stale =
      MakeDiagnostic<Code::kUnusedDefinition>("f.xml", SourceLoc{2, 3}, "y");
  const std::vector<Diagnostic> stale_found = {stale};
  EXPECT_TRUE(lint::FixesFor(xml, stale_found).empty());
}

// BIM103 is reported at the ref="..." attribute, not at its tag: the fix
// still finds the tag (a <dependency ref> as well as a <completed ref>).
TEST(FixTest, UnknownGoalReportedAtItsAttribute) {
  const std::string xml =
      "<plan name=\"t\" format=\"1\">\n  <goal name=\"Mission\">\n"
      "    <goal name=\"Survey\"><operation><surface/></operation></goal>\n"
      "    <goal name=\"Return\">\n      <dependency ref=\"Survy\"/>\n"
      "      <operation><surface/></operation>\n    </goal>\n  </goal>\n"
      "</plan>\n";
  DiagnosticList list;
  (void)ParsePlan(xml, "f.xml", schema::ValidatingOptions(), list);
  std::vector<Diagnostic> found = list.Take();
  ASSERT_EQ(found.size(), 1u);
  ASSERT_EQ(found[0].code, Code::kUnknownGoal);
  std::vector<lint::Fix> fixes = lint::FixesFor(xml, found);
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_EQ(lint::ApplyFixes(xml, fixes).find("ref=\"Survey\""),
            xml.find("ref=\"Survy\""));
}

}  // namespace
}  // namespace biimaps::cli
