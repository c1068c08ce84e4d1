// SPDX-License-Identifier: Apache-2.0
// The text of the files diagnostics point into, read once each, for the
// source lines the printers show and the SARIF fingerprints hash.
#ifndef BIIMAPS_REPORT_SOURCE_CACHE_H_
#define BIIMAPS_REPORT_SOURCE_CACHE_H_

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "compiler/diagnostic.h"
#include "compiler/source_loc.h"

namespace biimaps::report {

class SourceCache {
 public:
  // The lines of `path`, read on first use. nullptr when the file cannot be
  // read or is larger than the front end's file limit; callers then print
  // no source line.
  const LineMap* Lines(const std::string& path);

  // Reads `path` now, keeping the text of `lines` (1-based) only: every
  // other line reads as empty or as one space, and line_count() is the
  // file's. The file is read in chunks, so its size is never held (a
  // report on a 300 MB plan keeps the few lines it prints,
  // docs/performance.md, "Memory"). Nothing is read when the cached text
  // has these lines already; the file is read again, for the lines kept
  // before and these, when it does not. For callers that know every line
  // they will ask Lines for, as WantLinesOf below.
  void Want(const std::string& path, std::vector<uint32_t> lines);

  // Uses `text` as the content of `path` (tests, generated input).
  void Add(const std::string& path, std::string text);

 private:
  struct Entry {
    std::string text;
    std::unique_ptr<LineMap> lines;  // null: unreadable
    bool sparse = false;             // Want: only `kept` has its text
    std::vector<uint32_t> kept;      // sorted, unique
  };
  // Entries are heap-allocated so a LineMap's view of its text stays valid.
  std::map<std::string, std::unique_ptr<Entry>> entries_;
};

// SourceCache::Want for every line `diagnostics` and their notes point at,
// file by file: what PrintTextReport and WriteSarifReport read.
void WantLinesOf(std::span<const Diagnostic> diagnostics, SourceCache& sources);

}  // namespace biimaps::report

#endif  // BIIMAPS_REPORT_SOURCE_CACHE_H_
