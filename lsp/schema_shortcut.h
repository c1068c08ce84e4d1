// SPDX-License-Identifier: Apache-2.0
// When the language server may skip the schema check of an edit
// (docs/editors.md, "Edit speed"). Typing in a big plan mostly changes one
// attribute value, and xerces' schema pass is then most of the time to
// fresh diagnostics; for the attributes below, whether the new value is
// valid for its XSD type is decided here exactly, so the pass can be
// skipped without losing any finding.
//
// Why nothing is lost: the previous text was accepted by the schema (the
// front end reported no error), and the new text differs from it only
// inside one attribute value that contains no '<', '&', quote or control
// character, so it is still well-formed, has the same elements and
// attributes, and only that value's validity can have changed. The
// schema's other constraints (sequences, required attributes, the
// xs:unique on definition and variable names) do not read these
// attributes. The value's validity is decided by its XSD type's own rule
// (whitespace collapsed, then the lexical form and the facets), which
// tests/lsp/lsp_edit_speed_test.cc checks against xerces on every value
// class. When anything else changed, the schema runs.
#ifndef BIIMAPS_LSP_SCHEMA_SHORTCUT_H_
#define BIIMAPS_LSP_SCHEMA_SHORTCUT_H_

#include <optional>
#include <string_view>

#include "lsp/incremental.h"
#include "lsp/xml_outline.h"

namespace biimaps::lsp {

// The attributes whose every declaration in schema/biimaps.xsd has type
// xs:double or a restriction of it without facets (Latitude, Longitude),
// on whatever element they appear: the numbers typed most (coordinates,
// speeds, durations). tests/lsp/lsp_edit_speed_test.cc reads the XSD to
// check that this still holds.
inline constexpr std::string_view kDoubleAttributes[] = {
    "x",          "y",       "z",      "lat",   "lon",
    "duration",   "speed",   "radius", "range", "heading",
    "leg-length", "spacing", "min",    "max",   "height"};
[[nodiscard]] bool IsDoubleAttribute(std::string_view attribute);

// Whether `value` (as written between the quotes, with no entity or
// character reference) is valid for the XSD type of `attribute` on
// `element`, for the attributes whose type this decides: priority on goal
// and targets (Priority: xs:integer 1..10) and floating, execution-lock,
// completion-lock on goal (xs:boolean), decided both ways; and the
// kDoubleAttributes, decided valid for the plain decimal forms only
// ("12", "-0.5", ".25", "3."). nullopt for every other attribute and
// value: the schema decides it.
[[nodiscard]] std::optional<bool> DecideAttributeValue(
    std::string_view element, std::string_view attribute,
    std::string_view value);

// Whether `text` is known to be schema-valid: `old_text` was (the caller
// knows: its front end reported no error), `old_outline` is its outline,
// and the two differ only inside one attribute value that
// DecideAttributeValue accepts. False means "not known": validate.
[[nodiscard]] bool KnownSchemaValid(std::string_view old_text,
                                    const XmlOutline& old_outline,
                                    std::string_view text);
// The same for the value edit FindValueEdit (lsp/incremental.h) found.
[[nodiscard]] bool KnownSchemaValid(const XmlOutline& old_outline,
                                    const ValueEdit& value_edit);

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_SCHEMA_SHORTCUT_H_
