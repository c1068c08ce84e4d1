// SPDX-License-Identifier: Apache-2.0
// Formatting a plan document (textDocument/formatting; docs/editors.md,
// "Formatting"): the canonical layout `biimaps decompile` prints
// (compiler/xml_writer.h), with the document's comments kept.
//
// The plan IR has no comments, so they are carried over by anchor: a
// comment belongs to the element that follows it in the same parent and
// is written again on its own line just before that element, at its
// indentation; a comment after the last element of a parent is written
// before the parent's end tag (or before the parent itself when the
// canonical layout writes it empty); one before or after the root stays
// before or after it. Elements are matched between the two texts by
// their path from the root, each step being the element name and its
// name attribute, or, without one, its position among same-named
// siblings; a comment whose element the canonical layout leaves out goes
// to that element's parent. Comment text is kept byte for byte.
#ifndef BIIMAPS_LSP_FORMAT_H_
#define BIIMAPS_LSP_FORMAT_H_

#include <optional>
#include <string>
#include <string_view>

#include "lsp/cancel.h"

namespace biimaps::lsp {

struct FormatResult {
  std::optional<std::string> text;  // unset: not formatted, see `error`
  std::string error;
};

// The formatted text of the plan document `text` (`path` names it in
// messages). Refuses, with an error and no text, a document the front end
// reports an error in (it does not parse, or the canonical layout could
// not say what it says: an unresolved reference would be written empty),
// and one holding a processing instruction, DOCTYPE or CDATA section,
// which the layout cannot keep. Formatting a formatted text gives it back
// unchanged. `cancel` is checked between the phases (Cancelled).
[[nodiscard]] FormatResult FormatPlan(std::string_view text,
                                      const std::string& path,
                                      const CancelToken& cancel = {});

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_FORMAT_H_
