// SPDX-License-Identifier: Apache-2.0
// The lint chain, the one copy that `biimaps lint` (cli/lint_pipeline.h)
// and the language server (lsp/analysis.h) run: front end (with the
// embedded schema), then, when the front end found no error, the linter,
// then, when the plan has a fleet and the linter found no error, the deep
// check (BIM305, executor/explorer.h).
//
// It lives in report/ because the chain needs schema/ (the XSD), lint/
// and executor/, which do not know each other (docs/design.md,
// "Layering"), and report/ already sits on executor/ for the deep check's
// summary that the reports print; lint/ could not hold it without
// depending on schema/ and executor/.
#ifndef BIIMAPS_REPORT_LINT_RUN_H_
#define BIIMAPS_REPORT_LINT_RUN_H_

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"
#include "compiler/xml_frontend.h"
#include "executor/explorer.h"
#include "report/lint_report.h"
#include "report/source_cache.h"

namespace biimaps::report {

struct DeepCheckOptions {
  bool enabled = true;                             // --no-deep turns it off
  uint64_t budget = executor::kDefaultDeepBudget;  // distinct states
  bool timing = false;  // --deep-stats: measure the wall-clock time
  // executor::ExploreOptions::stop: once true, the search ends (the summary
  // then says stopped, and its findings are partial).
  const std::atomic<bool>* stop = nullptr;
};

// What linting one file gave.
struct FileResult {
  Status status;  // not ok: the file could not be read; nothing else done
  std::vector<Diagnostic> diagnostics;  // in report order, not sorted
  size_t suppressed = 0;  // silenced by goals' suppress attributes
  bool linted = false;    // the linter ran (the front end found no error)
  // The deep check ran (or was skipped because of errors); unset when it
  // does not apply: no fleet, not linted, disabled.
  std::optional<DeepCheckSummary> deep;
  // The plan, when the front end built one (its document phase passed;
  // names may still be in error). Shared, so a later deep check on
  // another thread can hold it.
  std::shared_ptr<const Plan> plan;
};

// Codes in `disabled` are dropped wherever they come from (front end,
// linter or deep check) and not counted: one filter, lint/filter.h. The linter
// runs only when the front end reported no error, disabled or not: it relies on
// a plan the front end accepted. The deep check runs only on a plan with a
// fleet, when its codes (phase "deep" of diagnostics.def: BIM305) are not all
// disabled and the linter reported no error that is not disabled (with errors
// it is skipped, and the result says so). A deep finding whose goal suppresses
// its code is counted as suppressed.
// With `sources`, the lines the linter's findings point at are read into
// it (SourceCache::Want) as soon as the linter has run: on a big plan that
// is while the validation beside it is still going (LoadPlanFileThen), so
// the printers find them there instead of reading the file after the
// verdict. A caller that changes the file after this (--fix) must not
// pass it.
[[nodiscard]] FileResult LintFile(const std::string& path,
                                  std::span<const Code> disabled,
                                  const DeepCheckOptions& deep = {},
                                  SourceCache* sources = nullptr);
// How LintXml runs its front end.
struct XmlLintOptions {
  // On a text of this many bytes or more, as LintFile does with big files
  // (compiler/xml_frontend.h, LoadPlanFileThen), a second thread checks it
  // against the schema while this one builds and lints the plan without
  // it; when the schema rejects the text, that work is thrown away and
  // the chain runs from the start, so the result is always the same.
  uint64_t overlap_min_bytes = FrontEndOptions{}.overlap_min_bytes;
  // The caller knows the text is valid against the schema (the language
  // server after an edit lsp/schema_shortcut.h proves harmless): it is not
  // checked again, and the plan is built as beside a validation that
  // accepted it (BuildAccepted), which gives what ParsePlan would.
  bool known_valid = false;
};
// The same for a plan held in memory; `path` is the name diagnostics use.
[[nodiscard]] FileResult LintXml(std::string_view xml, const std::string& path,
                                 std::span<const Code> disabled,
                                 const DeepCheckOptions& deep = {},
                                 const XmlLintOptions& options = {});

// The deep check alone, on a plan that LintFile or LintXml linted without
// errors with the deep check disabled (the language server runs it later,
// on a worker thread): the findings to report (neither disabled nor
// suppressed) and the summary, unset when it does not apply.
struct DeepResult {
  std::vector<Diagnostic> diagnostics;
  size_t suppressed = 0;
  std::optional<DeepCheckSummary> summary;
};
[[nodiscard]] DeepResult DeepCheck(const Plan& plan,
                                   std::span<const Code> disabled,
                                   const DeepCheckOptions& deep = {});

}  // namespace biimaps::report

#endif  // BIIMAPS_REPORT_LINT_RUN_H_
