// SPDX-License-Identifier: Apache-2.0
#include "report/source_cache.h"

#include "compiler/file_io.h"
#include "compiler/xml_frontend.h"

namespace biimaps::report {
namespace {

// One read into a buffer of the file's size (ReadFileBytes): read through
// a stream iterator, a plan of hundreds of megabytes grew its string by
// doubling, so the old and the new buffer were both held at the end, three
// times the file, when the printers asked for a line (docs/performance.md,
// "Memory").
bool ReadSmallFile(const std::string& path, std::string& out) {
  bool too_large = false;
  if (!ReadFileBytes(path, FrontEndLimits{}.max_file_bytes, out, too_large)
           .ok()) {
    return false;
  }
  return !too_large;
}

}  // namespace

const LineMap* SourceCache::Lines(const std::string& path) {
  auto it = entries_.find(path);
  if (it == entries_.end()) {
    auto entry = std::make_unique<Entry>();
    if (ReadSmallFile(path, entry->text)) {
      entry->lines = std::make_unique<LineMap>(entry->text);
    }
    it = entries_.emplace(path, std::move(entry)).first;
  }
  return it->second->lines.get();
}

void SourceCache::Add(const std::string& path, std::string text) {
  auto entry = std::make_unique<Entry>();
  entry->text = std::move(text);
  entry->lines = std::make_unique<LineMap>(entry->text);
  entries_[path] = std::move(entry);
}

}  // namespace biimaps::report
