#include "compiler/source_loc.h"

#include <gtest/gtest.h>

namespace biimaps {
namespace {

TEST(LineMapTest, MapsOffsetsToLinesAndUtf16Columns) {
  // "é" is 2 bytes / 1 unit; the emoji is 4 bytes / 2 units.
  std::string text = "ab\n\xC3\xA9x\r\n\xF0\x9F\x98\x80y\rz";
  LineMap map(text);
  EXPECT_EQ(map.line_count(), 4u);
  EXPECT_EQ(map.LocOf(0), (SourceLoc{1, 1}));
  EXPECT_EQ(map.LocOf(5), (SourceLoc{2, 2}));   // 'x'
  EXPECT_EQ(map.LocOf(12), (SourceLoc{3, 3}));  // 'y'
  EXPECT_EQ(map.LocOf(14), (SourceLoc{4, 1}));  // 'z'
  EXPECT_EQ(map.OffsetOf(SourceLoc{3, 3}), 12u);
  EXPECT_EQ(map.OffsetOf(SourceLoc{2, 2}), 5u);
  EXPECT_EQ(map.Line(2), "\xC3\xA9x");
  EXPECT_EQ(map.Line(4), "z");
  EXPECT_EQ(map.Line(9), "");
}

TEST(LineMapTest, ClampsOutOfRange) {
  LineMap map("abc");
  EXPECT_EQ(map.LocOf(99), (SourceLoc{1, 4}));
  EXPECT_EQ(map.OffsetOf(SourceLoc{7, 1}), 3u);
  EXPECT_EQ(map.OffsetOf(SourceLoc{1, 99}), 3u);
}

}  // namespace
}  // namespace biimaps
