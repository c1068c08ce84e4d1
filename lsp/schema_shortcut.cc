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

bool KnownSchemaValid(std::string_view old_text, const XmlOutline& old_outline,
                      std::string_view text) {
  const TextEdit edit = Difference(old_text, text);
  if (edit.empty()) return true;
  const std::optional<ValueEdit> value_edit =
      FindValueEdit(old_text, old_outline, text, edit);
  return value_edit && KnownSchemaValid(old_outline, *value_edit);
}

}  // namespace biimaps::lsp
