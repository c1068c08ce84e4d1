// SPDX-License-Identifier: Apache-2.0
// "Did you mean": the one edit distance and the one rule for choosing a
// suggestion that every "did you mean" of biimaps uses (unknown commands,
// options, codes, goal and definition references, schema names, --focus,
// --leak, --world), so they all agree on what is close.
#ifndef BIIMAPS_COMPILER_SPELLING_H_
#define BIIMAPS_COMPILER_SPELLING_H_

#include <cstddef>
#include <string>
#include <string_view>

namespace biimaps {

// The optimal-string-alignment Damerau-Levenshtein distance between `a`
// and `b`, over bytes: insertions, deletions, substitutions and swaps of
// two adjacent bytes each cost 1. Returns cap + 1 when the distance is
// more than `cap` (found without filling the whole table when the lengths
// alone say so).
[[nodiscard]] size_t EditDistance(std::string_view a, std::string_view b,
                                  size_t cap);

// The most edits a candidate may be from `word` to be suggested: a third
// of its length, at least 1 ("lnit" -> "lint", "Nowhere" -> "Nowehre").
[[nodiscard]] size_t SuggestionThreshold(std::string_view word);

// Feeds candidates one by one and answers the closest one within the
// threshold. Ties between equally close candidates go to the one that
// sorts first (bytewise), so the answer does not depend on the order the
// candidates come in. A candidate equal to the word is not a suggestion.
class ClosestName {
 public:
  explicit ClosestName(std::string_view word);
  void Consider(std::string_view candidate);
  // The suggestion, or "" when no candidate was close.
  [[nodiscard]] const std::string& best() const { return best_; }
  // How many distinct candidates were within the threshold: a fix applies
  // a suggestion only when it was the only one (lint/fixes.h).
  [[nodiscard]] size_t close() const { return close_; }
  // "did you mean 'x'?", or "" when there is no suggestion.
  [[nodiscard]] std::string DidYouMean() const;

 private:
  std::string word_;
  size_t threshold_;
  size_t best_distance_;
  std::string best_;
  size_t close_ = 0;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_SPELLING_H_
