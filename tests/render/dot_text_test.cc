// SPDX-License-Identifier: Apache-2.0
#include "render/dot_text.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace biimaps::render {
namespace {

using Lines = std::vector<std::string>;

TEST(CleanTextTest, NormalisesLineBreaksAndTabs) {
  EXPECT_EQ(CleanText("a\rb\r\nc\td"), "a\nb\nc d");
}

TEST(CleanTextTest, ReplacesControlCharactersAndBadUtf8) {
  EXPECT_EQ(CleanText(std::string("x\x01y\x7f", 4)), "x\uFFFDy\uFFFD");
  EXPECT_EQ(CleanText("\xff"), "\uFFFD");
  EXPECT_EQ(CleanText("\xc0\xaf"), "\uFFFD\uFFFD");            // overlong '/'
  EXPECT_EQ(CleanText("\xed\xa0\x80"), "\uFFFD\uFFFD\uFFFD");  // surrogate
  EXPECT_EQ(CleanText("\xe2\x82"), "\uFFFD\uFFFD");            // truncated
  EXPECT_EQ(CleanText(std::string("a\0b", 3)), "a\uFFFDb");
}

TEST(CleanTextTest, KeepsValidUtf8) {
  EXPECT_EQ(CleanText("Loch Earn · 200 m × 4 ≥ 𝄞"),
            "Loch Earn · 200 m × 4 ≥ 𝄞");
}

TEST(HtmlTextTest, EscapesMarkupAndBreaksLines) {
  EXPECT_EQ(HtmlText("a<b>&\"c'\nd"), "a&lt;b&gt;&amp;&quot;c&#39;<BR/>d");
  EXPECT_EQ(HtmlText("&amp;"), "&amp;amp;");
}

TEST(HtmlTextTest, DoublesBackslashesSoGraphvizDoesNotExpandThem) {
  EXPECT_EQ(HtmlText("a\\N"), "a\\\\N");
}

TEST(TooltipStringTest, EscapesForGraphvizTwoUnescapingPasses) {
  EXPECT_EQ(TooltipString("say \"hi\" \\N\nx"),
            "\"say \\\"hi\\\" \\\\\\\\N\\nx\"");
  EXPECT_EQ(TooltipString("a & b"), "\"a &amp; b\"");
  EXPECT_EQ(TooltipString(""), "\"\"");
}

TEST(WrapTextTest, BreaksAtSpaces) {
  EXPECT_EQ(WrapText("Clear Area of Mines", 10),
            (Lines{"Clear Area", "of Mines"}));
  EXPECT_EQ(WrapText("short", 10), (Lines{"short"}));
  EXPECT_EQ(WrapText("", 10), (Lines{""}));
}

TEST(WrapTextTest, CutsLongWordsByCodePoint) {
  EXPECT_EQ(WrapText("abcdefghijkl", 5), (Lines{"abcde", "fghij", "kl"}));
  EXPECT_EQ(WrapText("ééééé", 2), (Lines{"éé", "éé", "é"}));
  EXPECT_EQ(WrapText("go abcdefgh", 4), (Lines{"go", "abcd", "efgh"}));
}

TEST(WrapTextTest, KeepsLineBreaks) {
  EXPECT_EQ(WrapText("a\nb c", 1), (Lines{"a", "b", "c"}));
}

TEST(TruncateTest, CutsWithEllipsis) {
  EXPECT_EQ(Truncate("abcdef", 4), "abc…");
  EXPECT_EQ(Truncate("abc", 3), "abc");
  EXPECT_EQ(Truncate("ääää", 3), "ää…");
}

}  // namespace
}  // namespace biimaps::render
