// SPDX-License-Identifier: Apache-2.0
#include "compiler/position_map.h"

#include <cstring>

namespace biimaps {
namespace {

// True when every byte of [p, p + n) is ASCII; eight bytes at a time.
bool IsAscii(const char* p, size_t n) {
  uint64_t acc = 0;
  size_t i = 0;
  for (; i + 8 <= n; i += 8) {
    uint64_t word;
    std::memcpy(&word, p + i, 8);
    acc |= word;
  }
  for (; i < n; ++i) acc |= static_cast<unsigned char>(p[i]);
  return (acc & 0x8080808080808080ull) == 0;
}

}  // namespace

PositionMap::PositionMap(std::string_view text) : text_(text) {
  // Byte arithmetic only holds for UTF-8 (or ASCII) documents.
  utf8_ = !(text.size() >= 2 && ((text[0] == '\xFE' && text[1] == '\xFF') ||
                                 (text[0] == '\xFF' && text[1] == '\xFE') ||
                                 text[0] == '\0' || text[1] == '\0'));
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
    starts_.push_back(pos | (IsAscii(data + pos, eol - pos) ? 0 : kNonAscii));
    if (eol >= size) break;
    pos = eol + 1;
    if (data[eol] == '\r' && pos < size && data[pos] == '\n') ++pos;
  }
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
