#include "compiler/source_loc.h"

#include <algorithm>

namespace biimaps {
void AppendCodePointUtf8(uint32_t cp, std::string& out) {
  if (cp < 0x80) {
    out.push_back(static_cast<char>(cp));
  } else if (cp < 0x800) {
    out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else if (cp < 0x10000) {
    out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  } else {
    out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
    out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
  }
}

Utf8Step Utf8StepAt(std::string_view s, size_t i) {
  auto b = static_cast<unsigned char>(s[i]);
  size_t n = 1;
  uint32_t units = 1;
  if (b >= 0xF0 && b < 0xF8) {
    n = 4;
    units = 2;
  } else if (b >= 0xE0 && b < 0xF0) {
    n = 3;
  } else if (b >= 0xC0 && b < 0xE0) {
    n = 2;
  }
  if (i + n > s.size()) return {1, 1};
  return {n, units};
}

LineMap::LineMap(std::string_view text) : text_(text) {
  starts_.push_back(0);
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') {
      starts_.push_back(i + 1);
    } else if (text[i] == '\r') {
      if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
      starts_.push_back(i + 1);
    }
  }
}

SourceLoc LineMap::LocOf(size_t offset) const {
  offset = std::min(offset, text_.size());
  auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
  size_t line_index = static_cast<size_t>(it - starts_.begin()) - 1;
  uint32_t column = 1;
  for (size_t i = starts_[line_index]; i < offset;) {
    Utf8Step step = Utf8StepAt(text_, i);
    column += step.units;
    i += step.bytes;
  }
  return {static_cast<uint32_t>(line_index + 1), column};
}

size_t LineMap::OffsetOf(SourceLoc loc) const {
  if (loc.line == 0) return 0;
  if (loc.line > starts_.size()) return text_.size();
  size_t i = starts_[loc.line - 1];
  uint32_t column = 1;
  while (i < text_.size() && column < loc.column && text_[i] != '\n' &&
         text_[i] != '\r') {
    Utf8Step step = Utf8StepAt(text_, i);
    column += step.units;
    i += step.bytes;
  }
  return i;
}

std::string_view LineMap::Line(uint32_t line) const {
  if (line == 0 || line > starts_.size()) return {};
  size_t begin = starts_[line - 1];
  size_t end = line < starts_.size() ? starts_[line] : text_.size();
  while (end > begin && (text_[end - 1] == '\n' || text_[end - 1] == '\r')) {
    --end;
  }
  return text_.substr(begin, end - begin);
}

}  // namespace biimaps
