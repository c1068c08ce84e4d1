// SPDX-License-Identifier: Apache-2.0
// When the language server may skip the schema check of an edit
// (docs/editors.md, "Edit speed"). Typing in a big plan mostly changes one
// attribute value, and xerces' schema pass is then most of the time to
// fresh diagnostics; for the attributes below, whether the new value is
// valid for its XSD type is decided here exactly, so the pass can be
// skipped without losing any finding.
//
// Why nothing is lost: the previous text was accepted by the schema (its
// front end reported no document-phase error: Analysis::schema_valid),
// and the new text differs from it in one of these ways only:
//
// - Inside one attribute value that contains no '<', '&', quote or
//   control character: the text is still well-formed, has the same
//   elements and attributes, and only that value's validity can have
//   changed. The value's validity is decided by its XSD type's own rule
//   (whitespace collapsed, then the lexical form and the facets), which
//   tests/lsp/lsp_edit_speed_test.cc checks against xerces on every value
//   class. The schema's other constraints (sequences, required
//   attributes) do not read values; its identity constraints (xs:unique
//   on the `name` of definitions and of world variables) read the `name`
//   of the elements in kUniqueNameElements, which are left to the schema.
// - Only whitespace, outside every attribute value: in a start tag, where
//   XML allows any run of it between the name and an attribute, between
//   attributes and around '=' (and requires one between the name and an
//   attribute and between two attributes, so a run there may not become
//   empty), and optional whitespace before '>' or "/>"; or between a '>'
//   and a '<', where a non-empty run the schema accepted stays accepted as
//   any other run, empty or not. A run between '>' and '<' is not in a
//   value (a value holds no '<') nor in a tag; it is in element content,
//   outside the root, or in a comment or processing instruction, which
//   the schema does not read. Schema validity reads whitespace in element
//   content only as "whitespace or not": the schema has no mixed or
//   simple content, so whitespace text is allowed in element-only
//   content and forbidden only in empty content, where a run that was
//   accepted cannot have been. A run that was empty is left to the schema
//   (`<surface></surface>` may not hold a space).
// - Only characters inside one comment, which the new characters (printable
//   ASCII, tab, newline, carriage return) keep a comment: no "--" made,
//   no '-' last. Comments are not read by the schema, and the edit adds
//   or removes no markup. The comment is found by reading forward from
//   the end of the element before it (or its parent's start tag), past
//   comments and processing instructions only, so a "<!--" in a
//   processing instruction is not taken for one.
//
// When anything else changed, the schema runs. The plan is built again in
// every case (a comment or whitespace edit moves the locations after it).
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

// The elements whose `name` an identity constraint of the schema reads
// (xs:unique UniqueDefinitionName on definitions/*, which holds number and
// coordinate, and UniqueVariableName on world/variable): their names are
// left to the schema. tests/lsp/lsp_edit_speed_test.cc reads the XSD to
// check that these are all the constraints and what they select.
inline constexpr std::string_view kUniqueNameElements[] = {
    "number", "coordinate", "variable"};

// The attributes of type Name (a non-blank xs:string) that no identity
// constraint reads: `ref` on every element and `name` on every element
// but kUniqueNameElements. tests/lsp/lsp_edit_speed_test.cc reads the XSD
// to check that every declaration of `name` and `ref` is a Name.
[[nodiscard]] bool IsNameAttribute(std::string_view element,
                                   std::string_view attribute);

// Whether `value` (as written between the quotes, with no entity or
// character reference) is valid for the XSD type of `attribute` on
// `element`, for the attributes whose type this decides: priority on goal
// and targets (Priority: xs:integer 1..10) and floating, execution-lock,
// completion-lock on goal (xs:boolean), decided both ways; the
// kDoubleAttributes, decided valid for the plain decimal forms only
// ("12", "-0.5", ".25", "3."); and the name attributes (IsNameAttribute),
// decided both ways when the value is printable ASCII (valid when one
// character is not a space). nullopt for every other attribute and value:
// the schema decides it.
[[nodiscard]] std::optional<bool> DecideAttributeValue(
    std::string_view element, std::string_view attribute,
    std::string_view value);

// Whether `text` is known to be schema-valid: `old_text` was (the caller
// knows: its front end reported no document-phase error),
// `old_outline` is its outline, and the two differ only inside one
// attribute value that DecideAttributeValue accepts, or as KnownNeutral
// accepts. False means "not known": validate.
[[nodiscard]] bool KnownSchemaValid(std::string_view old_text,
                                    const XmlOutline& old_outline,
                                    std::string_view text);
// The same for `edit`, Difference(old_text, text).
[[nodiscard]] bool KnownSchemaValid(std::string_view old_text,
                                    const XmlOutline& old_outline,
                                    std::string_view text,
                                    const TextEdit& edit);
// Whether `edit` (Difference(old_text, text), not inside a value) changes
// only whitespace or only a comment's characters as the header says
// keeps a valid text valid.
[[nodiscard]] bool KnownNeutral(std::string_view old_text,
                                const XmlOutline& old_outline,
                                std::string_view text, const TextEdit& edit);
// The same for the value edit FindValueEdit (lsp/incremental.h) found.
[[nodiscard]] bool KnownSchemaValid(const XmlOutline& old_outline,
                                    const ValueEdit& value_edit);

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_SCHEMA_SHORTCUT_H_
