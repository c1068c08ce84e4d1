// SPDX-License-Identifier: Apache-2.0
// `biimaps lint FILE...` (installed also as biimaps-lint): front end and
// linter on every file, then one report in text, JSON or SARIF.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "biimaps/version.h"
#include "cli/binary_plan_io.h"
#include "cli/command.h"
#include "cli/exit_keep.h"
#include "cli/lint_config.h"
#include "cli/lint_pipeline.h"
#include "cli/plan_input.h"
#include "compiler/atomic_file.h"
#include "compiler/plan_files.h"
#include "compiler/xml_frontend.h"
#include "executor/explorer.h"
#include "lint/fixes.h"
#include "report/diagnostic_printer.h"
#include "report/json_output.h"
#include "report/lint_report.h"
#include "report/rule_docs.h"
#include "report/sarif_output.h"
#include "report/source_cache.h"
#include "report/terminal.h"

namespace biimaps::cli {
using report::FileEntry;
using report::LintReport;
using report::SourceCache;

namespace {

struct LintCommandOptions {
  std::vector<std::string> files;
  std::string format = "text";
  bool werror = false;
  std::vector<std::string> disable;  // codes or slugs, validated
  std::string color = "auto";
  std::optional<uint64_t> deep_budget;  // default: biimaps.toml, else
                                        // executor::kDefaultDeepBudget
  bool no_deep = false;
  bool deep_stats = false;
  std::string stdin_name;            // --stdin-filename
  std::vector<std::string> exclude;  // --exclude GLOB, for directories
  bool fix = false;                  // --fix
  bool dry_run = false;              // --dry-run (with --fix)
  std::string config;                // --config FILE
  bool no_config = false;            // --no-config
};

// What one run carries from file to file.
struct LintRun {
  ProjectConfigs configs;
  SourceCache sources;
  size_t fixes = 0;
  // Files whose configuration asks for werror and that have warnings.
  bool werror_warnings = false;
};

CLI::Validator CodeValidator() {
  return {[](std::string& text) -> std::string {
            if (ParseCode(text)) return "";
            std::string hint = report::CodeSuggestion(text);
            return "unknown diagnostic code '" + text +
                   "' (see `biimaps rules`)" + (hint.empty() ? "" : "; ") +
                   hint;
          },
          ""};
}

// The settings for one plan: the command line's over its biimaps.toml's
// (docs/configuration.md, "Precedence").
struct FileSettings {
  std::vector<Code> disabled;
  DeepCheckOptions deep;
  bool werror = false;
};

FileSettings SettingsFor(const LintCommandOptions& options,
                         const lint::Config* config, const std::string& path) {
  lint::ConfigSettings from_file;
  if (config != nullptr) from_file = lint::SettingsFor(*config, path);
  FileSettings out;
  out.disabled = std::move(from_file.disable);
  for (const std::string& text : options.disable) {
    if (auto code = ParseCode(text)) out.disabled.push_back(*code);
  }
  out.deep.enabled = !options.no_deep && from_file.deep.value_or(true);
  out.deep.budget = options.deep_budget.value_or(
      from_file.deep_budget.value_or(executor::kDefaultDeepBudget));
  out.deep.timing = options.deep_stats;
  out.werror = options.werror || from_file.werror.value_or(false);
  return out;
}

// --fix on one file whose findings are `result`: applies the fixes of
// lint/fixes.h with one atomic write and lints the file again, so the
// report is of what is left; with --dry-run prints the unified diff on
// stdout instead and changes nothing. Each fix is said on stderr.
// Returns how many fixes there were.
size_t FixFile(const std::string& path, const LintCommandOptions& options,
               const FileSettings& settings, const Io& io, FileResult& result) {
  std::string text;
  bool too_large = false;
  if (!ReadFileBytes(path, FrontEndLimits{}.max_file_bytes, text, too_large)
           .ok()) {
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
  if (Status written = WriteFileAtomically(path, fixed); !written.ok()) {
    io.err << "error: " << written.message() << '\n';
    result.status = std::move(written);
    return 0;
  }
  result = LintFile(path, settings.disabled, settings.deep);
  return fixes.size();
}

// Lints one argument: a file, or `-` (standard input, whose text goes
// into `sources` for the printers). An I/O failure is printed on `err`.
FileEntry LintArgument(const std::string& arg,
                       const LintCommandOptions& options,
                       const lint::Config* config, const Io& io, LintRun& run,
                       LintReport& report) {
  FileResult result;
  const bool from_stdin = IsStdinArgument(arg);
  const std::string name = from_stdin ? options.stdin_name : arg;
  const FileSettings settings = SettingsFor(options, config, name);
  if (from_stdin) {
    std::optional<PlanSource> source =
        OpenPlanArgument(arg, options.stdin_name, io);
    if (!source) return FileEntry{name, "cannot read standard input"};
    result = LintXml(*source->text, name, settings.disabled, settings.deep);
    run.sources.Add(name, std::move(*source->text));
  } else {
    // The source lines of the findings are read while the validation is
    // still going, for the printers that show them; --fix changes the
    // file after this lint, so it leaves them to be read at the end.
    const bool shows_lines =
        options.format == "text" || options.format == "sarif";
    result = LintFile(arg, settings.disabled, settings.deep,
                      shows_lines && !options.fix ? &run.sources : nullptr);
    if (options.fix && result.status.ok()) {
      run.fixes += FixFile(arg, options, settings, io, result);
    }
  }
  if (settings.werror &&
      std::any_of(result.diagnostics.begin(), result.diagnostics.end(),
                  [](const Diagnostic& d) {
                    return d.severity == Severity::kWarning;
                  })) {
    run.werror_warnings = true;
  }
  FileEntry entry{name, std::nullopt, result.deep};
  if (!result.status.ok()) {
    io.err << "error: " << result.status.message() << '\n';
    entry.io_error = result.status.message();
  }
  for (Diagnostic& d : result.diagnostics) {
    report.diagnostics.push_back(std::move(d));
  }
  report.suppressed += result.suppressed;
  // Not freed here but at exit, with the process (cli/exit_keep.h).
  KeepUntilExit(std::move(result.plan));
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
  const lint::Config* config = nullptr;
};

// The --exclude globs and those of the directory's biimaps.toml.
std::vector<std::string> ExcludesFor(const LintCommandOptions& options,
                                     const lint::Config* config) {
  std::vector<std::string> globs = options.exclude;
  if (config != nullptr) {
    globs.insert(globs.end(), config->exclude.begin(), config->exclude.end());
  }
  return globs;
}

std::vector<Target> ExpandArguments(const LintCommandOptions& options,
                                    const Io& io, ProjectConfigs& configs) {
  std::vector<Target> files;
  for (const std::string& arg : options.files) {
    std::error_code ec;
    const bool stdin_arg = IsStdinArgument(arg);
    if (stdin_arg || !std::filesystem::is_directory(arg, ec)) {
      files.push_back({arg, std::nullopt,
                       configs.For(stdin_arg ? options.stdin_name : arg,
                                   /*is_directory=*/false)});
      continue;
    }
    const lint::Config* config = configs.For(arg, /*is_directory=*/true);
    PlanFiles found = FindPlanFiles(arg, ExcludesFor(options, config));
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
      // A biimaps.toml deeper in the tree governs the plans below it.
      const lint::Config* own = configs.For(file, /*is_directory=*/false);
      files.push_back({std::move(file), std::nullopt, own});
      ++plans;
    }
    if (plans == 0) io.err << "note: no plan (*.xml) under '" << arg << "'\n";
  }
  return files;
}

// Lints every file; I/O failures are reported on `err` as they happen.
LintReport LintAll(const LintCommandOptions& options,
                   const std::vector<Target>& targets, const Io& io,
                   LintRun& run) {
  LintReport report;
  for (const Target& target : targets) {
    if (target.error) {
      report.files.push_back(FileEntry{target.path, target.error});
      continue;
    }
    report.files.push_back(
        LintArgument(target.path, options, target.config, io, run, report));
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

int ExitCode(const LintReport& report, const LintRun& run) {
  for (const FileEntry& file : report.files) {
    if (file.io_error) return kExitUsage;
  }
  report::Tally tally = report::CountDiagnostics(report);
  if (tally.errors > 0 || run.werror_warnings) return kExitFindings;
  return kExitOk;
}

// A configuration that cannot be read or has findings stops the run
// before any plan is linted (docs/configuration.md): its findings are
// printed as lint prints findings, on stderr. Returns false then.
bool ConfigsUsable(ProjectConfigs& configs, const Io& io) {
  if (!configs.failed()) return true;
  for (const std::string& error : configs.io_errors()) {
    io.err << "error: " << error << '\n';
  }
  for (auto& [path, findings] : configs.findings()) {
    PrintFileDiagnostics(path, std::move(findings), io);
  }
  io.err << "error: the configuration has errors; nothing linted\n";
  return false;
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
}

int RunLint(const LintCommandOptions& options, const Io& io) {
  if (!OneStdin(options, io) || !FixAllowed(options, io)) return kExitUsage;
  LintRun run{ProjectConfigs(options.config, options.no_config), {}, 0, false};
  const std::vector<Target> targets = ExpandArguments(options, io, run.configs);
  if (!ConfigsUsable(run.configs, io)) return kExitUsage;
  LintReport report = LintAll(options, targets, io, run);
  if (options.fix && options.dry_run) {
    // The diff is the output (as `ruff --diff`): exit 1 when it is not
    // empty.
    io.out.flush();
    for (const FileEntry& file : report.files) {
      if (file.io_error) return kExitUsage;
    }
    return run.fixes > 0 ? kExitFindings : kExitOk;
  }
  PrintReport(options, report, run.sources, io);
  return ExitCode(report, run);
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
                 "this many distinct states and says so (default: "
                 "biimaps.toml's deep-budget, else " +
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
  CLI::Option* config =
      sub.add_option("--config", options->config,
                     "use this biimaps.toml for every plan instead of the "
                     "one found by walking up from each plan")
          ->type_name("FILE");
  sub.add_flag("--no-config", options->no_config, "read no biimaps.toml")
      ->excludes(config);
  return [options](const Io& io) { return RunLint(*options, io); };
}

}  // namespace biimaps::cli
