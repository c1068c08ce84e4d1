// SPDX-License-Identifier: Apache-2.0
// The explain table (compiler/rule_help.def): for each diagnostic code,
// what it means and why it matters, the usual fix, and a bad and a good
// example plan. `biimaps explain`, the SARIF rule descriptions and
// docs/diagnostics.md all come from it; a test runs every example through
// the real pipeline (the bad one must produce its code, the good one must
// lint clean).
#ifndef BIIMAPS_COMPILER_RULE_HELP_H_
#define BIIMAPS_COMPILER_RULE_HELP_H_

#include <span>
#include <string>
#include <string_view>

#include "compiler/diagnostic.h"

namespace biimaps {

struct RuleHelp {
  Code code;
  std::string_view explanation;   // what it means, why it matters, limits
  std::string_view fix;           // the usual fix
  std::string_view bad_example;   // a plan that produces the code
  std::string_view good_example;  // the same plan, fixed; lints clean
};

// Every row, in code order. Examples have no leading or trailing newlines.
std::span<const RuleHelp> AllRuleHelp();

// The row of `code`, or nullptr when none has been written yet.
const RuleHelp* FindRuleHelp(Code code);

// Where the rule is documented: its section of docs/diagnostics.md, as an
// absolute URI ("<docs>/diagnostics.md#bim101-duplicate-goal-name", the
// anchor GitHub and most Markdown viewers give the heading). <docs> is the
// build setting BIIMAPS_DOCS_URL; by default file:///usr/share/doc/biimaps,
// where the Debian package installs the docs. SARIF's helpUri and the
// language server's codeDescription use it.
std::string RuleDocsUri(Code code);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_RULE_HELP_H_
