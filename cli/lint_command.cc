// `biimaps lint FILE...` (installed also as biimaps-lint): front end and
// linter on every file, then one report in text, JSON or SARIF.
#include <CLI/CLI.hpp>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "biimaps/version.h"
#include "cli/command.h"
#include "cli/lint_pipeline.h"
#include "executor/explorer.h"
#include "report/diagnostic_printer.h"
#include "report/json_output.h"
#include "report/lint_report.h"
#include "report/sarif_output.h"
#include "report/source_cache.h"
#include "report/terminal.h"

namespace biimaps::cli {
namespace {

struct LintCommandOptions {
  std::vector<std::string> files;
  std::string format = "text";
  bool werror = false;
  std::vector<std::string> disable;  // codes or slugs, validated
  std::string color = "auto";
  uint64_t deep_budget = executor::kDefaultDeepBudget;
  bool no_deep = false;
  bool deep_stats = false;
};

CLI::Validator CodeValidator() {
  return {[](std::string& text) -> std::string {
            if (ParseCode(text)) return "";
            return "unknown diagnostic code '" + text +
                   "' (see `biimaps rules`)";
          },
          ""};
}

std::vector<Code> DisabledCodes(const LintCommandOptions& options) {
  std::vector<Code> codes;
  for (const std::string& text : options.disable) {
    if (auto code = ParseCode(text)) codes.push_back(*code);
  }
  return codes;
}

// Lints every file; I/O failures are reported on `err` as they happen.
report::LintReport LintAll(const LintCommandOptions& options,
                           std::ostream& err) {
  std::vector<Code> disabled = DisabledCodes(options);
  DeepCheckOptions deep;
  deep.enabled = !options.no_deep;
  deep.budget = options.deep_budget;
  deep.timing = options.deep_stats;
  report::LintReport report;
  for (const std::string& path : options.files) {
    FileResult result = LintFile(path, disabled, deep);
    report::FileEntry entry{path, std::nullopt, result.deep};
    if (!result.status.ok()) {
      err << "error: " << result.status.message() << '\n';
      entry.io_error = result.status.message();
    }
    report.files.push_back(std::move(entry));
    for (Diagnostic& d : result.diagnostics) {
      report.diagnostics.push_back(std::move(d));
    }
    report.suppressed += result.suppressed;
  }
  SortDiagnostics(report.diagnostics);
  return report;
}

int ExitCode(const report::LintReport& report, bool werror) {
  for (const report::FileEntry& file : report.files) {
    if (file.io_error) return kExitUsage;
  }
  report::Tally tally = report::CountDiagnostics(report);
  if (tally.errors > 0 || (werror && tally.warnings > 0)) return kExitFindings;
  return kExitOk;
}

int RunLint(const LintCommandOptions& options, const Io& io) {
  report::LintReport report = LintAll(options, io.err);
  report::SourceCache sources;
  if (options.format == "json") {
    report::WriteJsonReport(report, io.out);
  } else if (options.format == "sarif") {
    report::WriteSarifReport(report, sources, BIIMAPS_VERSION, io.out);
  } else {
    report::PrintTextReport(report, sources,
                            report::ResolveColorChoice(options.color, io.color),
                            io.out);
    for (const report::FileEntry& file : report.files) {
      if (file.deep && DeepCheckWorthSaying(*file.deep)) {
        io.out << report::DeepCheckLine(file) << '\n';
      }
    }
  }
  io.out.flush();
  return ExitCode(report, options.werror);
}

}  // namespace

RunFn SetupLint(CLI::App& sub) {
  auto options = std::make_shared<LintCommandOptions>();
  sub.add_option("files", options->files, "plan files (XML) to check")
      ->required()
      ->type_name("FILE");
  sub.add_option("--format", options->format,
                 "output format: text, json or sarif (default text)")
      ->check(CLI::IsMember({"text", "json", "sarif"}))
      ->type_name("FORMAT");
  sub.add_flag("--werror", options->werror,
               "exit with 1 when there are warnings, too");
  sub.add_option("--disable", options->disable,
                 "never report these codes (BIM101 or a slug such as "
                 "duplicate-goal-name; comma-separated, repeatable)")
      ->delimiter(',')
      ->allow_extra_args(false)
      ->check(CodeValidator())
      ->type_name("CODE,...");
  sub.add_option("--deep-budget", options->deep_budget,
                 "the deep check (BIM305, plans with a fleet) stops after "
                 "this many distinct states and says so (default " +
                     std::to_string(executor::kDefaultDeepBudget) + ")")
      ->check(CLI::Range(uint64_t{1}, uint64_t{1} << 32))
      ->type_name("N");
  sub.add_flag("--no-deep", options->no_deep,
               "do not run the deep check (BIM305)");
  sub.add_flag("--deep-stats", options->deep_stats,
               "add the deep check's moves, trace length and wall-clock "
               "time to its summary");
  sub.add_option("--color", options->color,
                 "colour the text output: auto (on a terminal, unless "
                 "NO_COLOR is set), always or never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->type_name("WHEN");
  return [options](const Io& io) { return RunLint(*options, io); };
}

}  // namespace biimaps::cli
