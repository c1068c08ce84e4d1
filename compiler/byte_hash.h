// SPDX-License-Identifier: Apache-2.0
// A fast 64-bit hash of a byte stream fed in pieces of any size, for
// telling whether two reads of one file got the same bytes: the load's
// read and the validator's own (compiler/xml_frontend.cc; why a hash that
// is not cryptographic suffices is in docs/performance.md, "The file's
// bytes"). The algorithm is XXH64's with seed 0, eight bytes at a time in
// four independent lanes: about as fast as memory delivers the bytes.
// The digest depends only on the bytes and their count, never on how they
// were cut into pieces (tests/compiler/byte_hash_test.cc). Words are read
// in the machine's byte order, so digests are compared within one
// process, never stored; the one exception is the serialised schema
// grammar (SerializeGrammar, compiler/xerces_reader.h), which the build
// makes on the machine type it builds for (a cross build makes none).
#ifndef BIIMAPS_COMPILER_BYTE_HASH_H_
#define BIIMAPS_COMPILER_BYTE_HASH_H_

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace biimaps {

// What a read got: how many bytes, and their hash.
struct ByteDigest {
  uint64_t length = 0;
  uint64_t hash = 0;
  friend bool operator==(const ByteDigest&, const ByteDigest&) = default;
};

class ByteHasher {
 public:
  // Hashes [data, data + n) after everything fed before.
  void Update(const void* data, size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    length_ += n;
    if (pending_ > 0) {
      const size_t take = n < kStripe - pending_ ? n : kStripe - pending_;
      std::memcpy(buffer_.data() + pending_, p, take);
      pending_ += take;
      p += take;
      n -= take;
      if (pending_ < kStripe) return;
      Stripe(buffer_.data());
      pending_ = 0;
    }
    for (; n >= kStripe; p += kStripe, n -= kStripe) Stripe(p);
    if (n > 0) std::memcpy(buffer_.data(), p, n);
    pending_ = n;
  }

  // The digest of everything fed so far; feeding may go on after it.
  [[nodiscard]] ByteDigest Digest() const {
    uint64_t h = 0;
    if (length_ >= kStripe) {
      h = Rotl(lanes_[0], 1) + Rotl(lanes_[1], 7) + Rotl(lanes_[2], 12) +
          Rotl(lanes_[3], 18);
      for (uint64_t lane : lanes_) h = (h ^ Round(0, lane)) * kP1 + kP4;
    } else {
      h = kP5;
    }
    h += length_;
    const unsigned char* p = buffer_.data();
    size_t n = pending_;
    for (; n >= 8; p += 8, n -= 8) {
      h = Rotl(h ^ Round(0, Load<uint64_t>(p)), 27) * kP1 + kP4;
    }
    if (n >= 4) {
      h = Rotl(h ^ (Load<uint32_t>(p) * kP1), 23) * kP2 + kP3;
      p += 4;
      n -= 4;
    }
    for (; n > 0; ++p, --n) h = Rotl(h ^ (*p * kP5), 11) * kP1;
    h ^= h >> 33;
    h *= kP2;
    h ^= h >> 29;
    h *= kP3;
    h ^= h >> 32;
    return ByteDigest{length_, h};
  }

 private:
  static constexpr size_t kStripe = 32;
  static constexpr uint64_t kP1 = 0x9E3779B185EBCA87ULL;
  static constexpr uint64_t kP2 = 0xC2B2AE3D27D4EB4FULL;
  static constexpr uint64_t kP3 = 0x165667B19E3779F9ULL;
  static constexpr uint64_t kP4 = 0x85EBCA77C2B2AE63ULL;
  static constexpr uint64_t kP5 = 0x27D4EB2F165667C5ULL;

  static constexpr uint64_t Rotl(uint64_t x, int r) {
    return (x << r) | (x >> (64 - r));
  }
  static constexpr uint64_t Round(uint64_t acc, uint64_t input) {
    return Rotl(acc + input * kP2, 31) * kP1;
  }
  template <typename T>
  static T Load(const unsigned char* p) {
    T value;
    std::memcpy(&value, p, sizeof value);
    return value;
  }
  void Stripe(const unsigned char* p) {
    for (size_t i = 0; i < 4; ++i) {
      lanes_[i] = Round(lanes_[i], Load<uint64_t>(p + 8 * i));
    }
  }

  std::array<uint64_t, 4> lanes_ = {kP1 + kP2, kP2, 0, 0 - kP1};
  std::array<unsigned char, kStripe> buffer_{};
  size_t pending_ = 0;  // bytes in buffer_, not yet in a stripe
  uint64_t length_ = 0;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_BYTE_HASH_H_
