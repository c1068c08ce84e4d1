// SPDX-License-Identifier: Apache-2.0
// The lint pipeline of `biimaps lint`: front end (with the embedded
// schema), then, when the front end found no error, the linter, then,
// when the plan has a fleet and the linter found no error, the deep check
// (BIM305, executor/explorer.h). lint/ does not know the executor: this is
// where the two are chained.
#ifndef BIIMAPS_CLI_LINT_PIPELINE_H_
#define BIIMAPS_CLI_LINT_PIPELINE_H_

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/xml_frontend.h"
#include "executor/explorer.h"
#include "report/lint_report.h"

namespace biimaps::cli {

// What linting one file gave.
struct DeepCheckOptions {
  bool enabled = true;                             // --no-deep turns it off
  uint64_t budget = executor::kDefaultDeepBudget;  // distinct states
  bool timing = false;  // --deep-stats: measure the wall-clock time
};

struct FileResult {
  Status status;  // not ok: the file could not be read; nothing else done
  std::vector<Diagnostic> diagnostics;  // in report order, not sorted
  size_t suppressed = 0;  // silenced by goals' suppress attributes
  bool linted = false;    // the linter ran (the front end found no error)
  // The deep check ran (or was skipped because of errors); unset when it
  // does not apply: no fleet, not linted, disabled.
  std::optional<report::DeepCheckSummary> deep;
};

// Codes in `disabled` are dropped wherever they come from (front end,
// linter or deep check) and not counted: one filter, lint/filter.h. The linter
// runs only when the front end reported no error, disabled or not: it relies on
// a plan the front end accepted. The deep check runs only on a plan with a
// fleet, when its codes (phase "deep" of diagnostics.def: BIM305) are not all
// disabled and the linter reported no error that is not disabled (with errors
// it is skipped, and the result says so). A deep finding whose goal suppresses
// its code is counted as suppressed.
[[nodiscard]] FileResult LintFile(const std::string& path,
                                  std::span<const Code> disabled,
                                  const DeepCheckOptions& deep = {});
// The same for a plan held in memory; `path` is the name diagnostics use.
[[nodiscard]] FileResult LintXml(std::string_view xml, const std::string& path,
                                 std::span<const Code> disabled,
                                 const DeepCheckOptions& deep = {});

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_LINT_PIPELINE_H_
