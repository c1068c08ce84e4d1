// SPDX-License-Identifier: Apache-2.0
// The text of the files diagnostics point into, read once each, for the
// source lines the printers show and the SARIF fingerprints hash.
#ifndef BIIMAPS_REPORT_SOURCE_CACHE_H_
#define BIIMAPS_REPORT_SOURCE_CACHE_H_

#include <map>
#include <memory>
#include <string>

#include "compiler/source_loc.h"

namespace biimaps::report {

class SourceCache {
 public:
  // The lines of `path`, read on first use. nullptr when the file cannot be
  // read or is larger than the front end's file limit; callers then print
  // no source line.
  const LineMap* Lines(const std::string& path);

  // Uses `text` as the content of `path` (tests, generated input).
  void Add(const std::string& path, std::string text);

 private:
  struct Entry {
    std::string text;
    std::unique_ptr<LineMap> lines;  // null: unreadable
  };
  // Entries are heap-allocated so a LineMap's view of its text stays valid.
  std::map<std::string, std::unique_ptr<Entry>> entries_;
};

}  // namespace biimaps::report

#endif  // BIIMAPS_REPORT_SOURCE_CACHE_H_
