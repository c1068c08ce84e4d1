// SPDX-License-Identifier: Apache-2.0
#include "report/source_cache.h"

#include <filesystem>
#include <fstream>
#include <iterator>
#include <system_error>

#include "compiler/xml_frontend.h"

namespace biimaps::report {
namespace {

bool ReadSmallFile(const std::string& path, std::string& out) {
  std::error_code ec;
  uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec || size > FrontEndLimits{}.max_file_bytes) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  out.assign(std::istreambuf_iterator<char>(in), {});
  return !in.bad();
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
