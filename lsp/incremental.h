// SPDX-License-Identifier: Apache-2.0
// What the language server can carry over from the analysis of the last
// version of a document to the next (docs/editors.md, "Edit speed").
// Typing mostly changes one attribute value; the tolerant outline
// (lsp/xml_outline.h) and the name index (lsp/name_index.h) of the new
// text are then those of the old one with the value replaced and every
// later offset moved by the length difference, which costs a pass over
// the offsets instead of a scan of the text.
//
// Why that is exact: the outline scanner reads the text in one forward
// pass whose state at each point depends only on the text before it, and
// every look-ahead it makes from a point before the value stops before the
// value (the value sits inside a start tag the scanner reached by reading
// all of the text up to it). On the value itself it stops at the first
// quote of the value's kind or '<': when the old value ended at its
// closing quote and the new value contains neither, it stops at the same
// closing quote, now `delta` bytes later, and from there on reads the
// same bytes as before. tests/lsp/lsp_incremental_test.cc compares the
// result with a fresh scan after each of many random edits.
#ifndef BIIMAPS_LSP_INCREMENTAL_H_
#define BIIMAPS_LSP_INCREMENTAL_H_

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "lsp/name_index.h"
#include "lsp/xml_outline.h"

namespace biimaps::lsp {

// The one region in which two texts differ: [begin, old_end) of the old
// text became [begin, new_end) of the new (the longest common prefix, then
// the longest common suffix of what is left). Equal texts: begin ==
// old_end == new_end == size.
struct TextEdit {
  size_t begin = 0;
  size_t old_end = 0;
  size_t new_end = 0;
  [[nodiscard]] bool empty() const {
    return begin == old_end && begin == new_end;
  }
};
[[nodiscard]] TextEdit Difference(std::string_view old_text,
                                  std::string_view text);

// An edit inside one attribute value of the old outline.
struct ValueEdit {
  TextEdit edit;
  uint32_t element = kNoElement;  // in the old outline
  uint32_t attribute = 0;         // in that element's attributes
  size_t old_value_end = 0;       // the old value's closing quote
  std::string_view value;         // the new value, raw, in the new text
};

// The value edit `edit` is, when it lies inside one attribute value of
// `old_outline` (ScanOutline(old_text)) that ended at its closing quote,
// and the new value contains no quote of that kind and no '<'; else
// nullopt (the outline must be scanned again).
[[nodiscard]] std::optional<ValueEdit> FindValueEdit(
    std::string_view old_text, const XmlOutline& old_outline,
    std::string_view text, const TextEdit& edit);

// Makes `outline`, ScanOutline of the old text, into ScanOutline of the
// new one, for a value edit FindValueEdit found.
void PatchOutline(XmlOutline& outline, const ValueEdit& value_edit);

// Makes `outline`, ScanOutline of the old text, into ScanOutline of the
// new one, for an edit that lsp/schema_shortcut.h's KnownNeutral accepted
// on a text the schema accepted: whitespace only, in a start tag outside
// every value or between a '>' and a '<', or characters inside one
// comment that keep it a comment. The outline records elements and
// attributes only; the scanner skips whitespace in a tag and between
// markup, and a comment up to its first "-->", so it reads the same
// markup in the new text, the part after the edit moved by the edit's
// length difference: offsets that stand at a character (an element's
// '<', an attribute's name and value) move when they are at or past the
// edit's old end, and those just past one (name ends, tag ends, element
// ends) when they are past it. No offset stands inside the edited bytes,
// nor just past one of them. Every look-ahead the scanner makes from
// before the edit (the next '<', the comment's "-->", the closing quote)
// finds the same byte, moved, since the edit makes or removes none:
// whitespace next to '>' and '<' makes no "-->" or "?>", and the comment
// edit makes no "--". The name index moves with NameIndex::Shift(old_end).
void ShiftOutline(XmlOutline& outline, const TextEdit& edit);

// Whether the edited attribute is one IndexNames reads (a name or ref):
// then the element's own name site is classified again
// (NameIndex::Reindex); else NameIndex::Shift by the edit carries the
// names over.
[[nodiscard]] bool EditsNames(const XmlOutline& outline,
                              const ValueEdit& value_edit);

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_INCREMENTAL_H_
