// SPDX-License-Identifier: Apache-2.0
// `biimaps lint --format json`: the report as one JSON document, shape
// version 1 (docs/cli.md). Keys are in a fixed order and the output is
// byte-deterministic: 2-space indent, UTF-8, a final newline.
#ifndef BIIMAPS_REPORT_JSON_OUTPUT_H_
#define BIIMAPS_REPORT_JSON_OUTPUT_H_

#include <iosfwd>

#include "report/lint_report.h"

namespace biimaps::report {

void WriteJsonReport(const LintReport& report, std::ostream& out);

}  // namespace biimaps::report

#endif  // BIIMAPS_REPORT_JSON_OUTPUT_H_
