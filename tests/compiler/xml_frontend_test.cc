// SPDX-License-Identifier: Apache-2.0
#include "compiler/xml_frontend.h"

#include <gtest/gtest.h>

#include <fstream>

#include "tests/compiler/test_plans.h"

namespace biimaps {
namespace {

using ::biimaps::testing::InPlan;
using ::biimaps::testing::ParseText;
using ::biimaps::testing::Summaries;
using Lines = std::vector<std::string>;

constexpr std::string_view kLeaf =
    "<goal name=\"a\"><operation><surface/></operation></goal>";

TEST(XmlFrontEndTest, MinimalPlanParsesClean) {
  auto parsed = ParseText(InPlan(kLeaf));
  EXPECT_EQ(Summaries(parsed.diagnostics), Lines{});
  ASSERT_TRUE(parsed.plan);
  EXPECT_EQ(parsed.plan->name, "t");
  EXPECT_EQ(parsed.plan->id_bits, 16u);
  ASSERT_EQ(parsed.plan->goals.size(), 1u);
  EXPECT_EQ(parsed.plan->goals[0].loc, (SourceLoc{2, 1}));
}

TEST(XmlFrontEndTest, NotWellFormedIsBim001WithLocation) {
  auto parsed = ParseText(
      "<plan name=\"t\" format=\"1\">\n  <goal name=\"a\">\n</plan>\n");
  EXPECT_EQ(Summaries(parsed.diagnostics),
            Lines{"3:3 BIM001 expected end of tag 'goal'"});
  EXPECT_FALSE(parsed.plan);
}

TEST(XmlFrontEndTest, EmptyDocumentIsBim001) {
  auto parsed = ParseText("  \n");
  EXPECT_EQ(Summaries(parsed.diagnostics),
            Lines{"1:1 BIM001 the document is empty: a plan starts with a "
                  "<plan> element"});
}

TEST(XmlFrontEndTest, SchemaErrorsAllReportedAtTheirTags) {
  auto parsed = ParseText(
      InPlan("<goal name=\"a\" priority=\"11\">\n"
             "  <goal name=\"b\"><operation><fly/></operation></goal>\n"
             "</goal>"));
  EXPECT_EQ(
      Summaries(parsed.diagnostics),
      (Lines{
          "2:1 BIM002 value '11' must be less than or equal to maxInclusive "
          "facet value '10'",
          "3:29 BIM002 element 'fly' is not allowed for content model "
          "'(waypoint|lawnmower|loiter|inspect|sidescan|camera|video|surface|"
          "abort|action)'"}));
  EXPECT_FALSE(parsed.plan);
}

TEST(XmlFrontEndTest, DoctypeIsRefusedBeforeAnyExpansion) {
  std::string laughs =
      "<?xml version=\"1.0\"?>\n"
      "<!DOCTYPE plan [\n"
      " <!ENTITY a \"aaaaaaaaaa\">\n"
      " <!ENTITY b \"&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;\">\n"
      " <!ENTITY c \"&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;\">\n"
      "]>\n" +
      InPlan("<goal name=\"&c;\"/>");
  auto parsed = ParseText(laughs);
  EXPECT_EQ(Summaries(parsed.diagnostics),
            Lines{"2:1 BIM003 a DOCTYPE declaration is not allowed in a plan"});
}

TEST(XmlFrontEndTest, UndeclaredEntityIsNotWellFormed) {
  auto parsed = ParseText(InPlan("<goal name=\"&x;\"/>"));
  ASSERT_EQ(parsed.diagnostics.size(), 1u);
  EXPECT_EQ(parsed.diagnostics[0].code, Code::kXmlNotWellFormed);
}

TEST(XmlFrontEndTest, UnsupportedFormatComesAloneAndFirst) {
  auto parsed =
      ParseText("<plan name=\"t\" format=\"2\" colour=\"red\"><goal/></plan>");
  EXPECT_EQ(Summaries(parsed.diagnostics),
            Lines{"1:16 BIM005 unsupported plan format '2' (this biimaps reads "
                  "format 1)"});
}

TEST(XmlFrontEndTest, DepthLimitStopsDeepNesting) {
  std::string xml = "<plan name=\"t\" format=\"1\">";
  for (int i = 0; i < 100000; ++i)
    xml += "<goal name=\"g" + std::to_string(i) + "\">";
  auto parsed = ParseText(xml);
  ASSERT_EQ(parsed.diagnostics.size(), 1u);
  EXPECT_EQ(parsed.diagnostics[0].code, Code::kLimitExceeded);
  EXPECT_EQ(parsed.diagnostics[0].message,
            "element nesting depth exceeds the limit of 256");
}

TEST(XmlFrontEndTest, FileSizeLimitRefusesWithoutParsing) {
  FrontEndOptions options = schema::ValidatingOptions();
  options.limits.max_file_bytes = 10;
  DiagnosticList list;
  auto plan = ParsePlan(InPlan(kLeaf), "big.xml", options, list);
  EXPECT_FALSE(plan);
  ASSERT_EQ(list.items().size(), 1u);
  EXPECT_EQ(list.items()[0].message,
            "file size 91 bytes exceeds the limit of 10 bytes");
}

TEST(XmlFrontEndTest, GoalCountLimit) {
  FrontEndOptions options = schema::ValidatingOptions();
  options.limits.max_goals = 2;
  DiagnosticList list;
  auto plan = ParsePlan(
      InPlan(
          "<goal name=\"r\">" + std::string(kLeaf) +
          "<goal name=\"b\"><operation><surface/></operation></goal></goal>"),
      "t.xml", options, list);
  EXPECT_FALSE(plan);
  ASSERT_EQ(list.items().size(), 1u);
  EXPECT_EQ(list.items()[0].message, "number of goals exceeds the limit of 2");
}

TEST(XmlFrontEndTest, SchemaLocationHintsAreIgnored) {
  auto parsed = ParseText(
      "<plan xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
      "xsi:noNamespaceSchemaLocation=\"http://127.0.0.1:9/evil.xsd\" "
      "name=\"t\" "
      "format=\"1\">" +
      std::string(kLeaf) + "</plan>");
  EXPECT_EQ(Summaries(parsed.diagnostics), Lines{});
  EXPECT_TRUE(parsed.plan);
}

TEST(XmlFrontEndTest, MissingFileIsAnIoError) {
  DiagnosticList list;
  LoadResult r = schema::LoadPlan("/nonexistent/plan.xml", list);
  ASSERT_FALSE(r.status.ok());
  EXPECT_EQ(r.status.message(),
            "cannot open '/nonexistent/plan.xml': No such file or directory");
  EXPECT_TRUE(list.items().empty());
}

TEST(XmlFrontEndTest, LongMessagesAreCut) {
  std::string huge(5000, 'x');
  auto parsed =
      ParseText(InPlan("<goal name=\"a\" priority=\"" + huge + "\"/>"));
  ASSERT_FALSE(parsed.diagnostics.empty());
  for (const Diagnostic& d : parsed.diagnostics)
    EXPECT_LE(d.message.size(), 310u);
}

}  // namespace
}  // namespace biimaps
