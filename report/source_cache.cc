// SPDX-License-Identifier: Apache-2.0
#include "report/source_cache.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

struct Skipped {
  size_t at;       // just past the last '\n' counted, or text.size()
  uint32_t lines;  // the '\n's counted: `want`, or fewer at the end
};

// Counts up to `want` (>= 1) '\n's of text from `at`. A report on a plan
// of millions of lines wants a few of them: the lines in between are
// counted thirty-two bytes at a time, not found one by one.
Skipped SkipNewlines(std::string_view text, size_t at, uint32_t want) {
  const char* p = text.data();
  const size_t n = text.size();
  uint32_t seen = 0;
  size_t i = at;
#if defined(__SSE2__)
  // Thirty-two bytes a step; a mask's bits are walked one '\n' at a time
  // (popcount is a library call below SSE4.2, and a plan's lines are tens
  // of bytes, so most steps find one bit or none).
  const __m128i newline = _mm_set1_epi8('\n');
  for (; i + 32 <= n; i += 32) {
    // NOLINTBEGIN(cppcoreguidelines-pro-type-reinterpret-cast)
    const __m128i low =
        _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i));
    const __m128i high =
        _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + i + 16));
    // NOLINTEND(cppcoreguidelines-pro-type-reinterpret-cast)
    uint32_t mask =
        static_cast<uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(low, newline))) |
        (static_cast<uint32_t>(_mm_movemask_epi8(_mm_cmpeq_epi8(high, newline)))
         << 16);
    for (; mask != 0; mask &= mask - 1) {
      if (++seen == want) {
        return {i + static_cast<size_t>(std::countr_zero(mask)) + 1, seen};
      }
    }
  }
#endif
  for (; i < n; ++i) {
    if (p[i] == '\n' && ++seen == want) return {i + 1, seen};
  }
  return {n, seen};
}

// Collects the wanted lines of a text fed in chunks, and counts its lines
// as LineMap does: LF, CRLF and a lone CR each end one, and a "\r\n" may
// be cut between two chunks.
class LineCollector {
 public:
  // `wanted`: sorted and unique.
  explicit LineCollector(const std::vector<uint32_t>& wanted)
      : wanted_(wanted) {}

  void Feed(std::string_view chunk) {
    const bool has_cr =
        std::memchr(chunk.data(), '\r', chunk.size()) != nullptr;
    size_t at = 0;
    while (at < chunk.size()) {
      if (pending_cr_) {
        pending_cr_ = false;
        if (chunk[at] == '\n') {  // the "\n" of a "\r\n" ends no line
          ++at;
          continue;
        }
      }
      const bool wanted = Wanted();
      if (!wanted && !has_cr) {
        const uint32_t next = next_ < wanted_.size() ? wanted_[next_] : 0;
        const Skipped skipped =
            SkipNewlines(chunk, at, next > line_ ? next - line_ : UINT32_MAX);
        line_ += skipped.lines;
        at = skipped.at;
        continue;
      }
      size_t end =
          has_cr ? chunk.find_first_of("\r\n", at) : chunk.find('\n', at);
      if (end == std::string_view::npos) end = chunk.size();
      if (wanted) text_.append(chunk.substr(at, end - at));
      if (end == chunk.size()) break;
      EndLine(wanted);
      pending_cr_ = chunk[end] == '\r';
      at = end + 1;
    }
  }

  struct Collected {
    std::string text;  // each kept line and a '\n'
    std::vector<uint32_t> kept;
    uint32_t line_count = 0;
  };
  // After the last chunk.
  Collected Finish() {
    if (Wanted()) {  // the last line, which no terminator ends
      text_ += '\n';
      kept_.push_back(line_);
    }
    return {std::move(text_), std::move(kept_), line_};
  }

