// SPDX-License-Identifier: Apache-2.0
#include "compiler/bit_stream.h"

namespace biimaps {

void BitWriter::WriteVarint(uint64_t value) {
  do {
    uint64_t group = value & 0x7F;
    value >>= 7;
    Write(value != 0 ? group | 0x80 : group, 8);
  } while (value != 0);
}

void BitWriter::Append(const BitWriter& other) {
  const uint64_t whole = other.bits_ / 8;
  if ((bits_ & 7) == 0) {  // aligned: the bytes as they are
    bytes_.insert(bytes_.end(), other.bytes_.begin(),
                  other.bytes_.begin() + static_cast<long>(whole));
    bits_ += 8 * whole;
  } else {
    for (uint64_t i = 0; i < whole; ++i) Write(other.bytes_[i], 8);
  }
  if (const auto rest = static_cast<uint32_t>(other.bits_ & 7); rest != 0)
    Write(other.bytes_[whole] >> (8 - rest), rest);
}

void BitWriter::WriteBytes(std::string_view text) {
  if (bits_ % 8 == 0) {  // byte-aligned: the bytes as they are
    bytes_.insert(bytes_.end(), text.begin(), text.end());
    bits_ += 8 * uint64_t{text.size()};
    return;
  }
  for (char c : text) Write(static_cast<uint8_t>(c), 8);
}

void BitWriter::WriteLittleEndian(uint64_t value, uint32_t bytes) {
  for (uint32_t i = 0; i < bytes; ++i) Write((value >> (8 * i)) & 0xFF, 8);
}

uint64_t BitReader::ReadVarint(uint32_t max_bits) {
  uint64_t value = 0;
  for (uint32_t shift = 0; !failed_; shift += 7) {
    uint64_t byte = Read(8);
    uint64_t group = byte & 0x7F;
    // The group must fit in max_bits, and a last group of 0 after the first
    // would be a longer spelling of a shorter number.
    if (shift >= max_bits ||
        (max_bits - shift < 7 && (group >> (max_bits - shift)) != 0)) {
      failed_ = true;
      break;
    }
    value |= group << shift;
    if ((byte & 0x80) == 0) {
      if (shift > 0 && group == 0) failed_ = true;
      break;
    }
  }
  return failed_ ? 0 : value;
}

uint64_t BitReader::ReadExpGolomb(uint32_t max_bits) {
  // value + 1 has at most max_bits + 1 bits, so at most max_bits zeros
  // come before its leading 1.
  uint32_t zeros = 0;
  while (!failed_ && Read(1) == 0) {
    if (++zeros > max_bits) failed_ = true;
  }
  if (failed_) return 0;
  const uint64_t v = (uint64_t{1} << zeros) | Read(zeros);
  if (failed_ || v - 1 >= (uint64_t{1} << max_bits)) {
    failed_ = true;
    return 0;
  }
  return v - 1;
}

int64_t BitReader::ReadSignedExpGolomb(uint32_t max_bits) {
  const uint64_t z = ReadExpGolomb(max_bits + 1);
  if (failed_) return 0;
  return (z & 1) ? -static_cast<int64_t>(z >> 1) - 1
                 : static_cast<int64_t>(z >> 1);
}

std::string BitReader::ReadBytes(uint64_t n) {
  if (failed_ || n > remaining_bits() / 8) {
    failed_ = true;
    return {};
  }
  if (pos_ % 8 == 0) {  // byte-aligned: one copy
    const auto* begin = reinterpret_cast<const char*>(bytes_.data()) + pos_ / 8;
    pos_ += 8 * n;
    return {begin, static_cast<size_t>(n)};
  }
  std::string out;
  out.reserve(n);  // bounded by the bytes that remain
  for (uint64_t i = 0; i < n; ++i) out.push_back(static_cast<char>(Read(8)));
  return out;
}

uint64_t BitReader::ReadLittleEndian(uint32_t bytes) {
  uint64_t value = 0;
  for (uint32_t i = 0; i < bytes; ++i) value |= Read(8) << (8 * i);
  return failed_ ? 0 : value;
}

void BitReader::AlignZero() {
  while (!failed_ && pos_ % 8 != 0) {
    if (Read(1) != 0) failed_ = true;
  }
}

}  // namespace biimaps
