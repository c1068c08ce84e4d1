// SPDX-License-Identifier: Apache-2.0
// `biimaps lint --format sarif`: the report as a SARIF 2.1.0 log with one
// run. tool.driver.rules lists every code of the table (whether or not it
// was found), results point at their rule by id and index, locations are
// relative to the SRCROOT base (the directory biimaps ran in), columns
// are UTF-16 code units, and each result has a primaryLocationLineHash
// fingerprint so code-scanning services can follow a finding across
// edits. Output is byte-deterministic. Shape: docs/cli.md.
#ifndef BIIMAPS_REPORT_SARIF_OUTPUT_H_
#define BIIMAPS_REPORT_SARIF_OUTPUT_H_

#include <iosfwd>
#include <string>
#include <string_view>

#include "report/lint_report.h"
#include "report/source_cache.h"

namespace biimaps::report {

void WriteSarifReport(const LintReport& report, SourceCache& sources,
                      std::string_view tool_version, std::ostream& out);

// A path as a SARIF artifact URI: relative paths keep their form with '/'
// separators ("./" dropped) and are percent-encoded; absolute ones become
// file:// URIs. `relative` tells which it was.
std::string ArtifactUri(std::string_view path, bool& relative);

// 16 hex digits: FNV-1a (64 bit) of code, URI and the source line with
// surrounding white space removed, each followed by a NUL byte.
std::string LineHash(std::string_view code, std::string_view uri,
                     std::string_view line);

}  // namespace biimaps::report

#endif  // BIIMAPS_REPORT_SARIF_OUTPUT_H_
