// `biimaps lint FILE...` (installed also as biimaps-lint): front end and
// linter on every file, then one report in text, JSON or SARIF.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "cli/command.h"
#include "cli/diagnostic_printer.h"
#include "cli/json_output.h"
#include "cli/lint_pipeline.h"
#include "cli/lint_report.h"
#include "cli/plan_input.h"
#include "cli/rule_docs.h"
#include "cli/sarif_output.h"
#include "cli/source_cache.h"
#include "cli/terminal.h"
#include "compiler/atomic_file.h"
#include "compiler/plan_files.h"
#include "compiler/xml_frontend.h"
#include "executor/explorer.h"
#include "lint/fixes.h"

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
  std::string stdin_name;            // --stdin-filename
  std::vector<std::string> exclude;  // --exclude GLOB, for directories
  bool fix = false;                  // --fix
  bool dry_run = false;              // --dry-run (with --fix)
};

CLI::Validator CodeValidator() {
  return {[](std::string& text) -> std::string {
            if (ParseCode(text)) return "";
            std::string hint = CodeSuggestion(text);
            return "unknown diagnostic code '" + text +
                   "' (see `biimaps rules`)" + (hint.empty() ? "" : "; ") +
                   hint;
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

// --fix on one file whose findings are `result`: applies the fixes of
// lint/fixes.h with one atomic write and lints the file again, so the
// report is of what is left; with --dry-run prints the unified diff on
// stdout instead and changes nothing. Each fix is said on stderr.
// Returns how many fixes there were.
size_t FixFile(const std::string& path, const LintCommandOptions& options,
               std::span<const Code> disabled, const DeepCheckOptions& deep,
               const Io& io, FileResult& result) {
  std::string text;
  bool too_large = false;
  if (ReadFileBytes(path, FrontEndLimits{}.max_file_bytes, text, too_large)) {
    return 0;  // the lint has said why already
  }
  const std::vector<lint::Fix> fixes = lint::FixesFor(text, result.diagnostics);
  if (fixes.empty()) return 0;
  const std::string fixed = lint::ApplyFixes(text, fixes);
  for (const lint::Fix& fix : fixes) {
    io.err << (options.dry_run ? "would fix " : "fixed ") << path << ':'
           << fix.loc.line << ':' << fix.loc.column << ": "
           << CodeName(fix.code) << ' ' << fix.description << '\n';
  }
  if (options.dry_run) {
    io.out << lint::UnifiedDiff(path, text, fixed);
    return fixes.size();
  }
  if (auto error = WriteFileAtomically(path, fixed)) {
    io.err << "error: " << error->message << '\n';
    result.io_error = std::move(error);
    return 0;
  }
  result = LintFile(path, disabled, deep);
  return fixes.size();
}

// Lints one argument: a file, or `-` (standard input, whose text goes
// into `sources` for the printers). An I/O failure is printed on `err`.
FileEntry LintArgument(const std::string& arg,
                       const LintCommandOptions& options,
                       std::span<const Code> disabled,
                       const DeepCheckOptions& deep, const Io& io,
                       SourceCache& sources, LintReport& report,
                       size_t& fixes) {
  FileResult result;
  std::string name = arg;
  if (IsStdinArgument(arg)) {
    name = options.stdin_name;
    std::optional<PlanSource> source =
        OpenPlanArgument(arg, options.stdin_name, io);
    if (!source) return FileEntry{name, "cannot read standard input"};
    result = LintXml(*source->text, name, disabled, deep);
    sources.Add(name, std::move(*source->text));
  } else {
    result = LintFile(arg, disabled, deep);
    if (options.fix && !result.io_error) {
      fixes += FixFile(arg, options, disabled, deep, io, result);
    }
  }
  FileEntry entry{name, std::nullopt, result.deep};
  if (result.io_error) {
    io.err << "error: " << result.io_error->message << '\n';
    entry.io_error = result.io_error->message;
  }
  for (Diagnostic& d : result.diagnostics) {
    report.diagnostics.push_back(std::move(d));
  }
  report.suppressed += result.suppressed;
  return entry;
}

// The files to lint for the arguments: a directory stands for the plans
// under it (compiler/plan_files.h); files in it whose root element is not
// <plan> are left out with a note, and a directory that cannot be read is
// an I/O failure (an entry with io_error). A file named on the command
// line is always linted, whatever its root.
struct Target {
  std::string path;
  std::optional<std::string> error;  // a directory that cannot be read
};

std::vector<Target> ExpandArguments(const LintCommandOptions& options,
                                    const Io& io) {
  std::vector<Target> files;
  for (const std::string& arg : options.files) {
    std::error_code ec;
    if (IsStdinArgument(arg) || !std::filesystem::is_directory(arg, ec)) {
      files.push_back({arg, std::nullopt});
      continue;
    }
    PlanFiles found = FindPlanFiles(arg, options.exclude);
    if (found.error) {
      io.err << "error: " << *found.error << '\n';
      files.push_back({arg, found.error});
      continue;
    }
    size_t plans = 0;
    for (std::string& file : found.files) {
      std::optional<std::string> root = FileRootElementName(file);
      if (root && *root != "plan") {
        io.err << "note: skipped '" << file << "': its root element is <"
               << *root << ">, not <plan>\n";
        continue;
      }
      files.push_back({std::move(file), std::nullopt});
      ++plans;
    }
    if (plans == 0) io.err << "note: no plan (*.xml) under '" << arg << "'\n";
  }
  return files;
}

// Lints every file; I/O failures are reported on `err` as they happen.
LintReport LintAll(const LintCommandOptions& options, const Io& io,
                   SourceCache& sources, size_t& fixes) {
  std::vector<Code> disabled = DisabledCodes(options);
  DeepCheckOptions deep;
  deep.enabled = !options.no_deep;
  deep.budget = options.deep_budget;
  deep.timing = options.deep_stats;
  LintReport report;
  for (const Target& target : ExpandArguments(options, io)) {
    if (target.error) {
      report.files.push_back(FileEntry{target.path, target.error});
      continue;
    }
    report.files.push_back(LintArgument(target.path, options, disabled, deep,
                                        io, sources, report, fixes));
  }
  SortDiagnostics(report.diagnostics);
  return report;
}

// `-` twice would read standard input twice (the second time, nothing).
bool OneStdin(const LintCommandOptions& options, const Io& io) {
  if (std::count_if(options.files.begin(), options.files.end(),
                    [](const std::string& f) { return IsStdinArgument(f); }) <=
      1) {
    return true;
  }
  io.err << "error: '-' (standard input) can be given only once\n";
  return false;
}

int ExitCode(const LintReport& report, bool werror) {
  for (const FileEntry& file : report.files) {
    if (file.io_error) return kExitUsage;
  }
  Tally tally = CountDiagnostics(report);
  if (tally.errors > 0 || (werror && tally.warnings > 0)) return kExitFindings;
  return kExitOk;
}

// `--fix` rewrites files: standard input has none to rewrite.
bool FixAllowed(const LintCommandOptions& options, const Io& io) {
  if (!options.fix ||
      std::none_of(options.files.begin(), options.files.end(),
                   [](const std::string& f) { return IsStdinArgument(f); })) {
    return true;
  }
  io.err << "error: --fix rewrites files; it cannot fix standard input\n";
  return false;
}

void PrintReport(const LintCommandOptions& options, const LintReport& report,
                 SourceCache& sources, const Io& io) {
  if (options.format == "json") {
    WriteJsonReport(report, io.out);
  } else if (options.format == "sarif") {
    WriteSarifReport(report, sources, BIIMAPS_VERSION, io.out);
  } else {
    PrintTextReport(report, sources,
                    ResolveColorChoice(options.color, io.color), io.out);
    for (const FileEntry& file : report.files) {
      if (file.deep && DeepCheckWorthSaying(*file.deep)) {
        io.out << DeepCheckLine(file) << '\n';
      }
    }
  }
  io.out.flush();
}

int RunLint(const LintCommandOptions& options, const Io& io) {
  if (!OneStdin(options, io) || !FixAllowed(options, io)) return kExitUsage;
  SourceCache sources;
  size_t fixes = 0;
  LintReport report = LintAll(options, io, sources, fixes);
  if (options.fix && options.dry_run) {
    // The diff is the output (as `ruff --diff`): exit 1 when it is not
    // empty.
    io.out.flush();
    for (const FileEntry& file : report.files) {
      if (file.io_error) return kExitUsage;
    }
    return fixes > 0 ? kExitFindings : kExitOk;
  }
  PrintReport(options, report, sources, io);
  return ExitCode(report, options.werror);
}

}  // namespace

RunFn SetupLint(CLI::App& sub) {
  auto options = std::make_shared<LintCommandOptions>();
  sub.add_option("files", options->files,
                 "plan files (XML) to check; a directory: the *.xml plans "
                 "under it; - reads one from standard input")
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
  AddStdinFilenameOption(sub, options->stdin_name);
  CLI::Option* fix = sub.add_flag(
      "--fix", options->fix,
      "apply the fixes that have one obvious answer (did-you-mean goal "
      "references, unused definitions), then report what is left");
  sub.add_flag("--dry-run", options->dry_run,
               "with --fix: print the fixes as a unified diff instead of "
               "writing them")
      ->needs(fix);
  sub.add_option("--exclude", options->exclude,
                 "in directories, leave out files and directories matching "
                 "GLOB (repeatable)")
      ->allow_extra_args(false)
      ->type_name("GLOB");
  return [options](const Io& io) { return RunLint(*options, io); };
}

}  // namespace biimaps::cli
