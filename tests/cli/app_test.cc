// SPDX-License-Identifier: Apache-2.0
// RunCli end to end: option parsing, exit codes, --werror, --disable,
// colour, and the small commands.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "biimaps/version.h"
#include "cli/command_tree.h"
#include "compiler/diagnostic.h"
#include "report/terminal.h"
#include "schema/plan_schema.h"
#include "tests/cli/cli_test_util.h"

using ::testing::HasSubstr;
using ::testing::Not;

namespace biimaps::cli {
namespace {

using testing::CliRun;
using testing::RunBiimaps;

constexpr const char* kWarningOnly = "tests/data/cli/werror.xml";
constexpr const char* kThreeCodes =
    "tests/data/cli/disable.xml";  // 101 103 107
constexpr const char* kClean = "tests/data/cli/missing-file.xml";

TEST(AppTest, VersionAndHelp) {
  CliRun run = RunBiimaps({"--version"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out, std::string("biimaps ") + BIIMAPS_VERSION + "\n");
  EXPECT_EQ(RunBiimaps({"lint", "--version"}).out, run.out);

  run = RunBiimaps({"--help"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_THAT(run.out, HasSubstr("Usage: biimaps [OPTIONS] SUBCOMMAND"));
  for (const Command& command : AllCommands()) {
    EXPECT_THAT(run.out, HasSubstr(std::string(command.summary)))
        << command.name;
  }
  EXPECT_EQ(run.err, "");

  run = RunBiimaps({"lint", "--help"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_THAT(run.out, HasSubstr("Usage: biimaps lint [OPTIONS] files..."));
}

// What parsing `args` prints (help, errors) and returns, with `tree`.
std::string Parsed(CLI::App& tree, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());
  std::ostringstream out;
  try {
    tree.parse(args);
    out << "parsed";
  } catch (const CLI::ParseError& error) {
    out << tree.exit(error, out, out);
  }
  return out.str();
}

// A command line that starts with its command is parsed with a tree of
// that command alone: every command's help, and a missing argument or
// an unknown option, come out exactly as with the whole tree.
TEST(AppTest, ATreeOfOneCommandParsesAsTheWholeTree) {
  for (const Command& command : AllCommands()) {
    const std::string name(command.name);
    for (const std::vector<std::string>& args :
         std::vector<std::vector<std::string>>{{name, "--help"},
                                               {name},
                                               {name, "--no-such-option"},
                                               {name, "--version"}}) {
      std::unique_ptr<CLI::App> whole = MakeCommandTree(nullptr);
      std::unique_ptr<CLI::App> one = MakeCommandTree(nullptr, name);
      EXPECT_EQ(one->get_subcommands({}).size(), 1U);
      EXPECT_EQ(Parsed(*one, args), Parsed(*whole, args))
          << name << ' ' << args.back();
    }
  }
}

TEST(AppTest, UsageErrorsExitWith2) {
  CliRun run = RunBiimaps({});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_EQ(
      run.err,
      "A subcommand is required\nRun with --help for more information.\n");

  run = RunBiimaps({"frobnicate", "x.xml"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.err,
            "unknown command 'frobnicate'\nRun with --help for more "
            "information.\n");

  run = RunBiimaps({"lint", "--bogus", kClean});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("--bogus"));

  run = RunBiimaps({"lint"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_THAT(run.err, HasSubstr("files is required"));

  EXPECT_EQ(RunBiimaps({"lint", "--format", "xml", kClean}).exit_code, 2);
  EXPECT_EQ(RunBiimaps({"lint", "--color", "sometimes", kClean}).exit_code, 2);
  EXPECT_EQ(RunBiimaps({"rules", "--format", "html"}).exit_code, 2);
}

TEST(AppTest, UnknownDisabledCodeIsAUsageError) {
  CliRun run = RunBiimaps({"lint", "--disable", "BIM999", kClean});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(run.out, "");
  EXPECT_THAT(run.err, HasSubstr("unknown diagnostic code 'BIM999'"))
      << run.err;
  EXPECT_EQ(RunBiimaps({"lint", "--disable", "BIM101,nope", kClean}).exit_code,
            2);
}

TEST(AppTest, ExitCodes) {
  EXPECT_EQ(RunBiimaps({"lint", kClean}).exit_code, 0);
  EXPECT_EQ(RunBiimaps({"lint", kWarningOnly}).exit_code, 0);
  EXPECT_EQ(RunBiimaps({"lint", kThreeCodes}).exit_code, 1);
  // An unreadable file wins over findings in the others.
  CliRun run =
      RunBiimaps({"lint", kThreeCodes, "tests/data/cli/no-such-plan.xml"});
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_EQ(
      run.err,
      "error: cannot open 'tests/data/cli/no-such-plan.xml': No such file "
      "or directory\n");
  EXPECT_THAT(run.out, HasSubstr("[BIM101]"));
}

TEST(AppTest, WerrorFailsOnWarnings) {
  CliRun plain = RunBiimaps({"lint", kWarningOnly});
  CliRun strict = RunBiimaps({"lint", "--werror", kWarningOnly});
  EXPECT_EQ(plain.exit_code, 0);
  EXPECT_EQ(strict.exit_code, 1);
  EXPECT_EQ(plain.out, strict.out);  // same report, stricter verdict
  EXPECT_EQ(RunBiimaps({"lint", "--werror", kClean}).exit_code, 0);
}

TEST(AppTest, DisableByCodeOrSlugRepeatableAndCommaSeparated) {
  CliRun all = RunBiimaps({"lint", kThreeCodes});
  EXPECT_THAT(all.out, HasSubstr("[BIM103]"));
  EXPECT_THAT(all.out, HasSubstr("[BIM107]"));
  CliRun some = RunBiimaps({"lint", "--disable", "unknown-goal", "--disable",
                            "bim107", kThreeCodes});
  EXPECT_EQ(some.exit_code, 1);
  EXPECT_THAT(some.out, Not(HasSubstr("[BIM103]")));
  EXPECT_THAT(some.out, Not(HasSubstr("[BIM107]")));
  EXPECT_THAT(some.out, HasSubstr("[BIM101]"));
  // Disabling the only error makes the run pass; disabled findings are not
  // counted as suppressed.
  CliRun none =
      RunBiimaps({"lint", "--disable=BIM101,BIM103,BIM107", kThreeCodes});
  EXPECT_EQ(none.exit_code, 0);
  EXPECT_EQ(none.out, "");
}

TEST(AppTest, DisableApplesToEveryOutputFormat) {
  CliRun run = RunBiimaps(
      {"lint", "--format", "json", "--disable", "BIM101", kThreeCodes});
  auto doc = nlohmann::json::parse(run.out);
  for (const auto& d : doc["diagnostics"]) EXPECT_NE(d["code"], "BIM101");
  EXPECT_EQ(doc["diagnostics"].size(), 2u);
}

TEST(AppTest, ColorFollowsIoUnlessOverridden) {
  const std::string kEsc = "\x1b[";
  auto has_color = [&](const CliRun& run) {
    return run.out.find(kEsc) != std::string::npos;
  };
  EXPECT_FALSE(has_color(RunBiimaps({"lint", kThreeCodes}, false)));
  EXPECT_TRUE(has_color(RunBiimaps({"lint", kThreeCodes}, true)));
  EXPECT_TRUE(
      has_color(RunBiimaps({"lint", "--color", "auto", kThreeCodes}, true)));
  EXPECT_TRUE(
      has_color(RunBiimaps({"lint", "--color", "always", kThreeCodes}, false)));
  EXPECT_FALSE(
      has_color(RunBiimaps({"lint", "--color", "never", kThreeCodes}, true)));
  // Machine formats never carry colour.
  EXPECT_FALSE(
      has_color(RunBiimaps({"lint", "--format", "json", kThreeCodes}, true)));
}

TEST(TerminalTest, NoColorAndDumbTerminals) {
  EXPECT_TRUE(report::WantColor(true, nullptr, "xterm-256color"));
  EXPECT_FALSE(report::WantColor(false, nullptr, "xterm"));
  EXPECT_FALSE(report::WantColor(true, "1", "xterm"));
  EXPECT_FALSE(report::WantColor(true, "0", nullptr));  // any non-empty value
  EXPECT_TRUE(report::WantColor(true, "", nullptr));    // empty means unset
  EXPECT_FALSE(report::WantColor(true, nullptr, "dumb"));
  EXPECT_TRUE(report::ResolveColorChoice("always", false));
  EXPECT_FALSE(report::ResolveColorChoice("never", true));
  EXPECT_TRUE(report::ResolveColorChoice("auto", true));
  EXPECT_FALSE(report::ResolveColorChoice("auto", false));
}

TEST(AppTest, RulesListsTheTable) {
  CliRun run = RunBiimaps({"rules"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(
      static_cast<size_t>(std::count(run.out.begin(), run.out.end(), '\n')),
      AllRules().size());
  EXPECT_EQ(
      run.out.substr(0, run.out.find('\n')),
      "BIM001  error    xml-not-well-formed          XML not well-formed");
  auto doc =
      nlohmann::json::parse(RunBiimaps({"rules", "--format", "json"}).out);
  ASSERT_EQ(doc["rules"].size(), AllRules().size());
  EXPECT_EQ(doc["rules"][5],
            nlohmann::json::parse(R"({"code": "BIM101", "severity": "error",
              "phase": "names", "slug": "duplicate-goal-name", "summary": "duplicate goal name",
              "message": "duplicate goal name '{}'"})"));
}

TEST(AppTest, ExplainOneCode) {
  CliRun run = RunBiimaps({"explain", "duplicate-goal-name"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out.substr(0, run.out.find("\n\n")),
            "BIM101 duplicate-goal-name (error)\n  duplicate goal name");
  EXPECT_THAT(run.out,
              HasSubstr("Message: duplicate goal name '<...>'\nPhase: names, "
                        "the front end, on names, references and ids"));
  EXPECT_THAT(run.out,
              HasSubstr("Example that produces BIM101:\n\n    <plan "));
  EXPECT_THAT(run.out, HasSubstr("\nFixed:\n\n    <plan "));
  EXPECT_EQ(RunBiimaps({"explain", "bim101"}).out, run.out);

  CliRun bad = RunBiimaps({"explain", "BIM999"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.err,
            "error: unknown diagnostic code 'BIM999' (`biimaps rules` lists "
            "them)\n");
}

TEST(AppTest, SchemaPrintsTheEmbeddedXsd) {
  CliRun run = RunBiimaps({"schema"});
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.out, schema::PlanSchema());
}

}  // namespace
}  // namespace biimaps::cli