 private:
  bool Wanted() {
    while (next_ < wanted_.size() && wanted_[next_] < line_) ++next_;
    return next_ < wanted_.size() && wanted_[next_] == line_;
  }
  void EndLine(bool wanted) {
    if (wanted) {
      text_ += '\n';
      kept_.push_back(line_);
    }
    ++line_;
  }

  const std::vector<uint32_t>& wanted_;
  std::string text_;
  std::vector<uint32_t> kept_;
  uint32_t line_ = 1;
  size_t next_ = 0;
  bool pending_cr_ = false;
};

}  // namespace

namespace {

// `path` through LineCollector in chunks of 1 MiB; nullopt when it cannot
// be read or is larger than the front end's file limit (as ReadSmallFile).
std::optional<LineCollector::Collected> ReadSparse(
    const std::string& path, const std::vector<uint32_t>& lines) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::nullopt;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  LineCollector collector(lines);
  std::vector<char> chunk(size_t{1} << 20);
  uint64_t total = 0;
  const uint64_t limit = FrontEndLimits{}.max_file_bytes;
  while (in.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) ||
         in.gcount() > 0) {
    const auto got = static_cast<size_t>(in.gcount());
    total += got;
    if (total > limit) return std::nullopt;
    collector.Feed(std::string_view(chunk.data(), got));
  }
  if (in.bad()) return std::nullopt;
  return collector.Finish();
}

}  // namespace

uint32_t SourceLines::Index(uint32_t line) const {
  if (!sparse_) return line;
  auto it = std::lower_bound(kept_.begin(), kept_.end(), line);
  if (it == kept_.end() || *it != line) return 0;
  return static_cast<uint32_t>(it - kept_.begin()) + 1;
}

std::string_view SourceLines::Line(uint32_t line) const {
  return map_->Line(Index(line));
}

size_t SourceLines::ColumnByte(SourceLoc loc) const {
  const uint32_t index = Index(loc.line);
  if (index == 0) return 0;
  return map_->OffsetOf({index, loc.column}) - map_->OffsetOf({index, 1});
}

const SourceLines* SourceCache::Lines(const std::string& path) {
  auto it = entries_.find(path);
  if (it == entries_.end()) {
    std::unique_ptr<SourceLines> entry;
    std::string text;
    if (ReadSmallFile(path, text)) {
      entry = std::make_unique<SourceLines>();
      entry->text_ = std::move(text);
      entry->map_ = std::make_unique<LineMap>(entry->text_);
      entry->line_count_ = entry->map_->line_count();
    }
    it = entries_.emplace(path, std::move(entry)).first;
  }
  return it->second.get();
}

void SourceCache::Want(const std::string& path, std::vector<uint32_t> lines) {
  std::sort(lines.begin(), lines.end());
  lines.erase(std::unique(lines.begin(), lines.end()), lines.end());
  auto it = entries_.find(path);
  if (it != entries_.end() && it->second != nullptr) {
    const SourceLines& had = *it->second;
    if (!had.sparse_ || std::includes(had.kept_.begin(), had.kept_.end(),
                                      lines.begin(), lines.end())) {
      return;
    }
    std::vector<uint32_t> both;
    std::set_union(had.kept_.begin(), had.kept_.end(), lines.begin(),
                   lines.end(), std::back_inserter(both));
    lines = std::move(both);
  }
  std::unique_ptr<SourceLines> entry;
  if (std::optional<LineCollector::Collected> read = ReadSparse(path, lines)) {
    entry = std::make_unique<SourceLines>();
    entry->sparse_ = true;
    entry->text_ = std::move(read->text);
    entry->kept_ = std::move(read->kept);
    entry->line_count_ = read->line_count;
    entry->map_ = std::make_unique<LineMap>(entry->text_);
  }
  entries_[path] = std::move(entry);
}

void SourceCache::Add(const std::string& path, std::string text) {
  auto entry = std::make_unique<SourceLines>();
  entry->text_ = std::move(text);
  entry->map_ = std::make_unique<LineMap>(entry->text_);
  entry->line_count_ = entry->map_->line_count();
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
