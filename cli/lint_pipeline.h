// SPDX-License-Identifier: Apache-2.0
// The lint pipeline of `biimaps lint`: the lint chain of report/lint_run.h
// (front end, linter, deep check), the one copy the language server runs
// too. The names stay here for the CLI's commands and tests.
#ifndef BIIMAPS_CLI_LINT_PIPELINE_H_
#define BIIMAPS_CLI_LINT_PIPELINE_H_

#include "report/lint_run.h"

namespace biimaps::cli {

// SPDX-License-Identifier: Apache-2.0
using report::DeepCheckOptions;
using report::FileResult;
using report::LintFile;
using report::LintXml;

}  // namespace biimaps::cli

#endif  // BIIMAPS_CLI_LINT_PIPELINE_H_
