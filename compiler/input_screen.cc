// SPDX-License-Identifier: Apache-2.0
#include "compiler/input_screen.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>

namespace biimaps {
namespace {

// Where a document's characters sit, from its first four bytes (XML 1.0
// Appendix F): code units of `step` bytes (1, 2 or 4), the first one's
// low byte at `start`. UTF-32 and UTF-16 are found with or without a byte
// order mark; everything else is read a byte at a time.
struct UnitLayout {
  size_t start = 0;
  size_t step = 1;
};

UnitLayout DetectLayout(std::string_view xml) {
  auto b = [&](size_t i) {
    return i < xml.size() ? static_cast<unsigned char>(xml[i]) : 0x100U;
  };
  if (xml.size() >= 4) {
    if (b(0) == 0 && b(1) == 0 && b(2) == 0xFE && b(3) == 0xFF) return {7, 4};
    if (b(0) == 0xFF && b(1) == 0xFE && b(2) == 0 && b(3) == 0) return {4, 4};
    if (b(0) == 0 && b(1) == 0 && b(2) == 0 && b(3) != 0) return {3, 4};
    if (b(0) != 0 && b(1) == 0 && b(2) == 0 && b(3) == 0) return {0, 4};
    if (b(0) == 0 && b(1) == 0 && b(2) != 0 && b(3) == 0) return {2, 4};
    if (b(0) == 0 && b(1) != 0 && b(2) == 0 && b(3) == 0) return {1, 4};
  }
  if (b(0) == 0xFE && b(1) == 0xFF) return {3, 2};
  if (b(0) == 0xFF && b(1) == 0xFE) return {2, 2};
  if (xml.size() >= 2 && b(0) == 0) return {1, 2};
  if (xml.size() >= 2 && b(1) == 0) return {0, 2};
  return {};
}

// The document's characters as bytes, for the prolog scan: a code unit
// whose other bytes are not all zero (not ASCII) becomes 0x80.
std::string NarrowUnits(std::string_view xml, UnitLayout layout) {
  std::string out;
  out.reserve(xml.size() / layout.step + 1);
  const size_t low = layout.start % layout.step;
  for (size_t i = layout.start; i < xml.size(); i += layout.step) {
    const size_t unit = i - low;
    bool ascii = unit + layout.step <= xml.size();
    for (size_t k = 0; ascii && k < layout.step; ++k) {
      if (unit + k != i && xml[unit + k] != '\0') ascii = false;
    }
    out.push_back(ascii ? xml[i] : '\x80');
  }
  return out;
}

// Where a document that is UTF-8 by its declaration (or for want of one)
// first breaks UTF-8, with the bytes; xerces reports these at the end of
// the buffer it was decoding, often lines away. Overlong forms,
// surrogates, code points beyond U+10FFFF, stray continuation bytes and
// sequences cut short are all invalid (RFC 3629).
struct BadUtf8 {
  size_t offset = 0;
  std::string bytes;  // "0xC3 0x28"
};

bool DeclaresUtf8(std::string_view xml) {
  if (xml.substr(0, 3) == "\xEF\xBB\xBF") xml.remove_prefix(3);
  if (xml.substr(0, 5) != "<?xml") return true;
  std::string_view decl = xml.substr(0, xml.find("?>"));
  size_t at = decl.find("encoding");
  if (at == std::string_view::npos) return true;
  size_t quote = decl.find_first_of("\"'", at);
  if (quote == std::string_view::npos) return true;
  size_t end = decl.find(decl[quote], quote + 1);
  std::string name(decl.substr(quote + 1, end == std::string_view::npos
                                              ? std::string_view::npos
                                              : end - quote - 1));
  for (char& c : name)
    c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name == "UTF-8" || name == "UTF8";
}

std::optional<BadUtf8> FindBadUtf8(std::string_view xml) {
  const auto* p = reinterpret_cast<const unsigned char*>(xml.data());
  const size_t size = xml.size();
  for (size_t i = 0; i < size;) {
    const unsigned char b = p[i];
    if (b < 0x80) {
      ++i;
      continue;
    }
    size_t n = 0;
    unsigned char lo = 0x80;
    unsigned char hi = 0xBF;
    if (b >= 0xC2 && b <= 0xDF) {
      n = 2;
    } else if (b >= 0xE0 && b <= 0xEF) {
      n = 3;
      if (b == 0xE0) lo = 0xA0;  // overlong
      if (b == 0xED) hi = 0x9F;  // surrogates
    } else if (b >= 0xF0 && b <= 0xF4) {
      n = 4;
      if (b == 0xF0) lo = 0x90;  // overlong
      if (b == 0xF4) hi = 0x8F;  // beyond U+10FFFF
    }
    size_t good = n == 0 ? 0 : 1;
    while (good > 0 && good < n && i + good < size) {
      const unsigned char c = p[i + good];
      if (c < (good == 1 ? lo : 0x80) || c > (good == 1 ? hi : 0xBF)) break;
      ++good;
    }
    if (n != 0 && good == n) {
      i += n;
      continue;
    }
    BadUtf8 bad;
    bad.offset = i;
    for (size_t k = i; k < std::min(size, i + std::max<size_t>(good + 1, 1));
         ++k) {
      if (!bad.bytes.empty()) bad.bytes += ' ';
      bad.bytes += fmt::format("0x{:02X}", p[k]);
    }
    return bad;
  }
  return std::nullopt;
}

}  // namespace

void AppendUtf16AsUtf8(const char16_t* s, size_t n, std::string& out) {
  // Names and values are nearly always ASCII: copy that prefix at once.
  size_t ascii = 0;
  while (ascii < n && s[ascii] < 0x80) ++ascii;
  const size_t old_size = out.size();
  out.resize(old_size + ascii);
  for (size_t i = 0; i < ascii; ++i)
    out[old_size + i] = static_cast<char>(s[i]);
  for (size_t i = ascii; i < n; ++i) {
    uint32_t c = s[i];
    if (c >= 0xD800 && c < 0xDC00 && i + 1 < n && s[i + 1] >= 0xDC00 &&
        s[i + 1] < 0xE000) {
      c = 0x10000 + ((c - 0xD800) << 10) + (s[i + 1] - 0xDC00);
      ++i;
    }
    AppendCodePointUtf8(c, out);
  }
}

bool HasUtf16Bom(std::string_view xml) {
  return xml.size() >= 2 && ((xml[0] == '\xFE' && xml[1] == '\xFF') ||
                             (xml[0] == '\xFF' && xml[1] == '\xFE'));
}

std::optional<std::string> Utf16ToUtf8(std::string_view xml) {
  if (!HasUtf16Bom(xml) || xml.size() % 2 != 0) return std::nullopt;
  const bool big = xml[0] == '\xFE';
  std::u16string units((xml.size() - 2) / 2, u'\0');
  for (size_t i = 0; i < units.size(); ++i) {
    auto hi = static_cast<unsigned char>(xml[2 + 2 * i + (big ? 0 : 1)]);
    auto lo = static_cast<unsigned char>(xml[2 + 2 * i + (big ? 1 : 0)]);
    units[i] = static_cast<char16_t>(hi << 8 | lo);
  }
  for (size_t i = 0; i < units.size(); ++i) {
    bool high = units[i] >= 0xD800 && units[i] < 0xDC00;
    bool low = units[i] >= 0xDC00 && units[i] < 0xE000;
    if (low || (high && (i + 1 >= units.size() || units[i + 1] < 0xDC00 ||
                         units[i + 1] >= 0xE000))) {
      return std::nullopt;
    }
    if (high) ++i;
  }
  std::string out;
  out.reserve(units.size() * 3 / 2);
  AppendUtf16AsUtf8(units.data(), units.size(), out);
  return out;
}

std::optional<SourceLoc> FindDoctype(std::string_view xml) {
  const UnitLayout layout = DetectLayout(xml);
  std::string narrow;
  if (layout.step > 1) narrow = NarrowUnits(xml, layout);
  std::string_view p = layout.step > 1 ? std::string_view(narrow) : xml;
  const size_t at = SkipXmlProlog(p);
  if (at == std::string_view::npos || p.substr(at, 9) != "<!DOCTYPE") {
    return std::nullopt;
  }
  return LineMap(p).LocOf(at);
}

size_t SkipXmlProlog(std::string_view xml) {
  size_t at = xml.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
  while (true) {
    at = xml.find_first_not_of(" \t\r\n", at);
    if (at == std::string_view::npos) return at;
    std::string_view rest = xml.substr(at);
    size_t end = std::string_view::npos;
    if (rest.substr(0, 4) == "<!--") {
      end = rest.find("-->", 4);
      if (end != std::string_view::npos) end += 3;
    } else if (rest.substr(0, 2) == "<?") {
      end = rest.find("?>", 2);
      if (end != std::string_view::npos) end += 2;
    } else {
      return at;
    }
    if (end == std::string_view::npos) return end;
    at += end;
  }
}

HeadScreen ScreenHead(std::string_view head, bool whole) {
  const HeadScreen short_of = whole ? HeadScreen::kRefuses : HeadScreen::kMore;
  if (HasUtf16Bom(head)) return HeadScreen::kRefuses;
  // The layout is read from four bytes.
  if (head.size() < 4 && !whole) return HeadScreen::kMore;
  if (DetectLayout(head).step != 1) return HeadScreen::kRefuses;
  const size_t at = SkipXmlProlog(head);
  // SkipXmlProlog tells "<!--" and "<?" from what follows the prolog by
  // up to four bytes; with fewer after `at` it may have stopped at the
  // start of a comment cut short.
  if (at == std::string_view::npos || head.size() - at < 4) return short_of;
  if (head[at] != '<' || head[at + 1] == '!') return HeadScreen::kRefuses;
  // The prolog, declaration included, ended within `head`.
  return DeclaresUtf8(head) ? HeadScreen::kReads : HeadScreen::kRefuses;
}

bool PrecheckDocument(std::string_view xml, const std::string& file,
                      uint64_t max_file_bytes, std::string_view what,
                      DiagnosticSink& sink) {
  if (xml.size() > max_file_bytes) {
    sink.Report(MakeDiagnostic<Code::kLimitExceeded>(
        file, SourceLoc{}, fmt::format("file size {} bytes", xml.size()),
        fmt::format("{} bytes", max_file_bytes)));
    return false;
  }
  if (xml.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    sink.Report(MakeDiagnostic<Code::kXmlNotWellFormed>(
        file, SourceLoc{1, 1}, fmt::format("the document is empty: {}", what)));
    return false;
  }
  if (auto doctype = FindDoctype(xml)) {
    sink.Report(MakeDiagnostic<Code::kForbiddenConstruct>(
        file, *doctype, "a DOCTYPE declaration"));
    return false;
  }
  return true;
}

bool CheckUtf8(std::string_view xml, bool transcoded, const std::string& file,
               DiagnosticSink& sink) {
  if (transcoded || !DeclaresUtf8(xml)) return true;
  std::optional<BadUtf8> bad = FindBadUtf8(xml);
  if (!bad) return true;
  sink.Report(MakeDiagnostic<Code::kXmlNotWellFormed>(
      // Every byte before it is valid UTF-8, which LocOfOffset reads
      // exactly.
      file, LocOfOffset(xml, bad->offset),
      fmt::format("invalid UTF-8: {} does not encode a character",
                  bad->bytes)));
  return false;
}

}  // namespace biimaps
