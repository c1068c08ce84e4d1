// SPDX-License-Identifier: Apache-2.0
// An open document: the client's text (kept in sync through full and
// incremental didChange events) and its version.
#ifndef BIIMAPS_LSP_DOCUMENT_H_
#define BIIMAPS_LSP_DOCUMENT_H_

#include <cstdint>
#include <optional>
#include <string>

#include "lsp/text_position.h"

namespace biimaps::lsp {

struct TextChange {
  std::optional<Range> range;  // unset: the whole text
  std::string text;
};

class Document {
 public:
  Document(std::string uri, std::string text, int64_t version);
  // lines() points into text(): never copied or moved.
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  [[nodiscard]] const std::string& uri() const { return uri_; }
  [[nodiscard]] const std::string& text() const { return text_; }
  [[nodiscard]] int64_t version() const { return version_; }
  [[nodiscard]] const LineIndex& lines() const { return lines_; }

  // Applies one change (ranges clamp as LineIndex::OffsetOf says; a
  // range whose end precedes its start is read as empty at the start).
  void Apply(const TextChange& change, PositionEncoding encoding);
  void SetVersion(int64_t version) { version_ = version; }

 private:
  std::string uri_;
  std::string text_;
  int64_t version_;
  LineIndex lines_;
};

}  // namespace biimaps::lsp

#endif  // BIIMAPS_LSP_DOCUMENT_H_
