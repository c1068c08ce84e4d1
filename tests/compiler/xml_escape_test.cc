// SPDX-License-Identifier: Apache-2.0
#include "compiler/xml_escape.h"

#include <gtest/gtest.h>

namespace biimaps {
namespace {

TEST(EscapeXmlTest, EscapesTheFiveMarkupCharactersItMust) {
  EXPECT_EQ(EscapeXml(R"(a<b>&"c")"), "a&lt;b&gt;&amp;&quot;c&quot;");
}

TEST(EscapeXmlTest, ControlCharactersBecomeNumericReferences) {
  EXPECT_EQ(EscapeXml("a\tb\nc\x01"), "a&#x9;b&#xA;c&#x1;");
}

TEST(EscapeXmlTest, Utf8AndApostrophesPassThrough) {
  EXPECT_EQ(EscapeXml("Loch Earn’s 'leg'"), "Loch Earn’s 'leg'");
  EXPECT_EQ(EscapeXml(""), "");
}

}  // namespace
}  // namespace biimaps
