// SPDX-License-Identifier: Apache-2.0
#include "report/diagnostic_printer.h"

#include <fmt/format.h>

#include <ostream>
#include <vector>

#include "report/terminal.h"

namespace biimaps::report {
namespace {

constexpr size_t kMaxLineBytes = 160;
constexpr size_t kContextBefore = 60;  // bytes kept before the caret

constexpr std::string_view kBold = "\x1b[1m";
constexpr std::string_view kRed = "\x1b[1;31m";
constexpr std::string_view kMagenta = "\x1b[1;35m";
constexpr std::string_view kCyan = "\x1b[1;36m";
constexpr std::string_view kGreen = "\x1b[1;32m";
constexpr std::string_view kReset = "\x1b[0m";

struct CodePoint {
  uint32_t value;  // kInvalid for a malformed sequence
  size_t bytes;
};
constexpr uint32_t kInvalid = 0xFFFFFFFF;

bool IsContinuation(unsigned char b) { return (b & 0xC0) == 0x80; }

CodePoint DecodeAt(std::string_view s, size_t i) {
  auto b = static_cast<unsigned char>(s[i]);
  if (b < 0x80) return {b, 1};
  size_t n = b >= 0xF0 ? 4 : b >= 0xE0 ? 3 : b >= 0xC0 ? 2 : 0;
  if (n == 0 || b >= 0xF8 || i + n > s.size()) return {kInvalid, 1};
  uint32_t value = b & (0x7F >> n);
  for (size_t k = 1; k < n; ++k) {
    auto c = static_cast<unsigned char>(s[i + k]);
    if (!IsContinuation(c)) return {kInvalid, 1};
    value = (value << 6) | (c & 0x3F);
  }
  return {value, n};
}

bool IsControl(uint32_t cp) {
  return (cp < 0x20 && cp != '\t') || (cp >= 0x7F && cp <= 0x9F);
}

bool InRanges(uint32_t cp,
              std::initializer_list<std::pair<uint32_t, uint32_t>> ranges) {
  for (auto [lo, hi] : ranges) {
    if (cp >= lo && cp <= hi) return true;
  }
  return false;
}

// Columns a terminal gives the code point: enough of Unicode's
// East Asian Width and combining classes for carets to land right on the
// text plans contain (names in any script, the odd emoji).
int DisplayWidth(uint32_t cp) {
  if (InRanges(cp, {{0x0300, 0x036F}, {0x200B, 0x200F}, {0xFE00, 0xFE0F}})) {
    return 0;
  }
  if (InRanges(cp, {{0x1100, 0x115F},
                    {0x2E80, 0x303E},
                    {0x3041, 0x33FF},
                    {0x3400, 0x4DBF},
                    {0x4E00, 0x9FFF},
                    {0xA000, 0xA4CF},
                    {0xAC00, 0xD7A3},
                    {0xF900, 0xFAFF},
                    {0xFE30, 0xFE4F},
                    {0xFF00, 0xFF60},
                    {0xFFE0, 0xFFE6},
                    {0x1F300, 0x1F64F},
                    {0x1F900, 0x1F9FF},
                    {0x20000, 0x3FFFD}})) {
    return 2;
  }
  return 1;
}

// Appends s[begin, end) to `line`, sanitised, and, when `caret` is not
// null, the matching padding to it.
void AppendText(std::string_view s, size_t begin, size_t end, std::string& line,
                std::string* caret) {
  for (size_t i = begin; i < end;) {
    CodePoint cp = DecodeAt(s, i);
    if (cp.value == kInvalid || IsControl(cp.value)) {
      line += '?';
      if (caret != nullptr) *caret += ' ';
    } else {
      line.append(s.substr(i, cp.bytes));
      if (caret != nullptr) {
        if (cp.value == '\t') {
          *caret += '\t';
        } else {
          caret->append(static_cast<size_t>(DisplayWidth(cp.value)), ' ');
        }
      }
    }
    i += cp.bytes;
  }
}

void Paint(std::ostream& out, bool color, std::string_view style,
           std::string_view text) {
  if (text.empty()) return;
  if (color) {
    out << style << text << kReset;
  } else {
    out << text;
  }
}

std::string_view SeverityStyle(Severity severity) {
  switch (severity) {
    case Severity::kError:
      return kRed;
    case Severity::kWarning:
      return kMagenta;
    case Severity::kNote:
      return kCyan;
  }
  return kBold;
}

// "file:line:col: " (or less, when parts are missing).
std::string LocationPrefix(const std::string& file, SourceLoc loc) {
  std::string prefix = file;
  if (loc.valid()) {
    prefix += fmt::format(":{}", loc.line);
    if (loc.column > 0) prefix += fmt::format(":{}", loc.column);
  }
  if (!prefix.empty()) prefix += ": ";
  return prefix;
}

void PrintHeader(const std::string& file, SourceLoc loc, Severity severity,
                 std::string_view message, bool color, std::ostream& out) {
  std::string prefix = LocationPrefix(EscapeControls(file), loc);
  Paint(out, color, kBold, prefix);
  Paint(out, color, SeverityStyle(severity),
        fmt::format("{}:", SeverityName(severity)));
  out << ' ';
  // Like clang, the message of an error or warning is bold, a note's not.
  Paint(out, color && severity != Severity::kNote, kBold,
        EscapeControls(message));
  out << '\n';
}

void PrintSource(const std::string& file, SourceLoc loc, SourceCache& sources,
                 bool color, std::ostream& out) {
  if (!loc.valid()) return;
  const SourceLines* lines = sources.Lines(file);
  if (lines == nullptr || loc.line > lines->line_count()) return;
  std::string_view text = lines->Line(loc.line);
  if (loc.column == 0) {
    out << MakeSnippet(text, 0).line << '\n';
    return;
  }
  SourceSnippet snippet = MakeSnippet(text, lines->ColumnByte(loc));
  out << snippet.line << '\n';
  Paint(out, color, kGreen, snippet.caret);
  out << '\n';
}

}  // namespace

SourceSnippet MakeSnippet(std::string_view line, size_t caret_byte) {
  caret_byte = std::min(caret_byte, line.size());
  size_t begin = 0;
  size_t end = line.size();
  if (line.size() > kMaxLineBytes) {
    begin = caret_byte > kContextBefore ? caret_byte - kContextBefore : 0;
    while (begin > 0 &&
           IsContinuation(static_cast<unsigned char>(line[begin]))) {
      --begin;
    }
    end = std::min(line.size(), begin + kMaxLineBytes);
    while (end < line.size() && end > caret_byte &&
           IsContinuation(static_cast<unsigned char>(line[end]))) {
      --end;
    }
  }
  SourceSnippet snippet;
  if (begin > 0) {
    snippet.line = "...";
    snippet.caret = "   ";
  }
  AppendText(line, begin, caret_byte, snippet.line, &snippet.caret);
  AppendText(line, caret_byte, end, snippet.line, nullptr);
  if (end < line.size()) snippet.line += "...";
  snippet.caret += '^';
  return snippet;
}

void PrintDiagnostic(const Diagnostic& d, SourceCache& sources, bool color,
                     std::ostream& out) {
  PrintHeader(d.file, d.loc, d.severity,
              fmt::format("{} [{}]", d.message, CodeName(d.code)), color, out);
  PrintSource(d.file, d.loc, sources, color, out);
  for (const Note& note : d.notes) {
    const std::string& file = note.file.empty() ? d.file : note.file;
    PrintHeader(file, note.loc, Severity::kNote, note.message, color, out);
    PrintSource(file, note.loc, sources, color, out);
  }
  if (!d.help.empty()) out << "  help: " << EscapeControls(d.help) << '\n';
}

std::string SummaryLine(const Tally& tally) {
  std::vector<std::string> parts;
  auto add = [&parts](size_t n, std::string_view noun) {
    if (n > 0)
      parts.push_back(fmt::format("{} {}{}", n, noun, n == 1 ? "" : "s"));
  };
  add(tally.errors, "error");
  add(tally.warnings, "warning");
  add(tally.notes, "note");
  if (parts.empty() && tally.suppressed == 0) return "";
  std::string line = parts.empty() ? "no diagnostics"
                                   : fmt::format("{}", fmt::join(parts, ", "));
  line += " generated";
  if (tally.suppressed > 0)
    line += fmt::format(" ({} suppressed)", tally.suppressed);
  line += '.';
  return line;
}

void PrintTextReport(const LintReport& report, SourceCache& sources, bool color,
                     std::ostream& out) {
  WantLinesOf(report.diagnostics, sources);
  for (const Diagnostic& d : report.diagnostics) {
    PrintDiagnostic(d, sources, color, out);
  }
  std::string summary = SummaryLine(CountDiagnostics(report));
  if (!summary.empty()) out << summary << '\n';
}

}  // namespace biimaps::report
