// SPDX-License-Identifier: Apache-2.0
// The text of the files diagnostics point into, read once each, for the
// source lines the printers show and the SARIF fingerprints hash.
#ifndef BIIMAPS_REPORT_SOURCE_CACHE_H_
#define BIIMAPS_REPORT_SOURCE_CACHE_H_

#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/source_loc.h"

namespace biimaps::report {

// The lines of one file as the printers read them: all of them, or (after
// SourceCache::Want) only the lines asked for. Lines are numbered as
// LineMap numbers them (LF, CRLF and a lone CR end a line).
class SourceLines {
 public:
  // The file's line count, whether or not every line is kept.
  [[nodiscard]] uint32_t line_count() const { return line_count_; }
  // The text of line `line` (1-based) without its terminator; empty when
  // out of range or not kept.
  [[nodiscard]] std::string_view Line(uint32_t line) const;
  // The byte offset inside Line(loc.line) of loc's column (UTF-16 units),
  // clamped as LineMap::OffsetOf clamps: a column past the line's end is
  // its end, one inside a surrogate pair that character's start. 0 for a
  // line not kept.
  [[nodiscard]] size_t ColumnByte(SourceLoc loc) const;

 private:
  friend class SourceCache;
  // Line `line` of the file as a line of text_, 0 when not kept.
  [[nodiscard]] uint32_t Index(uint32_t line) const;

  std::string text_;  // the file, or (sparse) each kept line and a '\n'
  std::unique_ptr<LineMap> map_;  // over text_
  bool sparse_ = false;
  std::vector<uint32_t> kept_;  // sparse: the file's line of each text_ line
  uint32_t line_count_ = 0;
};

class SourceCache {
 public:
  // The lines of `path`, read on first use. nullptr when the file cannot be
  // read or is larger than the front end's file limit; callers then print
  // no source line.
  const SourceLines* Lines(const std::string& path);

  // Reads `path` now, keeping the text of `lines` (1-based) only; every
  // other line reads as empty, and line_count() is the file's. The file is
  // read in chunks and only the kept lines are held (a report on a 300 MB
  // plan keeps the few lines it prints, docs/performance.md, "Memory").
  // Nothing is read when the cached text has these lines already; the file
  // is read again, for the lines kept before and these, when it does not.
  // For callers that know every line they will ask Lines for, as
  // WantLinesOf below.
  void Want(const std::string& path, std::vector<uint32_t> lines);

  // Uses `text` as the content of `path` (tests, generated input).
  void Add(const std::string& path, std::string text);

 private:
  // Heap-allocated so that a LineMap's view of its text stays valid.
  std::map<std::string, std::unique_ptr<SourceLines>> entries_;
};

// SourceCache::Want for every line `diagnostics` and their notes point at,
// file by file: what PrintTextReport and WriteSarifReport read.
void WantLinesOf(std::span<const Diagnostic> diagnostics, SourceCache& sources);

}  // namespace biimaps::report

#endif  // BIIMAPS_REPORT_SOURCE_CACHE_H_
