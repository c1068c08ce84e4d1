// SPDX-License-Identifier: Apache-2.0
#include "report/lint_report.h"

#include <fmt/format.h>

#include "executor/explorer.h"

namespace biimaps::report {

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

const char* DeepCheckStatusName(DeepCheckSummary::Status s) {
  switch (s) {
    case DeepCheckSummary::Status::kComplete:
      return "complete";
    case DeepCheckSummary::Status::kBudgetExhausted:
      return "budget-exhausted";
    case DeepCheckSummary::Status::kSkipped:
      return "skipped";
  }
  return "complete";
}

bool DeepCheckWorthSaying(const DeepCheckSummary& deep) {
  return deep.status != DeepCheckSummary::Status::kComplete ||
         deep.deadlocks > 0 || deep.suppressed > 0 || deep.seconds.has_value();
}

std::string DeepCheckLine(const FileEntry& file) {
  if (!file.deep) return "";
  const DeepCheckSummary& deep = *file.deep;
  auto states = [](uint64_t n) {
    return fmt::format("{} state{}", n, n == 1 ? "" : "s");
  };
  auto deadlocks = [](size_t n) {
    return fmt::format("{} lock deadlock{}", n, n == 1 ? "" : "s");
  };
  const std::string found = deep.deadlocks == 0 ? std::string("no deadlock")
                                                : deadlocks(deep.deadlocks);
  std::string line = "deep check of " + file.path + ": ";
  switch (deep.status) {
    case DeepCheckSummary::Status::kSkipped:
      if (deep.too_large) {
        return line +
               fmt::format(
                   "skipped, the plan is too large for it ({} = vehicles "
                   "x (goals + vehicles); the limit is {}).",
                   deep.size, executor::kDeepSizeLimit);
      }
      return line + "skipped, the plan has errors.";
    case DeepCheckSummary::Status::kComplete:
      line += fmt::format("explored all {}; {}", states(deep.states),
                          deep.deadlocks == 0 ? std::string("no lock deadlock")
                                              : deadlocks(deep.deadlocks));
      break;
    case DeepCheckSummary::Status::kBudgetExhausted:
      if (deep.work_limited) {
        line += fmt::format(
            "stopped after {}: the plan is too large to explore further "
            "within the work budget; {} among them",
            states(deep.states), found);
      } else {
        line += fmt::format(
            "state budget of {} exhausted after {}; {} among "
            "them",
            deep.budget, states(deep.states), found);
      }
      break;
  }
  if (deep.suppressed > 0) {
    line += fmt::format(" ({} suppressed)", deep.suppressed);
  }
  if (deep.seconds) {
    line += fmt::format(" ({} moves tried, longest trace {} moves, {:.3f} s)",
                        deep.transitions, deep.depth, *deep.seconds);
  }
  return line + ".";
}

}  // namespace biimaps::report
