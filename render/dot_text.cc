// SPDX-License-Identifier: Apache-2.0
#include "render/dot_text.h"

#include <cstdint>

namespace biimaps::render {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

// Length of the valid UTF-8 sequence at text[i], or 0 if it is invalid
// (truncated, overlong, a surrogate or beyond U+10FFFF).
size_t SequenceLength(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<uint8_t>(text[i + k]); };
  const uint8_t lead = byte(0);
  if (lead < 0x80) return 1;
  size_t length = 0;
  uint32_t cp = 0;
  if ((lead & 0xE0) == 0xC0) {
    length = 2;
    cp = lead & 0x1Fu;
  } else if ((lead & 0xF0) == 0xE0) {
    length = 3;
    cp = lead & 0x0Fu;
  } else if ((lead & 0xF8) == 0xF0) {
    length = 4;
    cp = lead & 0x07u;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (size_t k = 1; k < length; ++k) {
    if ((byte(k) & 0xC0) != 0x80) return 0;
    cp = (cp << 6) | (byte(k) & 0x3Fu);
  }
  constexpr uint32_t kMinimum[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < kMinimum[length] || cp > 0x10FFFF) return 0;
  if (cp >= 0xD800 && cp <= 0xDFFF) return 0;
  return length;
}

bool IsControl(char c) {
  const auto u = static_cast<uint8_t>(c);
  return (u < 0x20 && c != '\n') || u == 0x7F;
}

}  // namespace

std::string CleanText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    if (text[i] == '\t') {
      out += ' ';
      ++i;
      continue;
    }
    if (text[i] == '\r') {
      out += '\n';
      i += (i + 1 < text.size() && text[i + 1] == '\n') ? 2 : 1;
      continue;
    }
    const size_t length = SequenceLength(text, i);
    if (length == 0 || (length == 1 && IsControl(text[i]))) {
      out += kReplacement;
      ++i;
      continue;
    }
    out.append(text.substr(i, length));
    i += length;
  }
  return out;
}

std::string HtmlText(std::string_view text) {
  const std::string clean = CleanText(text);
  std::string out;
  out.reserve(clean.size());
  for (char c : clean) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      case '\n':
        out += "<BR/>";
        break;
      case '\\':
        out += "\\\\";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string TooltipString(std::string_view text) {
  const std::string clean = CleanText(text);
  std::string out = "\"";
  for (char c : clean) {
    switch (c) {
      case '\\':
        out += R"(\\\\)";
        break;
      case '"':
        out += "\\\"";
        break;
      case '\n':
        out += "\\n";
        break;
      case '&':
        out += "&amp;";
        break;
      default:
        out += c;
    }
  }
  out += '"';
  return out;
}

namespace {

bool IsContinuation(char c) { return (static_cast<uint8_t>(c) & 0xC0) == 0x80; }

size_t CodePoints(std::string_view text) {
  size_t n = 0;
  for (char c : text) n += IsContinuation(c) ? 0 : 1;
  return n;
}

// Byte offset just past the first `count` code points of text.
size_t PrefixBytes(std::string_view text, size_t count) {
  size_t i = 0;
  for (size_t seen = 0; i < text.size(); ++i) {
    if (!IsContinuation(text[i]) && seen++ == count) break;
  }
  return i;
}

// Wraps one line (no '\n') into `lines`.
void WrapLine(std::string_view line, size_t width,
              std::vector<std::string>& lines) {
  std::string current;
  size_t current_width = 0;
  while (!line.empty()) {
    const size_t space = line.find(' ');
    std::string_view word = line.substr(0, space);
    line = space == std::string_view::npos ? std::string_view()
                                           : line.substr(space + 1);
    size_t word_width = CodePoints(word);
    if (current_width > 0 && current_width + 1 + word_width > width) {
      lines.push_back(std::move(current));
      current.clear();
      current_width = 0;
    }
    while (word_width > width) {  // a word longer than a line: cut it
      const size_t cut = PrefixBytes(word, width - current_width);
      current.append(word.substr(0, cut));
      lines.push_back(std::move(current));
      current.clear();
      current_width = 0;
      word.remove_prefix(cut);
      word_width = CodePoints(word);
    }
    if (current_width > 0) {
      current += ' ';
      ++current_width;
    }
    current.append(word);
    current_width += word_width;
  }
  lines.push_back(std::move(current));
}

}  // namespace

std::vector<std::string> WrapText(std::string_view text, size_t width) {
  if (width == 0) width = 1;
  std::vector<std::string> lines;
  size_t start = 0;
  while (true) {
    const size_t end = text.find('\n', start);
    WrapLine(text.substr(start, end - start), width, lines);
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  return lines;
}

std::string Truncate(std::string_view text, size_t max) {
  if (CodePoints(text) <= max) return std::string(text);
  std::string out(text.substr(0, PrefixBytes(text, max == 0 ? 0 : max - 1)));
  out += "\xE2\x80\xA6";  // …
  return out;
}

}  // namespace biimaps::render
