// SPDX-License-Identifier: Apache-2.0
// JSON-RPC 2.0 messages with the Language Server Protocol's base framing:
// "Content-Length: N\r\n" (other headers ignored), a blank line, then N
// bytes of UTF-8 JSON (docs/editors.md, "Protocol").
#ifndef BIIMAPS_LSP_JSON_RPC_H_
#define BIIMAPS_LSP_JSON_RPC_H_

#include <cstddef>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

namespace biimaps::lsp {

using Json = nlohmann::json;

// JSON-RPC and LSP error codes.
inline constexpr int kParseError = -32700;
inline constexpr int kInvalidRequest = -32600;
inline constexpr int kMethodNotFound = -32601;
inline constexpr int kInvalidParams = -32602;
inline constexpr int kInternalError = -32603;
inline constexpr int kServerNotInitialized = -32002;
inline constexpr int kRequestFailed = -32803;
inline constexpr int kRequestCancelled = -32800;

// Bodies larger than this are refused (the stream is then unusable, since
// skipping the body would mean reading it): a plan is at most 512 MiB
// (docs/limits.md) and JSON escaping can double it.
inline constexpr size_t kMaxBodyBytes = size_t{1} << 30;

struct Frame {
  enum class Status {
    kOk,        // body holds one message's bytes
    kEof,       // the stream ended cleanly between messages
    kBadFrame,  // a header without a usable Content-Length, or a cut body;
                // the stream cannot be resynchronised
  };
  Status status = Status::kEof;
  std::string body;
  std::string error;  // kBadFrame: what was wrong
};

// Reads one framed message. Never throws; blocks until a whole frame, the
// end of the stream, or a framing error.
[[nodiscard]] Frame ReadFrame(std::istream& in);

// Writes `message` framed, and flushes.
void WriteFrame(std::ostream& out, const Json& message);

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_JSON_RPC_H_
