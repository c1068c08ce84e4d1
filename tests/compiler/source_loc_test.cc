// SPDX-License-Identifier: Apache-2.0
#include "compiler/source_loc.h"

#include <gtest/gtest.h>

#include <string>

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
TEST(Utf8StepTest, EverySequenceLengthAndWhatStartsNone) {
  const std::string s = "a\xC3\xA9\xE2\x82\xAC\xF0\x9F\x90\x9F\xFF\x80\xE2\x82";
  auto at = [&](size_t i) {
    const Utf8Step step = Utf8StepAt(s, i);
    return std::to_string(step.bytes) + "/" + std::to_string(step.units);
  };
  EXPECT_EQ(at(0), "1/1");   // a
  EXPECT_EQ(at(1), "2/1");   // é
  EXPECT_EQ(at(3), "3/1");   // €
  EXPECT_EQ(at(6), "4/2");   // a fish: a surrogate pair in UTF-16
  EXPECT_EQ(at(10), "1/1");  // 0xFF starts nothing
  EXPECT_EQ(at(11), "1/1");  // a stray continuation byte
  EXPECT_EQ(at(12), "1/1");  // a sequence cut short by the end
}

}  // namespace biimaps
