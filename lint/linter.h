// The linter: every static analysis of a plan that the front end has
// accepted (no errors in phases 1 and 2, see compiler/xml_frontend.h).
#ifndef BIIMAPS_LINT_LINTER_H_
#define BIIMAPS_LINT_LINTER_H_

#include <cstddef>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/plan.h"

namespace biimaps::lint {

struct LintOptions {
  std::vector<Code> disabled;  // --disable: never reported, not counted
};

struct LintSummary {
  size_t suppressed = 0;  // findings silenced by a goal's suppress attribute
};

// Runs every check on `plan` and reports findings to `sink`, in one pass
// each. Findings on a goal whose suppress attribute lists their code are
// counted in the summary instead of reported.
LintSummary Lint(const Plan& plan, const LintOptions& options,
                 DiagnosticSink& sink);

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_LINTER_H_
