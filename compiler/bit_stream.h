// SPDX-License-Identifier: Apache-2.0
// Bit-level writing and reading, MSB first: the first field occupies the
// most significant bits of the first byte. Used by the binary plan format
// and the status frame (docs/binary-format.md).
#ifndef BIIMAPS_COMPILER_BIT_STREAM_H_
#define BIIMAPS_COMPILER_BIT_STREAM_H_

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace biimaps {

class BitWriter {
 public:
  // Appends the low `bits` bits of `value` (bits <= 64), MSB first.
  // Inline: a plan's encoding is millions of these, mostly a few bits each.
  void Write(uint64_t value, uint32_t bits) {
    if (bits == 0) return;
    if (bits < 64) value &= (uint64_t{1} << bits) - 1;
    const auto used = static_cast<uint32_t>(bits_ & 7);
    bits_ += bits;
    if (used != 0) {  // fill the last, partial byte first
      const uint32_t room = 8 - used;
      if (bits <= room) {
        bytes_.back() |= static_cast<uint8_t>(value << (room - bits));
        return;
      }
      bits -= room;
      bytes_.back() |= static_cast<uint8_t>(value >> bits);
    }
    while (bits >= 8) {
      bits -= 8;
      bytes_.push_back(static_cast<uint8_t>(value >> bits));
    }
    if (bits != 0) bytes_.push_back(static_cast<uint8_t>(value << (8 - bits)));
  }
  void WriteBool(bool value) { Write(value ? 1 : 0, 1); }
  // Unsigned LEB128 in whole 8-bit groups, minimal length.
  void WriteVarint(uint64_t value);
  // Exp-Golomb of order 0 (value + 1 in binary, after as many zero bits
  // as it has bits after its leading 1): 0 -> "1", 1 -> "010", 2 -> "011",
  // 3 -> "00100". Small values in few bits, one spelling per value.
  // REQUIRES: value < 2^63.
  void WriteExpGolomb(uint64_t value) {
    const uint64_t v = value + 1;
    const auto bits = static_cast<uint32_t>(64 - std::countl_zero(v));
    Write(0, bits - 1);
    Write(v, bits);
  }
  // A signed value as Exp-Golomb of its zigzag form (0, -1, 1, -2, ... ->
  // 0, 1, 2, 3, ...). REQUIRES: |value| < 2^62.
  void WriteSignedExpGolomb(int64_t value) {
    WriteExpGolomb(value < 0 ? (uint64_t(-(value + 1)) << 1) | 1
                             : uint64_t(value) << 1);
  }
  // The bytes of `text`, each as an 8-bit field.
  void WriteBytes(std::string_view text);
  // Little-endian bytes of a 32- or 64-bit pattern.
  void WriteLittleEndian(uint64_t value, uint32_t bytes);
  // Every bit of `other`, after this stream's bits.
  void Append(const BitWriter& other);
  // Index i of a table of n entries (i < n) in the minimal binary code:
  // with b = IndexBits(n) and u = 2^b - n, i < u in b - 1 bits, the rest
  // as i + u in b bits (a pool of 20,000 numbers: 14 or 15 bits).
  void WriteMinimal(uint64_t i, uint64_t n) {
    const auto b = static_cast<uint32_t>(std::bit_width((n - 1) | 1));
    const uint64_t u = (uint64_t{1} << b) - n;
    if (i < u) return Write(i, b - 1);
    Write(i + u, b);
  }
  // Zero bits up to the next byte boundary.
  void Align() { bits_ = (bits_ + 7) & ~uint64_t{7}; }
  // Empties the stream, keeping its buffer for the next use.
  void Clear() {
    bytes_.clear();
    bits_ = 0;
  }
  void Reserve(size_t bytes) { bytes_.reserve(bytes); }

  [[nodiscard]] uint64_t bit_count() const { return bits_; }
  [[nodiscard]] const std::vector<uint8_t>& bytes() const { return bytes_; }
  [[nodiscard]] std::string str() const {
    return {bytes_.begin(), bytes_.end()};
  }

 private:
  // Every bit written so far; the last byte is partial (zero-filled) when
  // bits_ is not a multiple of 8.
  std::vector<uint8_t> bytes_;
  uint64_t bits_ = 0;
};

// Reads a borrowed buffer. Failure is sticky: a read past the end sets
// failed(), returns 0, and every later read returns 0, so a decoder may
// check once per record; values must still be range-checked before use.
class BitReader {
 public:
  explicit BitReader(std::span<const uint8_t> bytes) : bytes_(bytes) {}
  explicit BitReader(std::string_view bytes)
      : bytes_(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()) {}

  // Inline for the same reason as BitWriter::Write.
  uint64_t Read(uint32_t bits) {
    if (failed_ || bits > 64 || bits > bytes_.size() * 8 - pos_) {
      failed_ = true;
      return 0;
    }
    uint64_t value = 0;
    while (bits != 0) {
      const auto offset = static_cast<uint32_t>(pos_ & 7);
      const uint32_t avail = 8 - offset;
      const uint32_t take = bits < avail ? bits : avail;
      const uint32_t byte = bytes_[pos_ >> 3];
      value = (value << take) | ((byte >> (avail - take)) & ((1u << take) - 1));
      pos_ += take;
      bits -= take;
    }
    return value;
  }
  bool ReadBool() { return Read(1) != 0; }
  // LEB128 of at most `max_bits` significant bits. Fails (sticky) on a
  // value that does not fit or a non-minimal encoding.
  uint64_t ReadVarint(uint32_t max_bits = 32);
  // Exp-Golomb (BitWriter::WriteExpGolomb) of a value below 2^max_bits
  // (max_bits <= 62). Fails (sticky) on more leading zeros than such a
  // value has, so a hostile run of zeros costs at most max_bits reads.
  uint64_t ReadExpGolomb(uint32_t max_bits = 32);
  // The signed form (BitWriter::WriteSignedExpGolomb), |value| < 2^max_bits.
  int64_t ReadSignedExpGolomb(uint32_t max_bits = 32);
  // An index written by BitWriter::WriteMinimal for a table of n >= 1
  // entries: always below n (every spelling is some index), so only a
  // truncation (failed()) can go wrong.
  uint64_t ReadMinimal(uint64_t n) {
    const auto b = static_cast<uint32_t>(std::bit_width((n - 1) | 1));
    const uint64_t u = (uint64_t{1} << b) - n;
    const uint64_t v = Read(b - 1);
    if (v < u) return v;
    return ((v << 1) | Read(1)) - u;
  }
  // `n` bytes as a string. REQUIRES: n <= remaining_bits() / 8 (checked:
  // fails otherwise, returning "").
  std::string ReadBytes(uint64_t n);
  uint64_t ReadLittleEndian(uint32_t bytes);
  // Skips to the next byte boundary; fails if a skipped bit is set.
  void AlignZero();

  [[nodiscard]] bool failed() const { return failed_; }
  [[nodiscard]] bool ok() const { return !failed_; }
  void Fail() { failed_ = true; }
  [[nodiscard]] uint64_t position() const { return pos_; }  // in bits
  [[nodiscard]] uint64_t byte_position() const { return pos_ / 8; }
  [[nodiscard]] uint64_t remaining_bits() const {
    return failed_ ? 0 : bytes_.size() * 8 - pos_;
  }
  [[nodiscard]] bool at_end() const { return pos_ == bytes_.size() * 8; }

 private:
  std::span<const uint8_t> bytes_;
  uint64_t pos_ = 0;
  bool failed_ = false;
};

}  // namespace biimaps

#endif  // BIIMAPS_COMPILER_BIT_STREAM_H_
