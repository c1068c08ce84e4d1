// SPDX-License-Identifier: Apache-2.0
// The text output of `biimaps lint`, clang style:
//
//   plan.xml:12:7: error: duplicate goal name 'Leg 1' [BIM101]
//       <goal name="Leg 1">
//             ^
//   plan.xml:8:7: note: first goal named 'Leg 1'
//       <goal name="Leg 1">
//             ^
//     help: rename one of the goals
//
// and, after all files, a summary line. The exact format is in docs/cli.md.
#ifndef BIIMAPS_REPORT_DIAGNOSTIC_PRINTER_H_
#define BIIMAPS_REPORT_DIAGNOSTIC_PRINTER_H_

#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>

#include "compiler/diagnostic.h"
#include "report/lint_report.h"
#include "report/source_cache.h"

namespace biimaps::report {

// Prints `d`, its notes and its help. Source lines come from `sources`;
// a location past the end of its file prints no source line.
// color: ANSI bold, red errors, magenta warnings, cyan notes, green caret.
void PrintDiagnostic(const Diagnostic& d, SourceCache& sources, bool color,
                     std::ostream& out);

// Every diagnostic of the report, then the summary line (if any).
void PrintTextReport(const LintReport& report, SourceCache& sources, bool color,
                     std::ostream& out);

// "2 errors, 1 warning generated (1 suppressed)." with each part only when
// non-zero; "no diagnostics generated (3 suppressed)." when only
// suppressed findings remain; "" when there is nothing at all.
std::string SummaryLine(const Tally& tally);

// The source line to show under a diagnostic and the caret line under its
// byte `caret_byte` (the printer finds it from the UTF-16 column with
// LineMap::OffsetOf, so a column past the end of the line puts the caret
// just after its last character). Tabs before the caret are repeated in
// the caret line so it aligns at any tab width; every other character
// counts as its display width (two spaces for East Asian wide characters
// and emoji, none for combining marks). Control characters and invalid
// UTF-8 are shown as '?', so hostile files cannot drive the terminal.
// Lines longer than 160 bytes are cut to a window around the caret, with
// "..." where text was left out.
struct SourceSnippet {
  std::string line;
  std::string caret;  // ends with '^'
};
SourceSnippet MakeSnippet(std::string_view line, size_t caret_byte);

}  // namespace biimaps::report

#endif  // BIIMAPS_REPORT_DIAGNOSTIC_PRINTER_H_
