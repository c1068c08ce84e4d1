// SPDX-License-Identifier: Apache-2.0
#include "compiler/prefix_code.h"

#include <algorithm>
#include <bit>
#include <tuple>
#include <utility>

namespace biimaps::bpl {
namespace {

// Huffman code lengths for `weights` (already in the order that breaks
// ties: ascending weight, then key), by the two-queue method: leaves and
// merged nodes each come out of their queue in ascending weight, so the
// smaller front is the next lightest, a leaf first on a tie.
std::vector<uint32_t> HuffmanLengths(const std::vector<uint64_t>& weights) {
  const size_t n = weights.size();
  if (n == 1) return {1};
  std::vector<uint64_t> weight(weights);
  weight.resize(2 * n - 1);
  std::vector<size_t> parent(2 * n - 1, 0);
  size_t leaf = 0;
  size_t inner = n;  // next merged node to take
  size_t made = n;   // next merged node to make
  auto take = [&]() {
    if (leaf < n && (inner == made || weight[leaf] <= weight[inner]))
      return leaf++;
    return inner++;
  };
  while (made < 2 * n - 1) {
    const size_t a = take();
    const size_t b = take();
    weight[made] = weight[a] + weight[b];
    parent[a] = made;
    parent[b] = made;
    ++made;
  }
  // Depths from the root (the last node) down: parents come after
  // children, so one backward sweep.
  std::vector<uint32_t> depth(2 * n - 1, 0);
  for (size_t i = 2 * n - 1; i-- > 0;) {
    if (i != 2 * n - 2) depth[i] = depth[parent[i]] + 1;
  }
  depth.resize(n);
  return depth;
}

uint64_t ExpGolombBits(uint64_t v) {
  return 2 * static_cast<uint64_t>(std::bit_width(v + 1)) - 1;
}

}  // namespace

void PrefixCode::Build() {
  // (count, key) ascending: the tie order of HuffmanLengths.
  std::vector<std::pair<uint64_t, uint64_t>> order(counts_.begin(),
                                                   counts_.end());
  for (auto& [key, count] : order) std::swap(key, count);
  std::sort(order.begin(), order.end());
  std::vector<uint64_t> weights;
  weights.reserve(order.size());
  for (const auto& [count, key] : order) weights.push_back(count);
  std::vector<uint32_t> lengths;
  while (!weights.empty()) {
    lengths = HuffmanLengths(weights);
    if (*std::max_element(lengths.begin(), lengths.end()) <= kMaxCodeLength)
      break;
    // Flatter weights give a shallower tree; the order stays the same.
    for (uint64_t& w : weights) w = (w + 1) / 2;
  }
  std::vector<std::pair<uint64_t, uint32_t>> by_key;
  by_key.reserve(order.size());
  for (size_t i = 0; i < order.size(); ++i)
    by_key.emplace_back(order[i].second, lengths[i]);
  std::sort(by_key.begin(), by_key.end());
  keys_.clear();
  lengths_.clear();
  for (const auto& [key, length] : by_key) {
    keys_.push_back(key);
    lengths_.push_back(length);
  }
  Assign();
}

void PrefixCode::Assign() {
  std::vector<std::tuple<uint32_t, uint64_t>> order;
  order.reserve(keys_.size());
  for (size_t i = 0; i < keys_.size(); ++i)
    order.emplace_back(lengths_[i], keys_[i]);
  std::sort(order.begin(), order.end());
  codes_.clear();
  canonical_.clear();
  std::fill(per_length_.begin(), per_length_.end(), 0);
  uint64_t code = 0;
  uint32_t previous = 0;
  for (const auto& [length, key] : order) {
    if (previous != 0) ++code;
    code <<= (length - previous);
    previous = length;
    codes_[key] = {code, length};
    canonical_.push_back(key);
    ++per_length_[length];
  }
}

void PrefixCode::WriteTable(BitWriter& w) const {
  w.WriteExpGolomb(keys_.size());
  uint64_t next = 0;  // the smallest key the next one may be
  for (size_t i = 0; i < keys_.size(); ++i) {
    w.WriteExpGolomb(keys_[i] - next);
    w.WriteExpGolomb(lengths_[i] - 1);
    next = keys_[i] + 1;
  }
}

uint64_t PrefixCode::Cost() const {
  uint64_t bits = ExpGolombBits(keys_.size());
  uint64_t next = 0;
  for (size_t i = 0; i < keys_.size(); ++i) {
    bits += ExpGolombBits(keys_[i] - next) + ExpGolombBits(lengths_[i] - 1);
    bits += counts_.at(keys_[i]) * lengths_[i];
    next = keys_[i] + 1;
  }
  return bits;
}

std::string PrefixCode::ReadTable(BitReader& r, uint64_t key_limit) {
  const uint64_t n = r.ReadExpGolomb(32);
  if (r.failed()) return "truncated prefix-code table";
  if (n > r.remaining_bits() / 2) {
    return "prefix-code table of " + std::to_string(n) +
           " keys exceeds the bits that remain";
  }
  keys_.clear();
  lengths_.clear();
  keys_.reserve(n);
  lengths_.reserve(n);
  uint64_t next = 0;
  uint64_t kraft = 0;  // in units of 2^-kMaxCodeLength
  for (uint64_t i = 0; i < n; ++i) {
    const uint64_t gap = r.ReadExpGolomb(40);
    const uint64_t length = r.ReadExpGolomb(5) + 1;
    if (r.failed()) return "truncated prefix-code table";
    if (gap >= key_limit || next > key_limit - 1 - gap) {
      return "prefix-code key out of range";
    }
    if (length > kMaxCodeLength) {
      return "prefix-code length " + std::to_string(length) + " is over " +
             std::to_string(kMaxCodeLength);
    }
    keys_.push_back(next + gap);
    lengths_.push_back(static_cast<uint32_t>(length));
    next = next + gap + 1;
    kraft += uint64_t{1} << (kMaxCodeLength - length);
  }
  const uint64_t full = uint64_t{1} << kMaxCodeLength;
  const bool complete = n == 1 ? lengths_[0] == 1 : n == 0 || kraft == full;
  if (!complete) return "prefix-code lengths do not make a complete code";
  Assign();
  return {};
}

bool PrefixCode::Read(BitReader& r, uint64_t& key) const {
  // Canonical decoding (as zlib's puff): the codes of each length are
  // consecutive, after those of the shorter lengths shifted left.
  uint64_t code = 0;
  uint64_t first = 0;
  uint64_t index = 0;
  for (uint32_t length = 1; length <= kMaxCodeLength; ++length) {
    code |= r.Read(1);
    if (r.failed()) return false;
    const uint64_t count = per_length_[length];
    if (code - first < count) {
      key = canonical_[index + (code - first)];
      return true;
    }
    index += count;
    first = (first + count) << 1;
    code <<= 1;
  }
  return false;  // an empty table, or a one-key table's unused code
}

}  // namespace biimaps::bpl
