// SPDX-License-Identifier: Apache-2.0
// Positions in a document's text: byte offsets (what the analyses use) and
// LSP positions (line from 0, character in the negotiated encoding: UTF-16
// code units by default, UTF-8 bytes when the client offers "utf-8").
// Lines end at "\n", "\r\n" or "\r", as the protocol says.
#ifndef BIIMAPS_LSP_TEXT_POSITION_H_
#define BIIMAPS_LSP_TEXT_POSITION_H_

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string_view>

#include "compiler/source_loc.h"

namespace biimaps::lsp {

enum class PositionEncoding { kUtf16, kUtf8 };

struct Position {
  uint32_t line = 0;
  uint32_t character = 0;
  friend bool operator==(const Position&, const Position&) = default;
};

struct Range {
  Position start;
  Position end;
  friend bool operator==(const Range&, const Range&) = default;
};

// Positions of one text, on its LineMap (compiler/source_loc.h): the text
// must outlive it, and the map (shared: the analysis of the same text maps
// its diagnostics' SourceLocs with it instead of building a second one).
// Conversions cost what LineMap's do (O(log lines), plus a bounded walk on
// lines that are not all ASCII).
class LineIndex {
 public:
  explicit LineIndex(std::string_view text);

  // A character past the end of its line clamps to the line's end, a line
  // past the last clamps to the end of the text (the protocol's rule).
  // A position inside a UTF-16 surrogate pair or a UTF-8 sequence maps to
  // the start of that character.
  [[nodiscard]] size_t OffsetOf(Position position,
                                PositionEncoding encoding) const;
  // An offset inside a multi-byte character maps to its start.
  [[nodiscard]] Position PositionOf(size_t offset,
                                    PositionEncoding encoding) const;
  [[nodiscard]] Range RangeOf(size_t begin, size_t end,
                              PositionEncoding encoding) const;
  [[nodiscard]] uint32_t line_count() const { return map_->line_count(); }
  // The text's LineMap, for as long as the caller holds it (valid while
  // the text is unchanged).
  [[nodiscard]] std::shared_ptr<const LineMap> map() const { return map_; }
  // Byte offset of the first byte of `line` (0-based), clamped.
  [[nodiscard]] size_t LineStart(uint32_t line) const;
  // Byte offset just past `line`'s content (before its terminator).
  [[nodiscard]] size_t LineContentEnd(uint32_t line) const;

 private:
  [[nodiscard]] size_t CharacterStart(size_t floor, size_t offset) const;

  std::string_view text_;
  std::shared_ptr<const LineMap> map_;
};

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_TEXT_POSITION_H_
