// SPDX-License-Identifier: Apache-2.0
// The bit writer and reader under the binary format and the status frame.
#include <gtest/gtest.h>

#include <bit>
#include <limits>
#include <random>
#include <vector>

#include "compiler/binary_format.h"
#include "compiler/bit_stream.h"

namespace biimaps {
namespace {

TEST(BitStream, MostSignificantBitFirst) {
  BitWriter w;
  w.Write(0b101, 3);
  w.Write(0x3F, 6);
  w.Align();
  EXPECT_EQ(w.bytes(), (std::vector<uint8_t>{0b10111111, 0b10000000}));
  BitReader r(w.bytes());
  EXPECT_EQ(r.Read(3), 0b101u);
  EXPECT_EQ(r.Read(6), 0x3Fu);
  r.AlignZero();
  EXPECT_TRUE(r.ok());
  EXPECT_TRUE(r.at_end());
}

TEST(BitStream, Leb128IsMinimalAndBounded) {
  BitWriter w;
  w.WriteVarint(0);
  w.WriteVarint(127);
  w.WriteVarint(128);
  w.WriteVarint(300);
  w.WriteVarint(0xFFFFFFFF);
  EXPECT_EQ(w.str(),
            std::string("\x00\x7f\x80\x01\xac\x02\xff\xff\xff\xff\x0f", 11));
  BitReader r(w.bytes());
  for (uint64_t v : {0ull, 127ull, 128ull, 300ull, 0xFFFFFFFFull})
    EXPECT_EQ(r.ReadVarint(32), v);
  EXPECT_TRUE(r.ok());
  // Non-minimal (a trailing zero group), over 32 bits, and cut short.
  for (std::string bad :
       {std::string("\x80\x00", 2), std::string("\xff\xff\xff\xff\x1f"),
        std::string("\xff\xff\xff\xff\xff\x01"), std::string("\x80")}) {
    BitReader b(bad);
    b.ReadVarint(32);
    EXPECT_TRUE(b.failed()) << bad.size();
  }
}

TEST(BitStream, FailureIsStickyAndNeverReadsPastTheEnd) {
  std::string one = "\xA5";
  BitReader r(one);
  EXPECT_EQ(r.Read(4), 0xAu);
  EXPECT_EQ(r.Read(5), 0u);
  EXPECT_TRUE(r.failed());
  EXPECT_EQ(r.Read(1), 0u);
  EXPECT_EQ(r.remaining_bits(), 0u);
  BitReader s(one);
  EXPECT_EQ(s.ReadBytes(2), "");
  EXPECT_TRUE(s.failed());
  BitReader t(std::string_view("\x01"));
  t.Read(3);
  t.AlignZero();
  EXPECT_TRUE(t.failed()) << "a set padding bit";
}

TEST(BinaryFormat, WidthHelpers) {
  EXPECT_EQ(bpl::IndexBits(0), 1u);
  EXPECT_EQ(bpl::IndexBits(2), 1u);
  EXPECT_EQ(bpl::IndexBits(3), 2u);
  EXPECT_EQ(bpl::IndexBits(256), 8u);
  EXPECT_EQ(bpl::IndexBits(257), 9u);
  EXPECT_EQ(bpl::ValueBits(0), 1u);
  EXPECT_EQ(bpl::ValueBits(255), 8u);
  EXPECT_EQ(bpl::ValueBits(256), 9u);
  EXPECT_EQ(bpl::TagName(9), "goals");
  EXPECT_EQ(bpl::TagName(99), "?");
}

// The writer and reader take whole bytes at a time where they can; against
// a bit-at-a-time model, every mix of widths, alignments and byte strings
// gives the same bits and reads back.
TEST(BitStream, AnyMixOfWidthsMatchesABitAtATimeModel) {
  std::mt19937_64 rng(20261214);
  for (int round = 0; round < 200; ++round) {
    BitWriter w;
    std::vector<bool> model;
    struct Field {
      int kind;  // 0 value, 1 bytes, 2 align
      uint64_t value;
      uint32_t bits;
      std::string text;
    };
    std::vector<Field> fields;
    for (int i = 0; i < 60; ++i) {
      Field f{static_cast<int>(rng() % 8 == 0 ? 1 + rng() % 2 : 0), rng(),
              static_cast<uint32_t>(rng() % 65), ""};
      if (f.kind == 0) {
        w.Write(f.value, f.bits);
        for (uint32_t b = f.bits; b-- > 0;) model.push_back((f.value >> b) & 1);
        if (f.bits < 64) f.value &= (uint64_t{1} << f.bits) - 1;
      } else if (f.kind == 1) {
        f.text.resize(rng() % 12);
        for (char& c : f.text) c = static_cast<char>(rng());
        w.WriteBytes(f.text);
        for (char c : f.text) {
          for (int b = 8; b-- > 0;)
            model.push_back((static_cast<uint8_t>(c) >> b) & 1);
        }
      } else {
        w.Align();
        while (model.size() % 8 != 0) model.push_back(false);
      }
      fields.push_back(f);
      ASSERT_EQ(w.bit_count(), model.size());
    }
    std::vector<uint8_t> want((model.size() + 7) / 8, 0);
    for (size_t i = 0; i < model.size(); ++i) {
      if (model[i]) want[i / 8] |= static_cast<uint8_t>(0x80u >> (i % 8));
    }
    ASSERT_EQ(w.bytes(), want) << "round " << round;
    BitReader r(w.bytes());
    for (const Field& f : fields) {
      if (f.kind == 0) {
        EXPECT_EQ(r.Read(f.bits), f.value);
      } else if (f.kind == 1) {
        EXPECT_EQ(r.ReadBytes(f.text.size()), f.text);
      } else {
        r.AlignZero();
      }
    }
    EXPECT_TRUE(r.ok());
    EXPECT_EQ(r.position(), model.size());
  }
}

// Crc32 takes eight bytes a step; it must equal the one-byte-a-step
// definition for every length and alignment.
TEST(BinaryFormat, Crc32MatchesTheBytewiseDefinition) {
  auto bytewise = [](std::string_view bytes) {
    uint32_t c = 0xFFFFFFFFu;
    for (char ch : bytes) {
      c = bpl::kCrcTable[(c ^ static_cast<uint8_t>(ch)) & 0xFF] ^ (c >> 8);
    }
    return c ^ 0xFFFFFFFFu;
  };
  std::mt19937 rng(7);
  std::string data(300, '\0');
  for (char& c : data) c = static_cast<char>(rng());
  for (size_t offset = 0; offset < 8; ++offset) {
    for (size_t n = 0; offset + n <= data.size(); n += 1 + n / 16) {
      std::string_view bytes = std::string_view(data).substr(offset, n);
      EXPECT_EQ(bpl::Crc32(bytes), bytewise(bytes)) << offset << "+" << n;
    }
  }
  static_assert(bpl::Crc32("123456789") == 0xCBF43926u);
}

TEST(BitStream, ExpGolombCodesAndBounds) {
  BitWriter w;
  w.WriteExpGolomb(0);  // 1
  w.WriteExpGolomb(1);  // 010
  w.WriteExpGolomb(2);  // 011
  w.WriteExpGolomb(3);  // 00100
  w.Align();
  EXPECT_EQ(w.str(), std::string("\xa6\x40", 2));
  std::mt19937_64 rng(3);
  BitWriter many;
  std::vector<int64_t> values;
  for (int i = 0; i < 2000; ++i) {
    const int64_t v = static_cast<int64_t>(rng() >> (rng() % 64)) >> 2;
    values.push_back(i % 2 ? -v : v);
    many.WriteSignedExpGolomb(values.back());
  }
  const std::string many_bytes = many.str();
  BitReader in(many_bytes);
  for (int64_t v : values) EXPECT_EQ(in.ReadSignedExpGolomb(62), v);
  EXPECT_TRUE(in.ok());
  // A run of zeros longer than the bound fails after the bound, and a
  // value at or over 2^max_bits fails.
  std::string zeros(64, '\0');
  BitReader z(zeros);
  EXPECT_EQ(z.ReadExpGolomb(32), 0u);
  EXPECT_TRUE(z.failed());
  BitWriter big;
  big.WriteExpGolomb(uint64_t{1} << 32);
  big.WriteExpGolomb((uint64_t{1} << 32) - 1);
  const std::string big_bytes = big.str();
  BitReader b(big_bytes);
  EXPECT_EQ(b.ReadExpGolomb(33), uint64_t{1} << 32);
  EXPECT_EQ(b.ReadExpGolomb(32), (uint64_t{1} << 32) - 1);
  EXPECT_TRUE(b.ok());
  BitReader b2(big_bytes);
  EXPECT_EQ(b2.ReadExpGolomb(32), 0u);
  EXPECT_TRUE(b2.failed());
}

TEST(BinaryFormat, DecimalsGiveTheirBitsBack) {
  for (double d : {0.0, -0.0, 0.1, 1.5, 1999.9, -40.0, 1e20, 5e-324,
                   1.7976931348623157e308, 123456.789}) {
    std::optional<bpl::Decimal> dec = bpl::ToDecimal(d);
    ASSERT_TRUE(dec) << d;
    std::optional<double> back = bpl::FromDecimal(*dec);
    ASSERT_TRUE(back) << d;
    EXPECT_EQ(std::bit_cast<uint64_t>(*back), std::bit_cast<uint64_t>(d));
  }
  EXPECT_EQ(bpl::ToDecimal(1999.9)->mantissa, 19999u);
  EXPECT_EQ(bpl::ToDecimal(1999.9)->exponent, -1);
  EXPECT_EQ(bpl::ToDecimal(2000.0)->mantissa, 2u);
  EXPECT_EQ(bpl::ToDecimal(2000.0)->exponent, 3);
  EXPECT_FALSE(bpl::ToDecimal(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(bpl::ToDecimal(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(bpl::FromDecimal({false, 1, 400}));  // out of range
  EXPECT_FALSE(bpl::FromDecimal({false, bpl::kMaxDecimalMantissa, 0}));
}

TEST(BinaryFormat, NamesSplitIntoStemAndNumber) {
  EXPECT_EQ(bpl::SplitName("G4.17").stem, "G4.");
  EXPECT_EQ(bpl::SplitName("G4.17").number, 17u);
  EXPECT_FALSE(bpl::SplitName("Mission").has_number);
  EXPECT_EQ(bpl::SplitName("wp007").stem, "wp00");
  EXPECT_EQ(bpl::SplitName("wp007").number, 7u);
  EXPECT_EQ(bpl::SplitName("a000").stem, "a00");
  EXPECT_EQ(bpl::SplitName("a000").number, 0u);
  EXPECT_EQ(bpl::SplitName("x12345678901").stem, "x12");
  EXPECT_EQ(bpl::SplitName("x12345678901").number, 345678901u);
}

}  // namespace
}  // namespace biimaps
