// SPDX-License-Identifier: Apache-2.0
// Positions in a document as the front end reports them. xerces-c gives
// (line, UTF-16 column) just past a start tag; diagnostics want the tag's
// '<' and its attributes. PositionMap maps between those positions and
// byte offsets; TagSite is the ElementSite (compiler/plan_builder.h) of
// one start tag, from xerces' position. LineTracker and ScannedTagSite
// give the same locations for ScanXml's offsets, reading forward only.
// Internal to the front end (compiler/xml_frontend.cc,
// compiler/xerces_reader.cc).
#ifndef BIIMAPS_COMPILER_POSITION_MAP_H_
#define BIIMAPS_COMPILER_POSITION_MAP_H_

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "compiler/plan_builder.h"
#include "compiler/source_loc.h"

namespace biimaps {

// Maps xerces positions (line, UTF-16 column) to byte offsets and back.
// Lines are numbered as LineMap numbers them (LF, CRLF and lone CR end a
// line). A line of ASCII only, which is nearly every line of a plan, maps
// by arithmetic; other lines are walked, remembering where the last
// lookup ended on its line (lookups arrive in mostly increasing order), so
// the whole document costs linear time.
class PositionMap {
 public:
  // Builds the line table: one pass over `text`, which must outlive the
  // map.
  explicit PositionMap(std::string_view text);

  // Whether byte arithmetic holds for `text`: not UTF-16 or UTF-32 by its
  // first two bytes. What usable() says of a map of `text`.
  [[nodiscard]] static bool Usable(std::string_view text);
  [[nodiscard]] bool usable() const { return utf8_; }
  [[nodiscard]] std::string_view text() const { return text_; }

  // Byte offset of loc, clamped to its line (and to the text).
  size_t OffsetOf(SourceLoc loc) {
    if (loc.line == 0) return 0;
    if (loc.line > starts_.size()) return text_.size();
    const size_t start = Start(loc.line);
    if (Ascii(loc.line)) {
      const size_t column = loc.column == 0 ? 1 : loc.column;
      return std::min(start + column - 1, ContentEnd(loc.line));
    }
    if (loc.line != line_ || loc.column < column_) {
      line_ = loc.line;
      offset_ = start;
      column_ = 1;
    }
    while (column_ < loc.column && offset_ < text_.size() &&
           text_[offset_] != '\n' && text_[offset_] != '\r') {
      Step();
    }
    return offset_;
  }

  [[nodiscard]] SourceLoc LocOf(size_t offset) const {
    offset = std::min(offset, text_.size());
    // The last line starting at or before offset.
    size_t lo = 0;
    size_t hi = starts_.size();
    while (hi - lo > 1) {
      size_t mid = lo + (hi - lo) / 2;
      if ((starts_[mid] & ~kNonAscii) <= offset) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    const auto line = static_cast<uint32_t>(lo + 1);
    const size_t start = Start(line);
    if (Ascii(line))
      return SourceLoc{line, static_cast<uint32_t>(offset - start + 1)};
    uint32_t column = 1;
    for (size_t i = start; i < offset;) {
      const Utf8Step step = Utf8StepAt(text_, i);
      column += step.units;
      i += step.bytes;
    }
    return SourceLoc{line, column};
  }

  // Loc of `offset`, which is at or before `anchor` (at `anchor_offset`).
  [[nodiscard]] SourceLoc LocAtOrBefore(size_t offset, SourceLoc anchor,
                                        size_t anchor_offset) const {
    if (anchor.line == 0 || anchor.line > starts_.size() ||
        offset < Start(anchor.line)) {
      return LocOf(offset);  // on an earlier line
    }
    return LocBefore(offset, anchor, anchor_offset);
  }

  // Loc of `offset`, known to be on the same line as `anchor` at
  // `anchor_offset` and before it.
  [[nodiscard]] SourceLoc LocBefore(size_t offset, SourceLoc anchor,
                                    size_t anchor_offset) const {
    uint32_t units = 0;
    if (anchor.line != 0 && anchor.line <= starts_.size() &&
        Ascii(anchor.line)) {
      units = static_cast<uint32_t>(anchor_offset - offset);
    } else {
      for (size_t i = offset; i < anchor_offset;) {
        const Utf8Step step = Utf8StepAt(text_, i);
        units += step.units;
        i += step.bytes;
      }
    }
    return SourceLoc{anchor.line,
                     anchor.column > units ? anchor.column - units : 1};
  }

 private:
  static constexpr uint64_t kNonAscii = uint64_t{1} << 63;

  [[nodiscard]] size_t Start(uint32_t line) const {
    return static_cast<size_t>(starts_[line - 1] & ~kNonAscii);
  }
  [[nodiscard]] bool Ascii(uint32_t line) const {
    return (starts_[line - 1] & kNonAscii) == 0;
  }
  // Where line `line`'s text ends (its terminator, or the end of text).
  [[nodiscard]] size_t ContentEnd(uint32_t line) const {
    if (line >= starts_.size()) return text_.size();
    size_t next = Start(line + 1);
    size_t end = next - 1;  // the terminator's last byte
    if (text_[end] == '\n' && end > Start(line) && text_[end - 1] == '\r')
      --end;
    return end;
  }

  void Step() {
    const Utf8Step step = Utf8StepAt(text_, offset_);
    column_ += step.units;
    offset_ += step.bytes;
  }

  std::string_view text_;
  // Byte offset of each line's first byte; the top bit marks lines that
  // are not all ASCII.
  std::vector<uint64_t> starts_;
  bool utf8_ = true;
  uint32_t line_ = 0;
  uint32_t column_ = 1;
  size_t offset_ = 0;
};

// The locations PositionMap::LocOf gives, for offsets met in increasing
// order, with no line table and without reading the text before the last
// offset moved to: the build that gives back the bytes behind its scan
// uses it (compiler/xml_frontend.cc). It keeps the line and column of
// where it is and counts on from there (LF, CRLF and lone CR end a line;
// columns in UTF-16 units). Exact on valid UTF-8, which is all it is given
// (CheckUtf8 runs first); on other bytes it still reads only inside the
// text.
class LineTracker {
 public:
  // `text` must outlive the tracker.
  explicit LineTracker(std::string_view text) : text_(text) {}

