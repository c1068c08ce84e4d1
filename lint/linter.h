// SPDX-License-Identifier: Apache-2.0
// The linter: every static analysis of a plan that the front end has
// accepted (no errors in phases 1 and 2, see compiler/xml_frontend.h).
#ifndef BIIMAPS_LINT_LINTER_H_
#define BIIMAPS_LINT_LINTER_H_

#include <cstddef>
#include <span>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"

namespace biimaps::lint {

struct LintOptions {
  std::vector<Code> disabled;  // --disable: never reported, not counted
  // When not empty, only the checks of these names (lint/check.h) run, in
  // table order: the language server re-runs those an edit can affect
  // (lsp/plan_patch.h).
  std::vector<std::string_view> only;
};

struct LintSummary {
  size_t suppressed = 0;  // findings silenced by a goal's suppress attribute
};

// Runs every check on `plan` and reports findings to `sink`, in one pass
// each. Findings on a goal whose suppress attribute lists their code are
// counted in the summary instead of reported. A finding is on the goal
// whose element holds its primary location: the goal itself or one of its
// dependencies, constraints, condition or operation (for a cycle, the goal
// whose dependency starts it); findings outside any goal (a vehicle of the
// fleet) cannot be suppressed. The checks and their codes are listed in
// lint/check.h; every analysis is iterative (no recursion on plan depth).
// Meant for plans the front end accepted; a reference left unresolved
// (kNone) is skipped, never dereferenced.
LintSummary Lint(const Plan& plan, const LintOptions& options,
                 DiagnosticSink& sink);

// The names of the checks whose findings can depend on Goal::priority
// (directly or through compiler/effective_priority.h); every other check's
// findings are the same for two plans that differ only in goals'
// priorities. A check that starts reading priorities must be listed here:
// the language server keeps the other checks' findings over a priority
// edit (lsp/plan_patch.h), and tests/lsp/lsp_plan_patch_test.cc compares
// that with a full run.
std::span<const std::string_view> ChecksReadingPriority();

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_LINTER_H_
