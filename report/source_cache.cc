// SPDX-License-Identifier: Apache-2.0
#include "report/source_cache.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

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

// Copies a file into a text with the same lines as LineMap finds them,
// where only the wanted lines keep their content. Line terminators are
// copied as they are; an unwanted line that is not empty becomes one
// space, so that a "\r" and a "\n" that ended two lines never meet as one
// "\r\n". Fed in chunks: a "\r\n" may be cut between two.
class SparseCopy {
 public:
  explicit SparseCopy(std::vector<uint32_t> wanted)
      : wanted_(std::move(wanted)) {
    std::sort(wanted_.begin(), wanted_.end());
    wanted_.erase(std::unique(wanted_.begin(), wanted_.end()), wanted_.end());
    Begin();
  }

  void Feed(std::string_view chunk) {
    const bool has_cr = chunk.find('\r') != std::string_view::npos;
    size_t at = 0;
    while (at < chunk.size()) {
      size_t end =
          has_cr ? chunk.find_first_of("\r\n", at) : chunk.find('\n', at);
      if (end == std::string_view::npos) end = chunk.size();
      Content(chunk.substr(at, end - at));
      if (end == chunk.size()) break;
      Terminator(chunk[end]);
      at = end + 1;
    }
  }

  std::string Take() { return std::move(out_); }

 private:
  void Begin() {
    while (next_ < wanted_.size() && wanted_[next_] < line_) ++next_;
    keep_ = next_ < wanted_.size() && wanted_[next_] == line_;
    marked_ = false;
  }
  void Content(std::string_view text) {
    if (text.empty()) return;
    pending_cr_ = false;
    if (keep_) {
      out_.append(text);
    } else if (!marked_) {
      out_ += ' ';
      marked_ = true;
    }
  }
  void Terminator(char c) {
    out_ += c;
    // The "\n" of a "\r\n" ends no second line.
    if (c == '\n' && pending_cr_) {
      pending_cr_ = false;
      return;
    }
    pending_cr_ = c == '\r';
    ++line_;
    Begin();
  }

  std::vector<uint32_t> wanted_;
  std::string out_;
  uint32_t line_ = 1;
  size_t next_ = 0;
  bool keep_ = false;
  bool marked_ = false;
  bool pending_cr_ = false;
};

// `path` through SparseCopy, in chunks; false when it cannot be read or is
// larger than the front end's file limit (as ReadSmallFile).
bool ReadSparse(const std::string& path, std::vector<uint32_t> lines,
                std::string& out) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  SparseCopy copy(std::move(lines));
  std::vector<char> chunk(size_t{1} << 20);
  uint64_t total = 0;
  const uint64_t limit = FrontEndLimits{}.max_file_bytes;
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) ||
         in.gcount() > 0) {
    const auto got = static_cast<size_t>(in.gcount());
    total += got;
    if (total > limit) return false;
    copy.Feed(std::string_view(chunk.data(), got));
  }
  if (in.bad()) return false;
  out = copy.Take();
  return true;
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

void SourceCache::Want(const std::string& path, std::vector<uint32_t> lines) {
  std::sort(lines.begin(), lines.end());
  lines.erase(std::unique(lines.begin(), lines.end()), lines.end());
  auto it = entries_.find(path);
  if (it != entries_.end()) {
    const Entry& had = *it->second;
    if (!had.sparse || std::includes(had.kept.begin(), had.kept.end(),
                                     lines.begin(), lines.end())) {
      return;
    }
    std::vector<uint32_t> both;
    std::set_union(had.kept.begin(), had.kept.end(), lines.begin(), lines.end(),
                   std::back_inserter(both));
    lines = std::move(both);
  }
  auto entry = std::make_unique<Entry>();
  entry->sparse = true;
  entry->kept = lines;
  if (ReadSparse(path, std::move(lines), entry->text)) {
    entry->lines = std::make_unique<LineMap>(entry->text);
  }
  entries_[path] = std::move(entry);
}

void SourceCache::Add(const std::string& path, std::string text) {
  auto entry = std::make_unique<Entry>();
  entry->text = std::move(text);
  entry->lines = std::make_unique<LineMap>(entry->text);
  entries_[path] = std::move(entry);
}

void WantLinesOf(std::span<const Diagnostic> diagnostics,
                 SourceCache& sources) {
  std::map<std::string, std::vector<uint32_t>> wanted;
  for (const Diagnostic& d : diagnostics) {
    if (d.loc.valid()) wanted[d.file].push_back(d.loc.line);
    for (const Note& note : d.notes) {
      const std::string& file = note.file.empty() ? d.file : note.file;
      if (note.loc.valid()) wanted[file].push_back(note.loc.line);
    }
  }
  for (auto& [file, lines] : wanted) sources.Want(file, std::move(lines));
}

}  // namespace biimaps::report
