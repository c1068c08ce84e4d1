// SPDX-License-Identifier: Apache-2.0
#include "lsp/json_rpc.h"

#include <cctype>
#include <charconv>
#include <istream>
#include <ostream>
#include <string_view>

namespace biimaps::lsp {
namespace {

// One header line without its "\r\n" (a bare "\n" is accepted too).
// False at the end of the stream before any byte.
bool ReadHeaderLine(std::istream& in, std::string& line, bool& any) {
  line.clear();
  char c = 0;
  while (in.get(c)) {
    any = true;
    if (c == '\n') {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return true;
    }
    line.push_back(c);
    if (line.size() > 8192) return true;  // reported as a bad header
  }
  return !line.empty();
}

bool EqualsNoCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i]))) {
      return false;
    }
  }
  return true;
}

// Parses "Content-Length: N"; other headers leave `length` alone.
bool ParseHeader(std::string_view line, size_t& length, bool& has_length) {
  size_t colon = line.find(':');
  if (colon == std::string_view::npos) return false;
  std::string_view name = line.substr(0, colon);
  std::string_view value = line.substr(colon + 1);
  while (!value.empty() && (value.front() == ' ' || value.front() == '\t')) {
    value.remove_prefix(1);
  }
  while (!value.empty() && (value.back() == ' ' || value.back() == '\t')) {
    value.remove_suffix(1);
  }
  if (!EqualsNoCase(name, "Content-Length")) return true;
  auto [end, ec] =
      std::from_chars(value.data(), value.data() + value.size(), length);
  if (ec != std::errc() || end != value.data() + value.size()) return false;
  has_length = true;
  return true;
}

Frame Bad(std::string error) {
  Frame frame;
  frame.status = Frame::Status::kBadFrame;
  frame.error = std::move(error);
  return frame;
}

}  // namespace

Frame ReadFrame(std::istream& in) {
  size_t length = 0;
  bool has_length = false;
  bool any = false;
  bool saw_header = false;
  std::string line;
  while (true) {
    if (!ReadHeaderLine(in, line, any)) {
      if (!any || !saw_header) return Frame{};
      return Bad("the stream ended inside a header");
    }
    if (line.empty()) {
      if (has_length) break;
      // A blank line between messages is harmless; headers without a
      // Content-Length are not.
      if (saw_header) return Bad("a header without Content-Length");
      continue;
    }
    saw_header = true;
    if (!ParseHeader(line, length, has_length)) {
      return Bad("bad header line '" + line.substr(0, 80) + "'");
    }
  }
  if (length > kMaxBodyBytes) return Bad("message body too large");
  Frame frame;
  frame.body.resize(length);
  in.read(frame.body.data(), static_cast<std::streamsize>(length));
  if (static_cast<size_t>(in.gcount()) != length) {
    return Bad("the stream ended inside a message body");
  }
  frame.status = Frame::Status::kOk;
  return frame;
}

void WriteFrame(std::ostream& out, const Json& message) {
  // Invalid UTF-8 in a document's text is replaced, never thrown on.
  std::string body =
      message.dump(-1, ' ', false, Json::error_handler_t::replace);
  out << "Content-Length: " << body.size() << "\r\n\r\n" << body;
  out.flush();
}

}  // namespace biimaps::lsp
