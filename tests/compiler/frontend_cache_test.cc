// SPDX-License-Identifier: Apache-2.0
// The front end's performance machinery must not change what it reports:
// the XSD grammar cached across parses (and shared by threads), and the
// position map that turns xerces' line/column into byte offsets and back
// (arithmetic on ASCII lines, a walk on others).
#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <vector>

#include "compiler/source_loc.h"
#include "compiler/xml_frontend.h"
#include "schema/plan_schema.h"
#include "tests/compiler/test_plans.h"

namespace biimaps {
namespace {

using ::biimaps::testing::ParseText;
using ::biimaps::testing::Summaries;
using Lines = std::vector<std::string>;

// Schema errors (BIM002) at elements, at attributes and at content-model
// errors, which all go through the position map; a phase-2 error (BIM103)
// too, which only a plan that passed the schema gets.
constexpr std::string_view kSchemaErrors =
    "<plan name=\"t\" format=\"1\">\n"
    "  <goal name=\"root\" priority=\"11\">\n"
    "    <goal name=\"a\"><operation><surface/></operation><bogus/></goal>\n"
    "    <goal name=\"b\" "
    "colour=\"red\"><operation><surface/></operation></goal>\n"
    "  </goal>\n"
    "</plan>\n";

constexpr std::string_view kUnknownRef =
    "<plan name=\"t\" format=\"1\">\n"
    "  <goal name=\"root\">\n"
    "    <goal name=\"a\"><dependency ref=\"nope\"/>"
    "<operation><surface/></operation></goal>\n"
    "  </goal>\n"
    "</plan>\n";

TEST(FrontEndCacheTest, SecondParseReportsWhatTheFirstDid) {
  for (std::string_view xml : {kSchemaErrors, kUnknownRef}) {
    Lines first = Summaries(ParseText(xml).diagnostics);
    ASSERT_FALSE(first.empty());
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(Summaries(ParseText(xml).diagnostics), first);
    }
  }
}

TEST(FrontEndCacheTest, ThreadsSharingTheGrammarReportTheSame) {
  const Lines errors = Summaries(ParseText(kSchemaErrors).diagnostics);
  const Lines ref = Summaries(ParseText(kUnknownRef).diagnostics);
  constexpr int kThreads = 4;
  constexpr int kParses = 25;
  std::vector<int> mismatches(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < kParses; ++i) {
        bool odd = (i + t) % 2 != 0;
        Lines got =
            Summaries(ParseText(odd ? kSchemaErrors : kUnknownRef).diagnostics);
        if (got != (odd ? errors : ref)) ++mismatches[t];
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(mismatches, std::vector<int>(kThreads, 0));
}

TEST(FrontEndCacheTest, ASchemaThatDoesNotLoadIsReportedEveryTime) {
  FrontEndOptions options;
  options.schema_xsd =
      "<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\">"
      "<xs:element name=\"plan\" type=\"NoSuchType\"/>"
      "</xs:schema>";
  for (int i = 0; i < 2; ++i) {
    DiagnosticList list;
    auto plan = ParsePlan("<plan/>", "t.xml", options, list);
    EXPECT_FALSE(plan);
    bool said = false;
    for (const Diagnostic& d : list.items()) {
      said |= d.message == "the embedded plan schema failed to load";
    }
    EXPECT_TRUE(said) << "parse " << i;
  }
}

// Every element of `xml` named `name`: where its '<' is, by LineMap (the
// reference the position map must agree with).
std::vector<SourceLoc> ElementStarts(std::string_view xml,
                                     std::string_view name) {
  LineMap lines(xml);
  std::vector<SourceLoc> out;
  std::string open = "<" + std::string(name);
  for (size_t at = xml.find(open); at != std::string_view::npos;
       at = xml.find(open, at + 1)) {
    out.push_back(lines.LocOf(at));
  }
  return out;
}

std::vector<SourceLoc> LocsOf(const std::vector<Diagnostic>& ds) {
  std::vector<SourceLoc> out;
  for (const Diagnostic& d : ds) out.push_back(d.loc);
  return out;
}

// An unknown element after text that is not ASCII, on lines ended by LF,
// CRLF and a lone CR, and one after a tag that spans lines: each BIM002
// points at the unknown element's '<', in UTF-16 columns.
TEST(FrontEndCacheTest, PositionsOnMixedLinesAndEncodingsAreTheElements) {
  const std::string xml =
      "<plan name=\"t\" format=\"1\">\r\n"
      "  <goal name=\"Mission\">\r\n"
      "    <goal name=\"Überfahrt ✓ 𝄞\"><operation><surface/></operation>"
      "<bogus/></goal>\r"
      "    <goal name=\"b\"><operation><surface/></operation><bogus/></goal>\n"
      "    <goal\n"
      "       name=\"c\"><operation><surface/></operation>\n"
      "       <bogus/></goal>\n"
      "  </goal>\n"
      "</plan>\n";
  auto parsed = ParseText(xml);
  std::vector<SourceLoc> starts = ElementStarts(xml, "bogus");
  ASSERT_EQ(starts.size(), 3u);
  EXPECT_EQ(starts[0].line, 3u);
  // One finding each: the content model (the undeclared element is not
  // said again, compiler/schema_hints.h).
  EXPECT_EQ(LocsOf(parsed.diagnostics), starts)
      << ::testing::PrintToString(Summaries(parsed.diagnostics));
}

// A misplaced attribute on a line with multi-byte characters before it.
TEST(FrontEndCacheTest, AttributePositionAfterMultiByteText) {
  const std::string xml =
      "<plan name=\"t\" format=\"1\">\n"
      "  <goal name=\"Überfahrt\" priority=\"0\"><operation><surface/>"
      "</operation></goal>\n"
      "</plan>\n";
  auto parsed = ParseText(xml);
  ASSERT_FALSE(parsed.diagnostics.empty());
  LineMap lines(xml);
  // The validator reports the goal, at its '<'.
  EXPECT_EQ(parsed.diagnostics[0].loc, lines.LocOf(xml.find("<goal")));
}

}  // namespace
}  // namespace biimaps
