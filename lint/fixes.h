// SPDX-License-Identifier: Apache-2.0
// Fixes with exactly one obvious answer (docs/cli.md#fix), as byte edits
// of the plan's text: `biimaps lint --fix` applies them, and an editor
// (a language server's code actions) can offer the same edits. Only the
// bytes of one attribute value or one element (with its own line) change;
// comments, layout and every other byte stay as they are.
#ifndef BIIMAPS_LINT_FIXES_H_
#define BIIMAPS_LINT_FIXES_H_

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/diagnostic.h"

namespace biimaps::lint {

// Replace text[begin, end) with `replacement`.
struct TextEdit {
  size_t begin = 0;
  size_t end = 0;
  std::string replacement;
  friend bool operator==(const TextEdit&, const TextEdit&) = default;
};

struct Fix {
  Code code;                    // the finding it fixes
  SourceLoc loc;                // the finding's location
  std::string description;      // "'Lge' -> 'Leg'", "removed 'unused'"
  std::vector<TextEdit> edits;  // non-overlapping, in text order
};

// The fixes for `diagnostics` (those of one file whose text is `xml`):
//   BIM103 (unknown goal): the reference's ref="..." value becomes the one
//     goal name within the did-you-mean threshold (compiler/spelling.h);
//     none when no name, or more than one, is that close;
//   BIM107 (unused definition): the definition's element is removed, with
//     its line when nothing else is on it.
// A finding whose text is not where and what it says (the file changed
// since) gets no fix. Fixes whose edits would overlap keep the first.
// In text order.
[[nodiscard]] std::vector<Fix> FixesFor(
    std::string_view xml, std::span<const Diagnostic> diagnostics);

// `xml` with every edit of `fixes` applied.
[[nodiscard]] std::string ApplyFixes(std::string_view xml,
                                     std::span<const Fix> fixes);

// A unified diff (3 lines of context) from `before` to `after`, headed
// "--- a/NAME" and "+++ b/NAME"; "" when they are equal.
[[nodiscard]] std::string UnifiedDiff(std::string_view name,
                                      std::string_view before,
                                      std::string_view after);

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_FIXES_H_
