// SPDX-License-Identifier: Apache-2.0
// Version 3's semi-static prefix codes (docs/binary-format.md,
// "Version 3: joint records under prefix codes"): a canonical Huffman code
// over the distinct keys of one kind of record (a goal's head, an
// operation's head), built by the writer from the keys' counts in its
// first pass and stored as a table in front of the records it codes.
//
// Every code is at least one bit long, so each coded record still takes
// at least one bit of its section: the reader's rule that a count is
// bounded by the bits that remain before anything is allocated holds as
// for version 2's fixed codes.
#ifndef BIIMAPS_COMPILER_PREFIX_CODE_H_
#define BIIMAPS_COMPILER_PREFIX_CODE_H_

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "compiler/bit_stream.h"

namespace biimaps::bpl {

// The longest code a table may give a key.
inline constexpr uint32_t kMaxCodeLength = 20;

class PrefixCode {
 public:
  // Writer: one more occurrence of `key`.
  void Count(uint64_t key) { ++counts_[key]; }
  // Writer: the code lengths from the counts (Huffman, ties broken by
  // key, so the same counts always give the same code; lengths limited to
  // kMaxCodeLength by halving the counts until they fit), then the
  // canonical codes. A single key gets a one-bit code.
  void Build();
  // Writer: the table (docs/binary-format.md): the key count, then per key
  // in ascending order the Exp-Golomb gap from the previous key and the
  // Exp-Golomb of its length - 1.
  void WriteTable(BitWriter& w) const;
  // Writer: the code of `key`. REQUIRES: Count(key) before Build().
  void Write(BitWriter& w, uint64_t key) const {
    const Entry& e = codes_.at(key);
    w.Write(e.code, e.length);
  }
  // Writer: the bits of the table and of every counted key.
  [[nodiscard]] uint64_t Cost() const;

  // Reader: a table whose keys are below `key_limit`. Returns "" or what
  // is wrong with it: truncated, too many keys for the bits that remain
  // (each takes at least two), keys not ascending or out of range, a
  // length over kMaxCodeLength, or lengths that do not make a complete
  // prefix code (one key: length 1). Nothing is allocated before the key
  // count is bounded by the remaining bits.
  std::string ReadTable(BitReader& r, uint64_t key_limit);
  // Reader: one key; false on a truncated input or an empty table.
  bool Read(BitReader& r, uint64_t& key) const;

 private:
  struct Entry {
    uint64_t code = 0;
    uint32_t length = 0;
  };
  // Canonical codes from lengths_ (keys_ ascending): codes_ and the
  // decoding tables.
  void Assign();

  std::unordered_map<uint64_t, uint64_t> counts_;
  std::vector<uint64_t> keys_;     // ascending
  std::vector<uint32_t> lengths_;  // per key in keys_
  std::unordered_map<uint64_t, Entry> codes_;
  // Decoding: keys in canonical order (length, then key), and the number
  // of codes of each length.
  std::vector<uint64_t> canonical_;
  std::vector<uint32_t> per_length_ = std::vector<uint32_t>(kMaxCodeLength + 1);
};

}  // namespace biimaps::bpl

#endif  // BIIMAPS_COMPILER_PREFIX_CODE_H_
