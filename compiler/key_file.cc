// SPDX-License-Identifier: Apache-2.0
#include "compiler/key_file.h"

#include <fmt/format.h>

#include "compiler/file_io.h"
#include "compiler/hex.h"

namespace biimaps {

std::string HexEncode(std::span<const uint8_t> bytes) {
  std::string out;
  for (uint8_t b : bytes) out += fmt::format("{:02x}", b);
  return out;
}

bool HexDecode(std::string_view hex, std::span<uint8_t> out) {
  if (hex.size() != 2 * out.size()) return false;
  for (size_t i = 0; i < out.size(); ++i) {
    const int hi = HexDigitValue(hex[2 * i]);
    const int lo = HexDigitValue(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return false;
    out[i] = static_cast<uint8_t>(hi << 4 | lo);
  }
  return true;
}

std::string FormatKeyFile(std::string_view header,
                          std::span<const uint8_t> key) {
  return fmt::format("{}\n{}\n", header, HexEncode(key));
}

std::vector<std::string_view> KeyFileLines(std::string_view text) {
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (line.ends_with('\r')) line.remove_suffix(1);
    lines.push_back(line);
    text = end == std::string_view::npos ? "" : text.substr(end + 1);
  }
  return lines;
}

Status BadKeyFile(std::string message) {
  return {StatusCode::kBadFormat, std::move(message)};
}

StatusOr<std::string> ReadKeyFileText(const std::string& path,
                                      std::string_view kind) {
  std::string text;
  bool too_large = false;
  if (Status read = ReadFileBytes(path, kMaxKeyFileBytes, text, too_large);
      !read.ok()) {
    return read;
  }
  if (too_large) {
    return BadKeyFile(fmt::format("'{}' is not a {} key file: over {} bytes",
                                  path, kind, kMaxKeyFileBytes));
  }
  return text;
}

}  // namespace biimaps
