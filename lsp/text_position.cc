// SPDX-License-Identifier: Apache-2.0
#include "lsp/text_position.h"

#include <algorithm>

namespace biimaps::lsp {
namespace {

bool IsContinuation(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

}  // namespace

// The UTF-16 arithmetic is LineMap's (compiler/source_loc.h), the one the
// front end's columns come from; only UTF-8 positions, which are bytes,
// are counted here.
LineIndex::LineIndex(std::string_view text)
    : text_(text), map_(std::make_shared<const LineMap>(text)) {}

size_t LineIndex::LineStart(uint32_t line) const {
  if (line >= line_count()) return text_.size();
  return static_cast<size_t>(map_->Line(line + 1).data() - text_.data());
}

size_t LineIndex::LineContentEnd(uint32_t line) const {
  if (line >= line_count()) return text_.size();
  return LineStart(line) + map_->Line(line + 1).size();
}

// Back from `offset` to the start of the character that holds it (as
// Utf8StepAt reads characters), not before `floor`.
size_t LineIndex::CharacterStart(size_t floor, size_t offset) const {
  size_t lead = offset;
  while (lead > floor && offset - lead < 3 && lead < text_.size() &&
         IsContinuation(text_[lead])) {
    --lead;
  }
  if (lead < offset && lead + Utf8StepAt(text_, lead).bytes > offset) {
    return lead;
  }
  return offset;
}

size_t LineIndex::OffsetOf(Position position, PositionEncoding encoding) const {
  if (position.line >= line_count()) return text_.size();
  if (encoding == PositionEncoding::kUtf16) {
    return map_->OffsetOf(SourceLoc{position.line + 1, position.character + 1});
  }
  const size_t begin = LineStart(position.line);
  const size_t end = LineContentEnd(position.line);
  return CharacterStart(
      begin, begin + std::min<size_t>(position.character, end - begin));
}

Position LineIndex::PositionOf(size_t offset, PositionEncoding encoding) const {
  offset = std::min(offset, text_.size());
  const uint32_t line = map_->LocOf(offset).line - 1;
  const size_t begin = LineStart(line);
  offset = CharacterStart(begin, std::min(offset, LineContentEnd(line)));
  if (encoding == PositionEncoding::kUtf8) {
    return {line, static_cast<uint32_t>(offset - begin)};
  }
  return {line, map_->LocOf(offset).column - 1};
}

Range LineIndex::RangeOf(size_t begin, size_t end,
                         PositionEncoding encoding) const {
  return {PositionOf(begin, encoding), PositionOf(end, encoding)};
}

}  // namespace biimaps::lsp
