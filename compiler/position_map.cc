// SPDX-License-Identifier: Apache-2.0
#include "compiler/position_map.h"

#include <cstring>

#include "compiler/text_scan.h"

namespace biimaps {

bool PositionMap::Usable(std::string_view text) {
  // Byte arithmetic only holds for UTF-8 (or ASCII) documents.
  return !(text.size() >= 2 && ((text[0] == '\xFE' && text[1] == '\xFF') ||
                                (text[0] == '\xFF' && text[1] == '\xFE') ||
                                text[0] == '\0' || text[1] == '\0'));
}

PositionMap::PositionMap(std::string_view text)
    : text_(text), utf8_(Usable(text)) {
  const char* data = text.data();
  const size_t size = text.size();
  const bool has_cr = size > 0 && std::memchr(data, '\r', size) != nullptr;
  starts_.reserve(size / 40 + 1);
  size_t pos = 0;
  while (true) {
    size_t eol = size;
    if (!has_cr) {
      const void* nl = std::memchr(data + pos, '\n', size - pos);
      if (nl != nullptr)
        eol = static_cast<size_t>(static_cast<const char*>(nl) - data);
    } else {
      for (eol = pos; eol < size && data[eol] != '\n' && data[eol] != '\r';)
        ++eol;
    }
    starts_.push_back(
        pos |
        (IsAscii(std::string_view(data + pos, eol - pos)) ? 0 : kNonAscii));
    if (eol >= size) break;
    pos = eol + 1;
    if (data[eol] == '\r' && pos < size && data[pos] == '\n') ++pos;
  }
}

void LineTracker::Walk(Position& at, size_t offset) const {
  constexpr uint64_t kOnes = 0x0101010101010101ULL;
  constexpr uint64_t kHigh = 0x8080808080808080ULL;
  // Nonzero when some byte of `w` is b.
  const auto has = [](uint64_t w, unsigned char b) {
    const uint64_t x = w ^ (kOnes * b);
    return (x - kOnes) & ~x & kHigh;
  };
  const auto* p = reinterpret_cast<const unsigned char*>(text_.data());
  size_t i = at.offset;
  uint32_t line = at.loc.line;
  uint32_t column = at.loc.column;
  while (i < offset) {
    // Eight ASCII bytes that end no line: eight columns.
    if (offset - i >= 8) {
      uint64_t word = 0;
      std::memcpy(&word, p + i, 8);
      if (((word & kHigh) | has(word, '\n') | has(word, '\r')) == 0) {
        column += 8;
        i += 8;
        continue;
      }
    }
    const unsigned char c = p[i];
    if (c == '\n') {
      ++line;
      column = 1;
    } else if (c == '\r') {
      // A CR before an LF is a column of its line, as PositionMap counts
      // it; the LF ends the line.
      if (i + 1 < text_.size() && p[i + 1] == '\n') {
        ++column;
      } else {
        ++line;
        column = 1;
      }
    } else if (c < 0x80) {
      ++column;
    } else if ((c & 0xC0) != 0x80) {
      // A sequence's first byte: its UTF-16 units (two for four bytes);
      // the bytes that continue it add none.
      column += c >= 0xF0 && c < 0xF8 ? 2 : 1;
    }
    ++i;
  }
  at.offset = i;
  at.loc = SourceLoc{line, column};
}

SourceLoc LocOfOffset(std::string_view text, size_t offset) {
  LineTracker lines(text);
  lines.AdvanceTo(offset);
  return lines.loc();
}

size_t FindAttribute(std::string_view tag, std::string_view name) {
  size_t i = 1;
  while (i < tag.size() && !std::strchr(" \t\r\n/>", tag[i]))
    ++i;  // element name
  while (i < tag.size()) {
    while (i < tag.size() && std::strchr(" \t\r\n", tag[i])) ++i;
    size_t begin = i;
    while (i < tag.size() && !std::strchr(" \t\r\n=/>", tag[i])) ++i;
    std::string_view attr = tag.substr(begin, i - begin);
    if (attr.empty()) return std::string_view::npos;
    while (i < tag.size() && std::strchr(" \t\r\n=", tag[i])) ++i;
    if (i >= tag.size() || (tag[i] != '"' && tag[i] != '\''))
      return std::string_view::npos;
    size_t close = tag.find(tag[i], i + 1);
    if (close == std::string_view::npos) return std::string_view::npos;
    if (attr == name) return begin;
    i = close + 1;
  }
  return std::string_view::npos;
}

}  // namespace biimaps
