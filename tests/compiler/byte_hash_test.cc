// SPDX-License-Identifier: Apache-2.0
// ByteHasher (compiler/byte_hash.h): the digest depends on the bytes and
// their count only, not on how they were cut into pieces; it tells apart
// texts that differ in one bit or in length; it is XXH64's.
#include "compiler/byte_hash.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace biimaps {
namespace {

ByteDigest Whole(const std::string& text) {
  ByteHasher hasher;
  hasher.Update(text.data(), text.size());
  return hasher.Digest();
}

// Text with every byte value, long enough for many stripes and a tail.
std::string Sample(size_t size) {
  std::string text(size, '\0');
  uint32_t x = 12345;
  for (char& c : text) {
    x = x * 1103515245U + 12345U;
    c = static_cast<char>(x >> 24);
  }
  return text;
}

TEST(ByteHashTest, IsXxh64WithSeedZero) {
  // XXH64 of no bytes, seed 0 (the reference implementation's test value).
  EXPECT_EQ(Whole("").hash, 0xEF46DB3751D8E999ULL);
  EXPECT_EQ(Whole("").length, 0U);
}

TEST(ByteHashTest, PiecesDoNotChangeTheDigest) {
  for (size_t size : {size_t{0}, size_t{1}, size_t{7}, size_t{31}, size_t{32},
                      size_t{33}, size_t{100}, size_t{4099}}) {
    const std::string text = Sample(size);
    const ByteDigest whole = Whole(text);
    EXPECT_EQ(whole.length, size);
    // Every fixed piece size, and pieces that grow and shrink.
    for (size_t piece = 1; piece <= 70; ++piece) {
      ByteHasher hasher;
      for (size_t at = 0; at < size; at += piece) {
        hasher.Update(text.data() + at, std::min(piece, size - at));
      }
      EXPECT_EQ(hasher.Digest(), whole) << size << " in pieces of " << piece;
    }
    ByteHasher varied;
    size_t at = 0;
    for (size_t k = 0; at < size; ++k) {
      const size_t piece = std::min(size - at, (k * 13 + 5) % 41);
      varied.Update(text.data() + at, piece);  // pieces of 0 bytes too
      at += piece;
    }
    EXPECT_EQ(varied.Digest(), whole) << size;
  }
}

TEST(ByteHashTest, DigestMidwayDoesNotDisturbTheRest) {
  const std::string text = Sample(1000);
  ByteHasher hasher;
  hasher.Update(text.data(), 333);
  EXPECT_EQ(hasher.Digest(), Whole(text.substr(0, 333)));
  hasher.Update(text.data() + 333, text.size() - 333);
  EXPECT_EQ(hasher.Digest(), Whole(text));
}

TEST(ByteHashTest, OneBitOrOneByteMoreIsAnotherDigest) {
  const std::string text = Sample(300);
  const ByteDigest whole = Whole(text);
  for (size_t i = 0; i < text.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      std::string changed = text;
      changed[i] = static_cast<char>(changed[i] ^ (1 << bit));
      EXPECT_NE(Whole(changed).hash, whole.hash) << i << " bit " << bit;
    }
  }
  // A NUL more: the count differs, and so does the hash.
  EXPECT_NE(Whole(text + std::string(1, '\0')).hash, whole.hash);
  EXPECT_NE(Whole(std::string(40, '\0')).hash,
            Whole(std::string(41, '\0')).hash);
}

}  // namespace
}  // namespace biimaps
