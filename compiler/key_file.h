// SPDX-License-Identifier: Apache-2.0
// The key files' text format and its hex codec, shared by the signing keys
// (compiler/plan_signature.h) and the fleet key (compiler/frame_auth.h):
// a header line naming what the file holds ("biimaps-fleet-key 1"), then
// the key as lower-case hex digits, each line ending with "\n"
// (docs/binary-format.md, "Signed plans" and "Keyed frames"). Each kind
// checks its own lines, in its own order, with these pieces.
#ifndef BIIMAPS_COMPILER_KEY_FILE_H_
#define BIIMAPS_COMPILER_KEY_FILE_H_

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "compiler/status.h"

namespace biimaps {

// The largest key file any reader accepts.
inline constexpr uint64_t kMaxKeyFileBytes = 4096;

// Two lower-case hex digits per byte.
std::string HexEncode(std::span<const uint8_t> bytes);

// Fills `out` from exactly 2 * out.size() hex digits (either case). False,
// with `out` unspecified, on any other text.
bool HexDecode(std::string_view hex, std::span<uint8_t> out);

// `header`, "\n", the key in hex, "\n".
std::string FormatKeyFile(std::string_view header,
                          std::span<const uint8_t> key);

// The lines of `text`, each without its line break ("\n" or "\r\n"); the
// last line break may be missing, so "a\nb" and "a\nb\n" are both two
// lines and "" is none.
std::vector<std::string_view> KeyFileLines(std::string_view text);

// A kBadFormat status: what every key-file parser returns.
Status BadKeyFile(std::string message);

// The text of the key file at `path`, `kind` ("secret", "public", "fleet")
// naming it in messages: kIoError when it cannot be read, kBadFormat
// ("'k.pub' is not a public key file: over 4096 bytes") when it is over
// kMaxKeyFileBytes.
StatusOr<std::string> ReadKeyFileText(const std::string& path,
                                      std::string_view kind);

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_KEY_FILE_H_
