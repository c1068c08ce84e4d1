// SPDX-License-Identifier: Apache-2.0
// Source locations in plan files.
#ifndef BIIMAPS_COMPILER_SOURCE_LOC_H_
#define BIIMAPS_COMPILER_SOURCE_LOC_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace biimaps {

// A position in a text file. line and column count from 1; column counts
// UTF-16 code units (what xerces-c reports, and SARIF's "utf16CodeUnits").
// line == 0 means "no location" (e.g. a whole-file problem).
struct SourceLoc {
  uint32_t line = 0;
  uint32_t column = 0;

  [[nodiscard]] bool valid() const { return line != 0; }
  friend bool operator==(const SourceLoc&, const SourceLoc&) = default;
  // clang-tidy 14 takes the comparison category's literal 0 in the
  // defaulted <=> for a null pointer (fixed in clang-tidy 15).
  // NOLINTNEXTLINE(modernize-use-nullptr)
  friend auto operator<=>(const SourceLoc&, const SourceLoc&) = default;
};

// The UTF-8 sequence that starts at s[i]: its length in bytes and the
// UTF-16 units it stands for. A byte that starts no sequence, or one cut
// short by the end of `s`, counts as one byte and one unit, so every
// offset has a column.
struct Utf8Step {
  size_t bytes;
  uint32_t units;
};
[[nodiscard]] Utf8Step Utf8StepAt(std::string_view s, size_t i);

// Appends the UTF-8 form of the code point `cp` (at most U+10FFFF) to
// `out`.
void AppendCodePointUtf8(uint32_t cp, std::string& out);

// Maps between byte offsets and SourceLocs of one text buffer. The buffer
// must outlive the map. Each lookup costs O(log lines) plus, on a line
// that is not all ASCII, a walk of at most 256 bytes.
class LineMap {
 public:
  explicit LineMap(std::string_view text);

  [[nodiscard]] SourceLoc LocOf(size_t offset) const;
  // Byte offset of loc, clamped to the buffer; a column past the end of
  // its line clamps to the line's end, one inside a character (the second
  // unit of a surrogate pair) maps to that character's start.
  [[nodiscard]] size_t OffsetOf(SourceLoc loc) const;
  // The text of line `line` (1-based) without its line terminator; empty
  // when out of range.
  [[nodiscard]] std::string_view Line(uint32_t line) const;
  [[nodiscard]] uint32_t line_count() const {
    return static_cast<uint32_t>(starts_.size());
  }

 private:
  // A place the column walk of a line passes: its byte offset and column.
  struct Checkpoint {
    size_t offset;
    uint32_t column;
  };
  static constexpr size_t kStride = 256;
  void AddCheckpoints(size_t begin, size_t end);
  [[nodiscard]] Checkpoint Resume(size_t begin, size_t end, size_t offset,
                                  uint32_t column) const;
  [[nodiscard]] size_t LineEnd(size_t line_index) const;

  std::string_view text_;
  std::vector<size_t> starts_;  // byte offset of each line's first byte
  std::vector<bool> ascii_;     // per line: all ASCII (columns are bytes)
  // Of lines longer than kStride that are not all ASCII, in text order.
  std::vector<Checkpoint> checkpoints_;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_SOURCE_LOC_H_
