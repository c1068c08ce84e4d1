// SPDX-License-Identifier: Apache-2.0
#include "lsp/schema_shortcut.h"

#include <algorithm>
#include <cstring>
#include <optional>

namespace biimaps::lsp {
namespace {

// XSD whiteSpace="collapse" on a value with no tab, newline or carriage
// return (those are refused before): leading and trailing spaces go;
// inner spaces stay, and no integer or boolean allows them.
std::string_view Collapse(std::string_view value) {
  const size_t begin = value.find_first_not_of(' ');
  if (begin == std::string_view::npos) return {};
  return value.substr(begin, value.find_last_not_of(' ') + 1 - begin);
}

// xs:integer ([-+]?[0-9]+) with minInclusive 1, maxInclusive 10.
bool IsPriority(std::string_view value) {
  value = Collapse(value);
  if (!value.empty() && value[0] == '-') return false;  // at most 0
  if (!value.empty() && value[0] == '+') value.remove_prefix(1);
  if (value.empty() || !std::all_of(value.begin(), value.end(), [](char c) {
        return c >= '0' && c <= '9';
      })) {
    return false;
  }
  value.remove_prefix(std::min(value.find_first_not_of('0'), value.size()));
  return value == "1" || value == "2" || value == "3" || value == "4" ||
         value == "5" || value == "6" || value == "7" || value == "8" ||
         value == "9" || value == "10";
}

// xs:boolean: true, false, 1, 0.
bool IsBoolean(std::string_view value) {
  value = Collapse(value);
  return value == "true" || value == "false" || value == "1" || value == "0";
}

// The simple forms of xs:double: an optional sign, then digits with an
// optional fraction ("12", "-0.5", "3.", ".25"), at most 30 digits so the
// value is far inside the type's range. True only for those; false for
// everything else, valid or not ("1e3", "INF", "NaN" and the rest go to the
// schema).
bool IsPlainDouble(std::string_view value) {
  value = Collapse(value);
  if (!value.empty() && (value[0] == '-' || value[0] == '+')) {
    value.remove_prefix(1);
  }
  size_t digits = 0;
  bool dot = false;
  for (char c : value) {
    if (c == '.' && !dot) {
      dot = true;
    } else if (c >= '0' && c <= '9') {
      ++digits;
    } else {
      return false;
    }
  }
  return digits >= 1 && digits <= 30;
}

// What may be typed inside a value without changing the document's
// structure or needing the XML parser to decode it.
bool IsPlainValue(std::string_view value) {
  return std::none_of(value.begin(), value.end(), [](char c) {
    return c == '<' || c == '&' || c == '"' || c == '\'' ||
           static_cast<unsigned char>(c) < 0x20;
  });
}

// xs:string restricted by minLength 1 and the pattern ".*\S.*" (Name in
// schema/biimaps.xsd), on a value IsPlainValue accepted: printable ASCII
// only (no '\n' or '\r', which '.' does not match, and no character that
// is not an XML Char), so the pattern holds exactly when one character is
// not a space ('\S' is anything but space, tab, newline, carriage return).
// Nullopt for a value with any other byte: the schema decides it.
std::optional<bool> IsName(std::string_view value) {
  if (std::any_of(value.begin(), value.end(), [](char c) {
        return static_cast<unsigned char>(c) < 0x20 ||
               static_cast<unsigned char>(c) >= 0x7F;
      })) {
    return std::nullopt;
  }
  return value.find_first_not_of(' ') != std::string_view::npos;
}

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool AllSpace(std::string_view s) {
  return std::all_of(s.begin(), s.end(), IsSpace);
}

// Whether `edit` changes only whitespace, in a start tag outside every
// value or between two pieces of markup, in a way that keeps the text
// well-formed and valid (see the header).
bool NeutralWhitespace(std::string_view old_text, const XmlOutline& outline,
                       std::string_view text, const TextEdit& edit) {
  const std::string_view removed =
      old_text.substr(edit.begin, edit.old_end - edit.begin);
  const std::string_view typed =
      text.substr(edit.begin, edit.new_end - edit.begin);
  if (!AllSpace(removed) || !AllSpace(typed)) return false;
  // The whole run of whitespace the edit is in, in the old text.
  size_t run_begin = edit.begin;
  while (run_begin > 0 && IsSpace(old_text[run_begin - 1])) --run_begin;
  size_t run_end = edit.old_end;
  while (run_end < old_text.size() && IsSpace(old_text[run_end])) ++run_end;
  if (run_begin == 0 || run_end == old_text.size()) return false;
  const size_t old_run = run_end - run_begin;
  const size_t new_run = old_run - removed.size() + typed.size();
  const char left = old_text[run_begin - 1];
  const char right = old_text[run_end];
  const uint32_t e = outline.ElementAt(edit.begin);
  if (e != kNoElement && edit.begin > outline.elements[e].begin &&
      edit.begin < outline.elements[e].tag_end) {
    const XmlElement& element = outline.elements[e];
    if (!element.tag_closed || run_begin < element.name_end ||
        run_end >= element.tag_end) {
      return false;
    }
    for (const XmlAttribute& a : element.attributes) {
      if (a.has_value && a.value_begin <= run_end && run_begin <= a.value_end) {
        return false;  // in or at a value
      }
    }
    // Whitespace is optional before '>', '/>' and around '=', required
    // between the name and an attribute and between two attributes.
    return new_run > 0 || right == '>' || right == '/' || right == '=' ||
           left == '=';
  }
  // Between '>' and '<': whitespace that was there is allowed there (the
  // content is element-only, or it is outside the root), and none is too.
  return left == '>' && right == '<' && (old_run > 0 || new_run == 0);
}

// Where the markup-free stretch before `offset` starts: the end of the
// last element that ends at or before it in the content of the innermost
// element holding it (or its start tag's end), or of the last root before
// it (or 0). Nullopt when `offset` is inside a tag.
std::optional<size_t> StretchStart(const XmlOutline& outline, size_t offset) {
  const uint32_t e = outline.ElementAt(offset);
  const std::vector<uint32_t>* siblings = &outline.roots;
  size_t from = 0;
  if (e != kNoElement) {
    const XmlElement& element = outline.elements[e];
    if (!element.tag_closed || offset < element.tag_end) return std::nullopt;
    siblings = &element.children;
    from = element.tag_end;
  }
  // The siblings are in document order: the last one ending by `offset`.
  auto after = std::partition_point(
      siblings->begin(), siblings->end(),
      [&](uint32_t c) { return outline.elements[c].end <= offset; });
  if (after != siblings->begin()) from = outline.elements[*(after - 1)].end;
  return from;
}

// Whether `edit` changes only characters inside one comment and leaves
// it a comment: the bytes typed are printable ASCII, tab, newline or
// carriage return, and no "--" is made nor a '-' left last.
bool NeutralComment(std::string_view old_text, const XmlOutline& outline,
                    std::string_view text, const TextEdit& edit) {
  const std::optional<size_t> from = StretchStart(outline, edit.begin);
  if (!from) return false;
  // From there to the edit, only character data, comments and
  // processing instructions can come before the next element.
  for (size_t at = *from;;) {
    const size_t open = old_text.find('<', at);
    if (open == std::string_view::npos || open >= edit.begin) return false;
    const bool comment = old_text.compare(open, 4, "<!--") == 0;
    if (!comment && old_text.compare(open, 2, "<?") != 0) return false;
    const size_t close =
        old_text.find(comment ? "-->" : "?>", open + (comment ? 4 : 2));
    if (close == std::string_view::npos) return false;
    if (comment && edit.begin >= open + 4 && edit.old_end <= close) {
      const size_t content = open + 4;
      const size_t new_close = close - edit.old_end + edit.new_end;
      for (size_t i = edit.begin; i < edit.new_end; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if ((c < 0x20 || c >= 0x7F) && c != '\t' && c != '\n' && c != '\r') {
          return false;
        }
      }
      const size_t window =
          std::max(content, edit.begin) - (edit.begin > content ? 1 : 0);
      const std::string_view near =
          text.substr(window, std::min(new_close, edit.new_end + 1) - window);
      if (near.find("--") != std::string_view::npos) return false;
      return new_close == content || text[new_close - 1] != '-';
    }
    if (close >= edit.begin) return false;
    at = close + 2;
  }
}

}  // namespace

bool IsDoubleAttribute(std::string_view attribute) {
  for (std::string_view name : kDoubleAttributes) {
    if (attribute == name) return true;
  }
  return false;
}

std::optional<bool> DecideAttributeValue(std::string_view element,
                                         std::string_view attribute,
                                         std::string_view value) {
  if (attribute == "priority" && (element == "goal" || element == "targets")) {
    return IsPriority(value);
  }
  if (element == "goal" &&
      (attribute == "floating" || attribute == "execution-lock" ||
       attribute == "completion-lock")) {
    return IsBoolean(value);
  }
  if (IsDoubleAttribute(attribute) && IsPlainDouble(value)) return true;
  if (IsNameAttribute(element, attribute)) return IsName(value);
  return std::nullopt;
}

bool KnownSchemaValid(const XmlOutline& old_outline,
                      const ValueEdit& value_edit) {
  const XmlElement& element = old_outline.elements[value_edit.element];
  if (!element.tag_closed || !IsPlainValue(value_edit.value)) return false;
  return DecideAttributeValue(element.name,
                              element.attributes[value_edit.attribute].name,
                              value_edit.value)
      .value_or(false);
}

bool IsNameAttribute(std::string_view element, std::string_view attribute) {
  if (attribute == "ref") return true;
  if (attribute != "name") return false;
  return std::find(std::begin(kUniqueNameElements),
                   std::end(kUniqueNameElements),
                   element) == std::end(kUniqueNameElements);
}

bool KnownNeutral(std::string_view old_text, const XmlOutline& old_outline,
                  std::string_view text, const TextEdit& edit) {
  if (edit.empty()) return true;
  return NeutralWhitespace(old_text, old_outline, text, edit) ||
         NeutralComment(old_text, old_outline, text, edit);
}

bool KnownSchemaValid(std::string_view old_text, const XmlOutline& old_outline,
                      std::string_view text, const TextEdit& edit) {
  if (edit.empty()) return true;
  const std::optional<ValueEdit> value_edit =
      FindValueEdit(old_text, old_outline, text, edit);
  if (value_edit) return KnownSchemaValid(old_outline, *value_edit);
  return KnownNeutral(old_text, old_outline, text, edit);
}

bool KnownSchemaValid(std::string_view old_text, const XmlOutline& old_outline,
                      std::string_view text) {
  return KnownSchemaValid(old_text, old_outline, text,
                          Difference(old_text, text));
}

}  // namespace biimaps::lsp
