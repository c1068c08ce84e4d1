// SPDX-License-Identifier: Apache-2.0
// file: URIs and paths, for the names diagnostics carry.
#ifndef BIIMAPS_LSP_URI_H_
#define BIIMAPS_LSP_URI_H_

#include <string>
#include <string_view>

namespace biimaps::lsp {

// "file:///tmp/a%20b.xml" -> "/tmp/a b.xml". Any other URI is returned
// as it is (a client may name unsaved buffers "untitled:1").
[[nodiscard]] std::string PathOfUri(std::string_view uri);

// "/tmp/a b.xml" -> "file:///tmp/a%20b.xml" (an absolute path; bytes other
// than letters, digits and -._~/ are percent-encoded).
[[nodiscard]] std::string UriOfPath(std::string_view path);

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_URI_H_
