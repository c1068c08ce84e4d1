// SPDX-License-Identifier: Apache-2.0
// The diagnostics table as documents: `biimaps rules` (text, markdown,
// JSON), `biimaps explain`, and the rule help in SARIF logs. All of it
// comes from compiler/diagnostics.def and compiler/rule_help.def;
// docs/diagnostics.md is exactly WriteRulesMarkdown's output.
#ifndef BIIMAPS_REPORT_RULE_DOCS_H_
#define BIIMAPS_REPORT_RULE_DOCS_H_

#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"

namespace biimaps::report {

// A message format with its placeholders shown as "<...>"
// ("duplicate goal name '<...>'"); "" when the format is only "{}".
std::string MessageShape(std::string_view format);

// The rule's explanation (its summary when it has no help row), and its
// help as plain text and as markdown: fix, then the bad and good examples.
std::string RuleDescription(const Rule& rule);
std::string RuleHelpText(const Rule& rule);
std::string RuleHelpMarkdown(const Rule& rule);

// One line per code: code, severity, slug, summary, aligned.
void WriteRulesText(std::ostream& out);
// {"version":1,"rules":[{code,severity,phase,slug,summary,message}...]}
void WriteRulesJson(std::ostream& out);
// The reference page docs/diagnostics.md.
void WriteRulesMarkdown(std::ostream& out);
// `biimaps explain`: everything about one code, wrapped for a terminal.
void WriteExplanation(const Rule& rule, std::ostream& out);

// The SARIF tags of a rule: its phase ("lint", "binary", ...) and its
// family, the docs' section title as a slug ("locks", "binary-plans").
std::vector<std::string> RuleTags(const Rule& rule);

// For a code ParseCode does not know: "did you mean 'BIM103'?" (or a
// slug) when one is close (compiler/spelling.h), else "".
std::string CodeSuggestion(std::string_view text);

}  // namespace biimaps::report

#endif  // BIIMAPS_REPORT_RULE_DOCS_H_