  // Moves to `offset` (clamped to the text), at or after where it is.
  void AdvanceTo(size_t offset) {
    offset = std::min(offset, text_.size());
    if (offset > at_.offset) Walk(at_, offset);
  }
  // The location of where it is.
  [[nodiscard]] SourceLoc loc() const { return at_.loc; }
  // The location of `offset`, at or after where it is (an earlier one
  // gives where it is), found by reading the text in between.
  [[nodiscard]] SourceLoc LocOf(size_t offset) const {
    Position at = at_;
    Walk(at, std::min(offset, text_.size()));
    return at.loc;
  }

 private:
  struct Position {
    size_t offset = 0;
    SourceLoc loc{1, 1};
  };
  // Moves `at` forward to `offset`.
  void Walk(Position& at, size_t offset) const;

  std::string_view text_;
  Position at_;
};

// The location of `offset` in `text`, as PositionMap::LocOf gives it on
// valid UTF-8, by one walk from the start: for the one location of a
// check that reads the whole text (CheckUtf8), without a line table.
[[nodiscard]] SourceLoc LocOfOffset(std::string_view text, size_t offset);

// Finds the start of attribute `name` in the start-tag text `tag`
// ("<goal name='a' id='3'>"); npos when absent.
size_t FindAttribute(std::string_view tag, std::string_view name);

// The element being started: xerces reports the position just past the
// start tag; diagnostics point at its '<' and at attributes.
class TagSite : public ElementSite {
 public:
  TagSite(PositionMap& positions, SourceLoc end) : positions_(positions) {
    loc_ = end;
    end_ = end;
    if (!positions.usable()) return;
    std::string_view text = positions.text();
    end_offset_ = positions.OffsetOf(end);
    if (end_offset_ == 0 || end_offset_ > text.size() ||
        text[end_offset_ - 1] != '>')
      return;
    // '<' cannot occur inside a start tag's attribute values.
    size_t lt = text.rfind('<', end_offset_ - 1);
    if (lt == std::string_view::npos) return;
    tag_ = text.substr(lt, end_offset_ - lt);
    tag_offset_ = lt;
    loc_ = Locate(lt);
  }

  [[nodiscard]] SourceLoc loc() const override { return loc_; }

  [[nodiscard]] SourceLoc AttributeLoc(std::string_view name) const override {
    size_t at = FindAttribute(tag_, name);
    if (at == std::string_view::npos) return loc_;
    return Locate(tag_offset_ + at);
  }

 private:
  [[nodiscard]] SourceLoc Locate(size_t offset) const {
    return positions_.LocAtOrBefore(offset, end_, end_offset_);
  }

  PositionMap& positions_;
  SourceLoc loc_;
  SourceLoc end_;
  size_t end_offset_ = 0;
  size_t tag_offset_ = 0;
  std::string_view tag_;
};

// The ElementSite of a start tag that ScanXml reports at [tag_begin,
// tag_end) of the text, with `lines` moved to tag_begin: the same sites
// as TagSite gives from xerces' position just past its '>'. It reads the
// text only inside the tag.
class ScannedTagSite : public ElementSite {
 public:
  ScannedTagSite(const LineTracker& lines, std::string_view text,
                 size_t tag_begin, size_t tag_end)
      : lines_(lines),
        tag_(text.substr(tag_begin, tag_end - tag_begin)),
        tag_offset_(tag_begin),
        loc_(lines.loc()) {}

  [[nodiscard]] SourceLoc loc() const override { return loc_; }

  [[nodiscard]] SourceLoc AttributeLoc(std::string_view name) const override {
    size_t at = FindAttribute(tag_, name);
    if (at == std::string_view::npos) return loc_;
    return lines_.LocOf(tag_offset_ + at);
  }

 private:
  const LineTracker& lines_;
  std::string_view tag_;
  size_t tag_offset_;
  SourceLoc loc_;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_POSITION_MAP_H_
