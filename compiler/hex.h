// SPDX-License-Identifier: Apache-2.0
// One hexadecimal digit's value, for the decoders that read hex text: the
// key files (compiler/key_file.h) and file URIs' %XX escapes (lsp/uri.h).
#ifndef BIIMAPS_COMPILER_HEX_H_
#define BIIMAPS_COMPILER_HEX_H_

namespace biimaps {

// 0-15 for '0'-'9', 'a'-'f' and 'A'-'F'; -1 for any other character.
constexpr int HexDigitValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_HEX_H_
