// SPDX-License-Identifier: Apache-2.0
// The server's pieces: Content-Length framing, position conversion in both
// encodings, document edits, the tolerant outline and the schema model.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "lsp/document.h"
#include "lsp/json_rpc.h"
#include "lsp/name_index.h"
#include "lsp/schema_model.h"
#include "lsp/text_position.h"
#include "lsp/xml_outline.h"

namespace biimaps::lsp {
namespace {

TEST(FramingTest, ReadsFramesAndIgnoresOtherHeaders) {
  std::istringstream in(
      "Content-Length: 2\r\n\r\n{}"
      "content-type: application/vscode-jsonrpc; charset=utf-8\r\n"
      "CONTENT-LENGTH:  7 \r\n\r\n[1,2,3]"
      "\r\nContent-Length: 1\n\n5");
  Frame a = ReadFrame(in);
  ASSERT_EQ(a.status, Frame::Status::kOk);
  EXPECT_EQ(a.body, "{}");
  Frame b = ReadFrame(in);
  ASSERT_EQ(b.status, Frame::Status::kOk);
  EXPECT_EQ(b.body, "[1,2,3]");
  Frame c = ReadFrame(in);  // a stray blank line, then bare-\n headers
  ASSERT_EQ(c.status, Frame::Status::kOk);
  EXPECT_EQ(c.body, "5");
  EXPECT_EQ(ReadFrame(in).status, Frame::Status::kEof);
}

TEST(FramingTest, RefusesBrokenFrames) {
  for (const char* text :
       {"Content-Length: x\r\n\r\n{}", "Content-Type: a\r\n\r\n{}",
        "Content-Length: 10\r\n\r\n{}", "Content-Length: 2\r\n",
        "no colon here\r\n\r\n", "Content-Length: 99999999999999999999\r\n\r\n",
        "Content-Length: -1\r\n\r\n"}) {
    std::istringstream in(text);
    Frame frame = ReadFrame(in);
    EXPECT_EQ(frame.status, Frame::Status::kBadFrame) << text;
    EXPECT_FALSE(frame.error.empty()) << text;
  }
  std::istringstream empty("");
  EXPECT_EQ(ReadFrame(empty).status, Frame::Status::kEof);
}

TEST(FramingTest, WritesContentLengthInBytes) {
  std::ostringstream out;
  WriteFrame(out, Json{{"a", "é"}});
  EXPECT_EQ(out.str(), "Content-Length: 10\r\n\r\n{\"a\":\"é\"}");
  std::istringstream in(out.str());
  EXPECT_EQ(Json::parse(ReadFrame(in).body)["a"], "é");
}

TEST(PositionTest, Utf16AndUtf8Columns) {
  // "é" is 2 bytes, 1 UTF-16 unit; U+1F41F is 4 bytes, 2 units.
  const std::string text = "a\xC3\xA9z\r\n\xF0\x9F\x90\x9Fx\rlast";
  LineIndex lines(text);
  EXPECT_EQ(lines.line_count(), 3u);
  const PositionEncoding u16 = PositionEncoding::kUtf16;
  const PositionEncoding u8 = PositionEncoding::kUtf8;
  EXPECT_EQ(lines.OffsetOf({0, 2}, u16), 3u);  // before z
  EXPECT_EQ(lines.OffsetOf({0, 3}, u8), 3u);
  EXPECT_EQ(lines.OffsetOf({1, 2}, u16), 10u);  // after the fish: x
  EXPECT_EQ(lines.OffsetOf({1, 4}, u8), 10u);
  EXPECT_EQ(lines.OffsetOf({1, 1}, u16), 6u);   // inside the pair: its start
  EXPECT_EQ(lines.OffsetOf({0, 99}, u16), 4u);  // clamps to the line's end
  EXPECT_EQ(lines.OffsetOf({9, 0}, u16), text.size());
  EXPECT_EQ(lines.OffsetOf({2, 2}, u16), 14u);
  EXPECT_EQ(lines.PositionOf(10, u16), (Position{1, 2}));
  EXPECT_EQ(lines.PositionOf(10, u8), (Position{1, 4}));
  EXPECT_EQ(lines.PositionOf(4, u16), (Position{0, 3}));
  EXPECT_EQ(lines.PositionOf(5, u16), (Position{0, 3}));  // inside "\r\n"
  EXPECT_EQ(lines.PositionOf(2, u16), (Position{0, 1}));  // inside é
  // Round trip at every character start.
  for (size_t offset : {0u, 1u, 3u, 4u, 6u, 10u, 12u, 16u}) {
    for (PositionEncoding e : {u16, u8}) {
      EXPECT_EQ(lines.OffsetOf(lines.PositionOf(offset, e), e), offset)
          << offset;
    }
  }
}

// The line map every edit builds (compiler/source_loc.h) against a
// character-by-character count, on texts that take each of its paths:
// "\n" only or "\r" too, all ASCII or not, lines longer than a checkpoint
// stride.
TEST(PositionTest, LineMapMatchesACountOfEveryCharacter) {
  const std::string long_line(300, 'x');
  const std::vector<std::string> texts = {
      "ab\ncd\n\nefghijklmnop\n",
      "a\xC3\xA9"
      "b\n" +
          long_line + "\xF0\x9F\x98\x80" + long_line + "\nz",
      "a\r\nb\rc\n\xC3\xA9" + long_line + "\xC3\xA9\r\n",
      long_line + "\n" + long_line,
  };
  for (const std::string& text : texts) {
    const LineMap map(text);
    uint32_t line = 1;
    uint32_t column = 1;
    for (size_t i = 0; i < text.size();) {
      EXPECT_EQ(map.LocOf(i), (SourceLoc{line, column})) << i;
      EXPECT_EQ(map.OffsetOf(SourceLoc{line, column}), i) << i;
      const bool crlf =
          text[i] == '\r' && i + 1 < text.size() && text[i + 1] == '\n';
      if (text[i] == '\n' || text[i] == '\r') {
        i += crlf ? 2 : 1;
        ++line;
        column = 1;
        continue;
      }
      const Utf8Step step = Utf8StepAt(text, i);
      i += step.bytes;
      column += step.units;
    }
    EXPECT_EQ(map.line_count(), line);
  }
}

TEST(DocumentTest, IncrementalEditsInEitherEncoding) {
  Document doc("file:///x.xml", "h\xC3\xA9llo\nworld\n", 1);
  doc.Apply({Range{{0, 2}, {0, 4}}, "LL"}, PositionEncoding::kUtf16);
  EXPECT_EQ(doc.text(), "h\xC3\xA9LLo\nworld\n");
  doc.Apply({Range{{0, 5}, {1, 1}}, "-"}, PositionEncoding::kUtf8);
  EXPECT_EQ(doc.text(), "h\xC3\xA9LL-orld\n");
  doc.Apply({Range{{1, 0}, {1, 0}}, "end"}, PositionEncoding::kUtf16);
  EXPECT_EQ(doc.text(), "h\xC3\xA9LL-orld\nend");
  doc.Apply({Range{{0, 3}, {0, 1}}, "!"}, PositionEncoding::kUtf16);
  EXPECT_EQ(doc.text(), "h\xC3\xA9L!L-orld\nend");  // reversed: insertion
  doc.Apply({std::nullopt, "new"}, PositionEncoding::kUtf16);
  EXPECT_EQ(doc.text(), "new");
  EXPECT_EQ(doc.lines().PositionOf(3, PositionEncoding::kUtf16),
            (Position{0, 3}));
}

TEST(OutlineTest, ReadsElementsAttributesAndBrokenTags) {
  const std::string text =
      "<?xml version=\"1.0\"?><!-- <goal name=\"no\"> -->\n"
      "<plan name=\"p &amp; q\"><goal name='A'><completed ref=\"B\"/>"
      "<goal name=\"B\" priority=\n<goal name=\"C\"></goal>";
  XmlOutline outline = ScanOutline(text);
  ASSERT_EQ(outline.roots.size(), 1u);
  const XmlElement& plan = outline.elements[outline.roots[0]];
  EXPECT_EQ(plan.name, "plan");
  EXPECT_EQ(plan.Find("name")->value, "p & q");
  EXPECT_EQ(plan.end, text.size());  // never closed
  std::vector<std::string> names;
  for (const XmlElement& e : outline.elements) names.push_back(e.name);
  EXPECT_EQ(names, (std::vector<std::string>{"plan", "goal", "completed",
                                             "goal", "goal"}));
  EXPECT_FALSE(outline.elements[3].tag_closed);  // cut short by '<'
  EXPECT_EQ(outline.elements[4].parent, 1u);  // C: in A (B's tag never closed)
  NameIndex names_index = IndexNames(outline);
  EXPECT_EQ(names_index.Declared(NameKind::kGoal),
            (std::vector<std::string>{"A", "B", "C"}));
  ASSERT_EQ(names_index.Sites(NameKind::kGoal, "B").size(), 2u);
  size_t ref = text.find("ref=\"B\"") + 5;
  ASSERT_NE(names_index.At(ref), nullptr);
  EXPECT_FALSE(names_index.At(ref)->declaration);
  EXPECT_EQ(outline.ElementAt(ref), 2u);
}

TEST(OutlineTest, EscapesAndDecodes) {
  EXPECT_EQ(DecodeXmlText("a&lt;b&#x41;&#66;&bogus;&"), "a<bAB&bogus;&");
}

TEST(SchemaModelTest, ChildrenAttributesValuesAndDocs) {
  const SchemaModel& model = SchemaModel::Plan();
  std::vector<std::string> path = {"plan", "goal", "goal"};
  const SchemaElement* goal = model.Resolve(path);
  ASSERT_NE(goal, nullptr);
  EXPECT_NE(goal->doc.find("A goal: children in the order"), std::string::npos);
  std::vector<std::string> children;
  for (const SchemaElement& e : model.TypeOf(*goal).children) {
    children.push_back(e.name);
  }
  EXPECT_EQ(children,
            (std::vector<std::string>{"dependency", "constraint", "condition",
                                      "operation", "goal"}));
  path = {"plan", "goal", "constraint", "var"};
  const SchemaElement* var = model.Resolve(path);
  ASSERT_NE(var, nullptr);
  bool found_op = false;
  for (const SchemaAttribute& a : model.TypeOf(*var).attributes) {
    if (a.name != "op") continue;
    found_op = true;
    EXPECT_TRUE(a.required);
    EXPECT_EQ(a.values,
              (std::vector<std::string>{"eq", "ne", "lt", "le", "gt", "ge"}));
  }
  EXPECT_TRUE(found_op);
  // Through a group and an extension: atleast inside a condition.
  path = {"plan", "goal", "condition", "atleast", "completed"};
  EXPECT_NE(model.Resolve(path), nullptr);
  path = {"plan", "goal", "operation"};
  const SchemaElement* op = model.Resolve(path);
  ASSERT_NE(op, nullptr);
  EXPECT_EQ(model.TypeOf(*op).children.size(), 10u);  // the operation kinds
  path = {"plan", "nonsense"};
  EXPECT_EQ(model.Resolve(path), nullptr);
}

}  // namespace
}  // namespace biimaps::lsp
