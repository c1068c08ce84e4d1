// SPDX-License-Identifier: Apache-2.0
#include "compiler/source_loc.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "compiler/text_scan.h"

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
  if (text.find('\r') == std::string_view::npos) {
    // Only "\n" ends lines: memchr finds them.
    for (size_t i = text.find('\n'); i != std::string_view::npos;
         i = text.find('\n', i + 1)) {
      starts_.push_back(i + 1);
    }
  } else {
    for (size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') {
        starts_.push_back(i + 1);
      } else if (text[i] == '\r') {
        if (i + 1 < text.size() && text[i + 1] == '\n') ++i;
        starts_.push_back(i + 1);
      }
    }
  }
  const bool all_ascii = IsAscii(text);
  ascii_.assign(starts_.size(), all_ascii);
  if (all_ascii) return;
  for (size_t line = 0; line < starts_.size(); ++line) {
    const size_t begin = starts_[line];
    const size_t end =
        line + 1 < starts_.size() ? starts_[line + 1] : text.size();
    ascii_[line] = IsAscii(text.substr(begin, end - begin));
    if (!ascii_[line] && end - begin > kStride) AddCheckpoints(begin, end);
  }
}

// The walk OffsetOf and LocOf make from a line's start, remembered every
// kStride bytes: either resumes at the last checkpoint before its target,
// so a long line of other scripts costs no more per lookup than a short
// one (40,000 diagnostics on one line would otherwise walk it 40,000
// times).
void LineMap::AddCheckpoints(size_t begin, size_t end) {
  uint32_t column = 1;
  size_t last = begin;
  for (size_t i = begin; i < end && text_[i] != '\n' && text_[i] != '\r';) {
    if (i - last >= kStride) {
      checkpoints_.push_back({i, column});
      last = i;
    }
    const Utf8Step step = Utf8StepAt(text_, i);
    column += step.units;
    i += step.bytes;
  }
}

// The last checkpoint of the line [begin, end) at or before `offset`, or
// with a column at or before `column`; {begin, 1} when there is none.
LineMap::Checkpoint LineMap::Resume(size_t begin, size_t end, size_t offset,
                                    uint32_t column) const {
  auto first = std::lower_bound(
      checkpoints_.begin(), checkpoints_.end(), begin,
      [](const Checkpoint& c, size_t at) { return c.offset < at; });
  auto past = std::lower_bound(
      first, checkpoints_.end(), end,
      [](const Checkpoint& c, size_t at) { return c.offset < at; });
  auto after = std::upper_bound(
      first, past, Checkpoint{offset, column},
      [](const Checkpoint& want, const Checkpoint& c) {
        return c.offset > want.offset || c.column > want.column;
      });
  if (after == first) return {begin, 1};
  return *(after - 1);
}

SourceLoc LineMap::LocOf(size_t offset) const {
  offset = std::min(offset, text_.size());
  auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
  size_t line_index = static_cast<size_t>(it - starts_.begin()) - 1;
  const size_t begin = starts_[line_index];
  if (ascii_[line_index]) {
    return {static_cast<uint32_t>(line_index + 1),
            static_cast<uint32_t>(offset - begin + 1)};
  }
  const Checkpoint from = Resume(begin, LineEnd(line_index), offset,
                                 std::numeric_limits<uint32_t>::max());
  uint32_t column = from.column;
  for (size_t i = from.offset; i < offset;) {
    Utf8Step step = Utf8StepAt(text_, i);
    column += step.units;
    i += step.bytes;
  }
  return {static_cast<uint32_t>(line_index + 1), column};
}

size_t LineMap::OffsetOf(SourceLoc loc) const {
  if (loc.line == 0) return 0;
  if (loc.line > starts_.size()) return text_.size();
  const size_t line_index = loc.line - 1;
  const size_t begin = starts_[line_index];
  if (ascii_[line_index]) {
    const size_t end = LineEnd(line_index);
    size_t content_end = end;
    while (content_end > begin &&
           (text_[content_end - 1] == '\n' || text_[content_end - 1] == '\r')) {
      --content_end;
    }
    const size_t column = loc.column == 0 ? 1 : loc.column;
    return std::min(begin + column - 1, content_end);
  }
  const Checkpoint from =
      Resume(begin, LineEnd(line_index), text_.size(), loc.column);
  size_t i = from.offset;
  uint32_t column = from.column;
  while (i < text_.size() && column < loc.column && text_[i] != '\n' &&
         text_[i] != '\r') {
    Utf8Step step = Utf8StepAt(text_, i);
    // A column inside a surrogate pair stops at its character's start.
    if (column + step.units > loc.column) break;
    column += step.units;
    i += step.bytes;
  }
  return i;
}

size_t LineMap::LineEnd(size_t line_index) const {
  return line_index + 1 < starts_.size() ? starts_[line_index + 1]
                                         : text_.size();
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
