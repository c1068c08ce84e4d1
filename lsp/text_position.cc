// SPDX-License-Identifier: Apache-2.0
#include "lsp/text_position.h"

#include <algorithm>

#include "compiler/source_loc.h"

namespace biimaps::lsp {
namespace {

// Units one character takes in `encoding` (Utf8StepAt decides where
// characters start, so a stray byte counts as one of each).
uint32_t UnitsOf(Utf8Step step, PositionEncoding encoding) {
  return encoding == PositionEncoding::kUtf8 ? static_cast<uint32_t>(step.bytes)
                                             : step.units;
}

}  // namespace

LineIndex::LineIndex(std::string_view text) : text_(text) {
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

size_t LineIndex::LineStart(uint32_t line) const {
  if (line >= starts_.size()) return text_.size();
  return starts_[line];
}

size_t LineIndex::LineContentEnd(uint32_t line) const {
  if (line >= starts_.size()) return text_.size();
  size_t end = line + 1 < starts_.size() ? starts_[line + 1] : text_.size();
  while (end > starts_[line] &&
         (text_[end - 1] == '\n' || text_[end - 1] == '\r')) {
    --end;
  }
  return end;
}

size_t LineIndex::OffsetOf(Position position, PositionEncoding encoding) const {
  if (position.line >= starts_.size()) return text_.size();
  size_t i = starts_[position.line];
  const size_t end = LineContentEnd(position.line);
  uint32_t column = 0;
  while (i < end) {
    Utf8Step step = Utf8StepAt(text_.substr(0, end), i);
    uint32_t units = UnitsOf(step, encoding);
    if (column + units > position.character) break;
    column += units;
    i += step.bytes;
  }
  return i;
}

Position LineIndex::PositionOf(size_t offset, PositionEncoding encoding) const {
  offset = std::min(offset, text_.size());
  auto it = std::upper_bound(starts_.begin(), starts_.end(), offset);
  const auto line = static_cast<uint32_t>(it - starts_.begin() - 1);
  size_t i = starts_[line];
  const size_t end = std::min(offset, LineContentEnd(line));
  Position position{line, 0};
  while (i < end) {
    Utf8Step step = Utf8StepAt(text_, i);
    if (i + step.bytes > end) break;
    position.character += UnitsOf(step, encoding);
    i += step.bytes;
  }
  return position;
}

Range LineIndex::RangeOf(size_t begin, size_t end,
                         PositionEncoding encoding) const {
  return {PositionOf(begin, encoding), PositionOf(end, encoding)};
}

}  // namespace biimaps::lsp
