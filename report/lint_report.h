// SPDX-License-Identifier: Apache-2.0
// What one `biimaps lint` run found, as the three output formats
// (report/diagnostic_printer.h, report/json_output.h, report/sarif_output.h)
// print it.
#ifndef BIIMAPS_REPORT_LINT_REPORT_H_
#define BIIMAPS_REPORT_LINT_REPORT_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"

namespace biimaps::report {

// What the deep check (BIM305, executor/explorer.h) did with one file.
struct DeepCheckSummary {
  enum class Status : uint8_t {
    kComplete,         // every reachable state explored
    kBudgetExhausted,  // stopped at the state budget
    kSkipped,          // not run: the plan has other errors
  };
  Status status = Status::kComplete;
  uint64_t states = 0;            // distinct states explored
  uint64_t budget = 0;            // the state budget it ran with
  bool work_limited = false;      // kBudgetExhausted: by the work budget (size)
  bool too_large = false;         // kSkipped: FleetSize above the limit
  bool stopped = false;           // kBudgetExhausted: DeepCheckOptions::stop
  uint64_t size = 0;              // executor::FleetSize (when too_large)
  size_t deadlocks = 0;           // BIM305 findings (reported or suppressed)
  size_t suppressed = 0;          // of those, silenced by suppress attributes
  uint64_t transitions = 0;       // moves tried (--deep-stats)
  uint32_t depth = 0;             // longest shortest trace (--deep-stats)
  std::optional<double> seconds;  // wall-clock time, only with --deep-stats
};

struct FileEntry {
  std::string path;                     // as given on the command line
  std::optional<std::string> io_error;  // why it could not be read
  // Set when the deep check ran or was skipped for errors; unset when it
  // does not apply (no fleet, front-end errors, --no-deep, --disable BIM305).
  std::optional<DeepCheckSummary> deep = std::nullopt;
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

// Whether the text report shows DeepCheckLine for `deep`: always, except
// for a complete exploration that found nothing (lint is quiet on a clean
// plan; --deep-stats shows it with its numbers). JSON and SARIF always
// carry the summary.
[[nodiscard]] bool DeepCheckWorthSaying(const DeepCheckSummary& deep);

// One line saying what the deep check did with `file` (no trailing
// newline), e.g. "deep check of a.xml: explored all 12 states; no lock
// deadlock."; "" when file.deep is unset. Text, JSON and SARIF share it.
[[nodiscard]] std::string DeepCheckLine(const FileEntry& file);
// "complete", "budget-exhausted" or "skipped".
[[nodiscard]] const char* DeepCheckStatusName(DeepCheckSummary::Status s);

}  // namespace biimaps::report

#endif  // BIIMAPS_REPORT_LINT_REPORT_H_
