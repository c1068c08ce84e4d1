// SPDX-License-Identifier: Apache-2.0
// LineTracker and LocOfOffset (compiler/position_map.h) give the
// locations PositionMap gives, on every kind of line end and on lines
// with characters of one to four bytes, while reading forward only.
#include "compiler/position_map.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

#include "tests/test_files.h"

namespace biimaps {
namespace {

std::string Where(SourceLoc loc) {
  return std::to_string(loc.line) + ":" + std::to_string(loc.column);
}

// Texts with LF, CRLF and lone CR line ends, empty lines, long ASCII runs
// (the tracker takes eight bytes at a time) and 2-, 3- and 4-byte UTF-8.
std::vector<std::string> Texts() {
  std::vector<std::string> texts = {
      "",
      "a",
      "\n",
      "\r",
      "\r\n",
      "\n\n\r\r\n\r\n\n",
      "<a>\n  <b x='1'/>\r\n\r<c/>\r",
      "abcdefghijklmnopqrstuvwxyz0123456789\nabcdefghijklmnopqrst\r\nxy",
      "caf\xC3\xA9 <a/> \xE2\x82\xAC\xE2\x82\xAC <b/>\n\xF0\x9F\x98\x80<c/>",
      "\xEF\xBB\xBF<a n='\xF0\x9F\x98\x80\xF0\x9F\x98\x80 long ascii text "
      "here'>\r\n\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9 x\r y\n",
  };
  texts.push_back(
      testing::ReadFile(testing::SourcePath("plans/loch-earn.xml")));
  return texts;
}

// The offsets that start a character (not a UTF-8 continuation byte), and
// the end of the text.
std::vector<size_t> Boundaries(const std::string& text) {
  std::vector<size_t> offsets;
  for (size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() ||
        (static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      offsets.push_back(i);
    }
  }
  return offsets;
}

TEST(LineTrackerTest, AdvancingGivesPositionMapsLocations) {
  for (const std::string& text : Texts()) {
    PositionMap positions(text);
    LineTracker lines(text);
    for (size_t offset : Boundaries(text)) {
      lines.AdvanceTo(offset);
      EXPECT_EQ(Where(lines.loc()), Where(positions.LocOf(offset)))
          << "offset " << offset << " of " << text.substr(0, 80);
      EXPECT_EQ(Where(LocOfOffset(text, offset)),
                Where(positions.LocOf(offset)));
    }
  }
}

TEST(LineTrackerTest, LooksAheadWithoutMoving) {
  for (const std::string& text : Texts()) {
    PositionMap positions(text);
    LineTracker lines(text);
    const std::vector<size_t> offsets = Boundaries(text);
    for (size_t i = 0; i < offsets.size(); i += 3) {
      lines.AdvanceTo(offsets[i]);
      const SourceLoc here = lines.loc();
      for (size_t j = i; j < offsets.size() && j < i + 40; ++j) {
        EXPECT_EQ(Where(lines.LocOf(offsets[j])),
                  Where(positions.LocOf(offsets[j])));
      }
      EXPECT_EQ(lines.loc(), here);  // LocOf did not move it
      // Earlier offsets give where it is; it never reads back.
      if (offsets[i] > 0) EXPECT_EQ(lines.LocOf(0), here);
    }
    lines.AdvanceTo(text.size() + 10);  // clamped to the text
    EXPECT_EQ(Where(lines.loc()), Where(positions.LocOf(text.size())));
  }
}

}  // namespace
}  // namespace biimaps
