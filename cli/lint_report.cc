#include "cli/lint_report.h"

namespace biimaps::cli {

Tally CountDiagnostics(const LintReport& report) {
  Tally tally;
  tally.suppressed = report.suppressed;
  for (const Diagnostic& d : report.diagnostics) {
    switch (d.severity) {
      case Severity::kError:
        ++tally.errors;
        break;
      case Severity::kWarning:
        ++tally.warnings;
        break;
      case Severity::kNote:
        ++tally.notes;
        break;
    }
  }
  return tally;
}

}  // namespace biimaps::cli
