// SPDX-License-Identifier: Apache-2.0
#include "lsp/incremental.h"

#include <algorithm>
#include <cstring>

namespace biimaps::lsp {
namespace {

// Every offset at or past `from` moves by `delta` (which may be negative:
// the value got shorter; the offsets then stay past the value's start).
void Shift(size_t& offset, size_t from, ptrdiff_t delta) {
  if (offset >= from) offset = static_cast<size_t>(offset + delta);
}

}  // namespace

TextEdit Difference(std::string_view old_text, std::string_view text) {
  const size_t shorter = std::min(old_text.size(), text.size());
  // Block by block with memcmp first (the texts are megabytes and differ
  // in a few bytes), then byte by byte inside the block that differs.
  constexpr size_t kBlock = 4096;
  size_t prefix = 0;
  while (prefix + kBlock <= shorter &&
         std::memcmp(old_text.data() + prefix, text.data() + prefix, kBlock) ==
             0) {
    prefix += kBlock;
  }
  while (prefix < shorter && old_text[prefix] == text[prefix]) ++prefix;
  const size_t most = shorter - prefix;  // the suffix may not overlap it
  const char* old_end = old_text.data() + old_text.size();
  const char* new_end = text.data() + text.size();
  size_t suffix = 0;
  while (suffix + kBlock <= most &&
         std::memcmp(old_end - suffix - kBlock, new_end - suffix - kBlock,
                     kBlock) == 0) {
    suffix += kBlock;
  }
  while (suffix < most && old_end[-1 - static_cast<ptrdiff_t>(suffix)] ==
                              new_end[-1 - static_cast<ptrdiff_t>(suffix)]) {
    ++suffix;
  }
  return {prefix, old_text.size() - suffix, text.size() - suffix};
}

std::optional<ValueEdit> FindValueEdit(std::string_view old_text,
                                       const XmlOutline& old_outline,
                                       std::string_view text,
                                       const TextEdit& edit) {
  if (edit.empty()) return std::nullopt;
  const uint32_t e = old_outline.ElementAt(edit.begin);
  if (e == kNoElement) return std::nullopt;
  const XmlElement& element = old_outline.elements[e];
  for (uint32_t k = 0; k < element.attributes.size(); ++k) {
    const XmlAttribute& a = element.attributes[k];
    if (!a.has_value || edit.begin < a.value_begin ||
        edit.old_end > a.value_end) {
      continue;
    }
    // The old value must end at its closing quote, not at a '<' or the
    // end of the text where an unterminated value stops.
    const char quote = old_text[a.value_begin - 1];
    if (a.value_end >= old_text.size() || old_text[a.value_end] != quote) {
      return std::nullopt;
    }
    const size_t new_value_end = a.value_end - edit.old_end + edit.new_end;
    const std::string_view value =
        text.substr(a.value_begin, new_value_end - a.value_begin);
    if (value.find(quote) != std::string_view::npos ||
        value.find('<') != std::string_view::npos) {
      return std::nullopt;
    }
    return ValueEdit{edit, e, k, a.value_end, value};
  }
  return std::nullopt;
}

void PatchOutline(XmlOutline& outline, const ValueEdit& v) {
  XmlAttribute& edited = outline.elements[v.element].attributes[v.attribute];
  // The edited value's start stays (an empty old value started at `from`
  // too, and would move with it); its end moves, its text is new.
  const size_t value_begin = edited.value_begin;
  const size_t from = v.old_value_end;
  const auto delta = static_cast<ptrdiff_t>(v.edit.new_end) -
                     static_cast<ptrdiff_t>(v.edit.old_end);
  if (delta != 0) {
    for (XmlElement& element : outline.elements) {
      Shift(element.begin, from, delta);
      Shift(element.name_end, from, delta);
      Shift(element.tag_end, from, delta);
      Shift(element.end, from, delta);
      for (XmlAttribute& a : element.attributes) {
        Shift(a.name_begin, from, delta);
        Shift(a.name_end, from, delta);
        Shift(a.value_begin, from, delta);
        Shift(a.value_end, from, delta);
      }
    }
  }
  edited.value_begin = value_begin;
  edited.value = DecodeXmlText(v.value);
}

void ShiftOutline(XmlOutline& outline, const TextEdit& edit) {
  const auto delta = static_cast<ptrdiff_t>(edit.new_end) -
                     static_cast<ptrdiff_t>(edit.old_end);
  if (delta == 0) return;
  const size_t at = edit.old_end;        // offsets at a character
  const size_t past = edit.old_end + 1;  // offsets just past one
  for (XmlElement& element : outline.elements) {
    Shift(element.begin, at, delta);
    Shift(element.name_end, past, delta);
    Shift(element.tag_end, past, delta);
    Shift(element.end, past, delta);
    for (XmlAttribute& a : element.attributes) {
      Shift(a.name_begin, at, delta);
      Shift(a.name_end, past, delta);
      Shift(a.value_begin, at, delta);
      Shift(a.value_end, at, delta);
    }
  }
}

bool EditsNames(const XmlOutline& outline, const ValueEdit& v) {
  const std::string& name =
      outline.elements[v.element].attributes[v.attribute].name;
  return name == "name" || name == "ref";
}

}  // namespace biimaps::lsp
