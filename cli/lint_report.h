// What one `biimaps lint` run found, as the three output formats
// (cli/diagnostic_printer.h, cli/json_output.h, cli/sarif_output.h) print it.
#ifndef BIIMAPS_CLI_LINT_REPORT_H_
#define BIIMAPS_CLI_LINT_REPORT_H_

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"

namespace biimaps::cli {

struct FileEntry {
  std::string path;                     // as given on the command line
  std::optional<std::string> io_error;  // why it could not be read
};

// Everything one `biimaps lint` run found, ready to print.
struct LintReport {
  std::vector<FileEntry> files;
  std::vector<Diagnostic> diagnostics;  // sorted (SortDiagnostics)
  size_t suppressed = 0;
};

struct Tally {
  size_t errors = 0;
  size_t warnings = 0;
  size_t notes = 0;  // top-level diagnostics of severity note
  size_t suppressed = 0;
};
[[nodiscard]] Tally CountDiagnostics(const LintReport& report);

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_LINT_REPORT_H_
