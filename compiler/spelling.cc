// SPDX-License-Identifier: Apache-2.0
#include "compiler/spelling.h"

#include <algorithm>
#include <vector>

namespace biimaps {

size_t EditDistance(std::string_view a, std::string_view b, size_t cap) {
  if (a.size() > b.size() + cap || b.size() > a.size() + cap) return cap + 1;
  // Three rows: the one before last is what a swap of two bytes needs.
  const size_t width = b.size() + 1;
  std::vector<size_t> before(width), last(width), row(width);
  for (size_t j = 0; j < width; ++j) last[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    row[0] = i;
    size_t row_min = row[0];
    for (size_t j = 1; j < width; ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({last[j] + 1, row[j - 1] + 1, last[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        row[j] = std::min(row[j], before[j - 2] + 1);
      }
      row_min = std::min(row_min, row[j]);
    }
    // Every later row is at least this row's minimum.
    if (row_min > cap) return cap + 1;
    std::swap(before, last);
    std::swap(last, row);
  }
  return std::min(last[b.size()], cap + 1);
}

size_t SuggestionThreshold(std::string_view word) {
  return std::max<size_t>(1, word.size() / 3);
}

ClosestName::ClosestName(std::string_view word)
    : word_(word),
      threshold_(SuggestionThreshold(word)),
      best_distance_(threshold_ + 1) {}

void ClosestName::Consider(std::string_view candidate) {
  if (candidate == word_ || candidate == best_) return;
  const size_t d = EditDistance(word_, candidate, threshold_);
  if (d > threshold_) return;
  ++close_;
  if (d < best_distance_ || (d == best_distance_ && candidate < best_)) {
    best_distance_ = d;
    best_ = std::string(candidate);
  }
}

std::string ClosestName::DidYouMean() const {
  if (best_.empty()) return {};
  return "did you mean '" + best_ + "'?";
}

}  // namespace biimaps
