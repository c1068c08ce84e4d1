// The bit writer and reader under the binary format and the status frame.
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace biimaps
