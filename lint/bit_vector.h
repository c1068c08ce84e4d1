// SPDX-License-Identifier: Apache-2.0
// A fixed-size vector of bits, one bit per element (std::vector<uint8_t>
// spends a byte): the linter's per-node and per-goal flags
// (docs/performance.md, "Memory").
#ifndef BIIMAPS_LINT_BIT_VECTOR_H_
#define BIIMAPS_LINT_BIT_VECTOR_H_

#include <cstddef>
#include <cstdint>
#include <vector>

namespace biimaps::lint {

class BitVector {
 public:
  BitVector() = default;
  // `size` bits, all clear.
  explicit BitVector(size_t size) : size_(size), words_((size + 63) / 64, 0) {}

  [[nodiscard]] size_t size() const { return size_; }
  // REQUIRES: i < size().
  [[nodiscard]] bool operator[](size_t i) const {
    return ((words_[i / 64] >> (i % 64)) & 1U) != 0;
  }
  void Set(size_t i) { words_[i / 64] |= uint64_t{1} << (i % 64); }
  void Assign(size_t i, bool value) {
    if (value) {
      Set(i);
    } else {
      words_[i / 64] &= ~(uint64_t{1} << (i % 64));
    }
  }

 private:
  size_t size_ = 0;
  std::vector<uint64_t> words_;
};

}  // namespace biimaps::lint

#endif  // BIIMAPS_LINT_BIT_VECTOR_H_
