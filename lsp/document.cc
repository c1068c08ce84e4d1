// SPDX-License-Identifier: Apache-2.0
#include "lsp/document.h"

#include <algorithm>
#include <utility>

namespace biimaps::lsp {

Document::Document(std::string uri, std::string text, int64_t version)
    : uri_(std::move(uri)),
      text_(std::move(text)),
      version_(version),
      lines_(text_) {}

void Document::Apply(const TextChange& change, PositionEncoding encoding) {
  if (!change.range) {
    text_ = change.text;
  } else {
    size_t begin = lines_.OffsetOf(change.range->start, encoding);
    size_t end = lines_.OffsetOf(change.range->end, encoding);
    end = std::max(begin, end);
    text_.replace(begin, end - begin, change.text);
  }
  // The index points into text_, which may have moved.
  lines_ = LineIndex(text_);
}

}  // namespace biimaps::lsp
